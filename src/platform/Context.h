// SPDX-License-Identifier: MIT
#pragma once
// The one small interface every GL context offers the rest of the program.

#include <stdexcept>
#include <string>

namespace shadelab::platform {

struct ContextInfo {
    int majorVersion = 0;
    int minorVersion = 0;
    std::string renderer; // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;  // GL_VERSION
    std::string backend;  // how it was made, e.g. "EGL surfaceless (Mesa)"
};

class Context {
public:
    virtual ~Context() = default;
    virtual void makeCurrent() = 0;
    virtual const ContextInfo& info() const = 0;
};

class ContextError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace shadelab::platform
