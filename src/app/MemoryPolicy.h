// SPDX-License-Identifier: MIT
#pragma once
// How the process hands memory back to the system, set once at the start of main.

namespace shadelab::app {

// Keeps freed memory in the process for reuse, instead of returning it to the system at once.
// The software rasteriser allocates and frees buffers of a few hundred kilobytes for every
// draw; glibc serves those from fresh mappings by default, and a fresh page costs a page fault.
// On this project's machines that made a frame of 100 separate sphere draws 4x slower
// (docs/performance.md). No effect outside glibc.
void keepFreedMemoryForReuse();

} // namespace shadelab::app
