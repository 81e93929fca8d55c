// SPDX-License-Identifier: MIT
#pragma once
// Ctrl+C during a long command: the first SIGINT (or SIGTERM) only asks the command to stop at
// the next safe point, between two frames, so that every file it wrote is complete and a
// re-run resumes; a second one ends the process at once, as if nothing had been installed
// (files written through io/AtomicFile.h are still never half-written).

#include <stdexcept>

namespace shadelab::app {

// Installs the handlers while it lives and restores the previous ones after.
class InterruptScope {
public:
    InterruptScope();
    ~InterruptScope();
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;

    // Whether a SIGINT or SIGTERM arrived since the scope began.
    static bool requested();
};

// A file that a second interrupt must remove before the process dies of it (ffmpeg's temporary
// output); nullptr clears it. The path is copied into a fixed buffer the handler can read.
void removeOnSecondInterrupt(const char* path);

// Thrown at a safe point once an interrupt was requested.
class Interrupted : public std::runtime_error {
public:
    Interrupted() : std::runtime_error("interrupted") {}
};

// Throws Interrupted when one was requested.
void stopIfInterrupted();

} // namespace shadelab::app
