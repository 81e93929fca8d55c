// SPDX-License-Identifier: MIT
#pragma once
// Where GLSL text comes from: compiled into the binary by default, or read from a directory
// (the viewer's R key reloads shaders from disk while it runs).

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace shadelab::render {

class ShaderSources {
public:
    virtual ~ShaderSources() = default;
    // The text of e.g. "surface.vert". Throws std::runtime_error naming the file if missing.
    virtual std::string read(std::string_view fileName) const = 0;
    // How a file is named in error messages, e.g. "shaders/surface.vert".
    virtual std::string label(std::string_view fileName) const = 0;
};

std::unique_ptr<ShaderSources> embeddedShaderSources();
std::unique_ptr<ShaderSources> directoryShaderSources(std::filesystem::path directory);

} // namespace shadelab::render
