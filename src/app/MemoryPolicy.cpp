// SPDX-License-Identifier: MIT
#include "app/MemoryPolicy.h"

#include <cstdlib> // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace shadelab::app {

void keepFreedMemoryForReuse() {
#if defined(__GLIBC__)
    // glibc gives the top of a heap back to the system once more than the trim threshold
    // (128 KB by default, adjusted as it goes) is free there, so the next frame's buffers land
    // on fresh pages. With a threshold of 256 MB, a process of shadelab's size keeps and
    // reuses what it once used.
    mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
#endif
}

} // namespace shadelab::app
