// SPDX-License-Identifier: MIT
#include "app/Interrupt.h"

#include <signal.h>
#include <unistd.h>

#include <cstring>

namespace shadelab::app {
namespace {

volatile sig_atomic_t interruptRequested = 0;
// A handler may call only async-signal-safe functions such as unlink(): hence a fixed buffer.
char pendingFile[4096];
volatile sig_atomic_t hasPendingFile = 0;
struct sigaction previousInt {};
struct sigaction previousTerm {};

extern "C" void requestInterrupt(int signal) {
    if (interruptRequested != 0) {
        // The second one: die of it now, as the default action would.
        if (hasPendingFile != 0) {
            ::unlink(pendingFile);
        }
        ::signal(signal, SIG_DFL);
        ::raise(signal);
        return;
    }
    interruptRequested = 1;
}

} // namespace

InterruptScope::InterruptScope() {
    interruptRequested = 0;
    struct sigaction action {};
    action.sa_handler = requestInterrupt;
    sigemptyset(&action.sa_mask);
    // SA_RESTART: a write() or waitpid() in progress goes on instead of failing with EINTR.
    action.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &action, &previousInt);
    ::sigaction(SIGTERM, &action, &previousTerm);
}

InterruptScope::~InterruptScope() {
    ::sigaction(SIGINT, &previousInt, nullptr);
    ::sigaction(SIGTERM, &previousTerm, nullptr);
}

void removeOnSecondInterrupt(const char* path) {
    hasPendingFile = 0;
    if (path && std::strlen(path) < sizeof pendingFile) {
        std::memcpy(pendingFile, path, std::strlen(path) + 1);
        hasPendingFile = 1;
    }
}

bool InterruptScope::requested() {
    return interruptRequested != 0;
}

void stopIfInterrupted() {
    if (InterruptScope::requested()) {
        throw Interrupted();
    }
}

} // namespace shadelab::app
