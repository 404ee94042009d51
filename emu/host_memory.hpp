// The host's memory: how its allocator keeps the memory a picture frees, and how much of it a
// process has held at its peak.
//
// How the host's allocator keeps the memory a picture frees. glibc hands blocks over 128 KiB
// back to the kernel when they are freed, so each picture's film (two planes of 512 KiB) and
// its other large buffers came back as fresh pages, every one of them faulted in and zeroed
// again: a tenth of the plain teapot's time (docs/benchmarks-log.md, "The texture sums in
// lanes, freed memory kept, the caller's share of the work"). The programs that render
// picture after picture (fb76 itself, the benchmarks) ask once, at the start, that freed memory
// be kept for the next picture instead.
#pragma once

namespace fb76 {

// Freed blocks stay in the process for reuse (glibc: mallopt's mmap and trim thresholds);
// elsewhere, and under a sanitizer's allocator, it does nothing. Returns whether it took effect.
bool keep_freed_memory();

// The most memory this process has held resident at once (Linux's VmHWM, in KiB), or -1 where
// the host does not say. Its own: not what getrusage or wait4 report for a process started by
// posix_spawn, which (a vfork) counts the parent's resident memory at the exec as the child's.
long peak_resident_kib();
// A field of this process's /proc/self/status in KiB (VmRSS, VmHWM, ...), or -1 where there is none.
long process_status_kib(const char* field);

}  // namespace fb76
