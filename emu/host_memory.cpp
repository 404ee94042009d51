#include "emu/host_memory.hpp"

#include <cstdlib>  // a C library header first: it defines __GLIBC__
#include <fstream>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace fb76 {

bool keep_freed_memory() {
#if defined(__GLIBC__) && defined(M_MMAP_THRESHOLD) && defined(M_TRIM_THRESHOLD)
  // Blocks up to 4 MiB come from the heap, and the heap's free top is kept up to 16 MiB: above
  // what a picture's buffers take (the memory is 256 KiB, the film 1 MiB, a band's lists a few
  // MiB), so what a picture frees is there for the next. Larger blocks (a big texture being
  // read) are still mapped and given back. mallopt answers 1 when it takes a setting.
  constexpr int kHeapBlocks = 4 << 20, kKeptTop = 16 << 20;
  return mallopt(M_MMAP_THRESHOLD, kHeapBlocks) == 1 && mallopt(M_TRIM_THRESHOLD, kKeptTop) == 1;
#else
  return false;
#endif
}

long peak_resident_kib() { return process_status_kib("VmHWM"); }

long process_status_kib(const char* field) {
  const std::string label = std::string(field) + ":";
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind(label, 0) == 0) return std::strtol(line.c_str() + label.size(), nullptr, 10);
  return -1;
}

}  // namespace fb76
