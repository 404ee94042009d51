// How the host's allocator keeps the memory a picture frees. glibc hands blocks over 128 KiB
// back to the kernel when they are freed, so each picture's film (two planes of 512 KiB) and
// its other large buffers came back as fresh pages, every one of them faulted in and zeroed
// again: a tenth of the plain teapot's time (docs/benchmarks.md). The programs that render
// picture after picture (fb76 itself, the benchmarks) ask once, at the start, that freed memory
// be kept for the next picture instead.
#pragma once

namespace fb76 {

// Freed blocks stay in the process for reuse (glibc: mallopt's mmap and trim thresholds);
// elsewhere, and under a sanitizer's allocator, it does nothing. Returns whether it took effect.
bool keep_freed_memory();

}  // namespace fb76
