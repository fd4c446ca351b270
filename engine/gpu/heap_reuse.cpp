#include "gpu/heap_reuse.h"
#include <cstdlib>
#include <cstring>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace tp3 {

bool keepFreedMemoryForReuse() {
    if (const char* v = std::getenv("TP3_HEAP_REUSE"); v && std::strcmp(v, "0") == 0) return false;
#if defined(__GLIBC__)
    // Setting either turns glibc's own adjustment of the two thresholds off, so both are set.
    // 16 MB is the least that stops the trims of the wireframe teapot's frames at 1800x1200
    // (8 MB does not).
    constexpr int kTrimBytes = 16 << 20, kMmapBytes = 32 << 20;
    return mallopt(M_TRIM_THRESHOLD, kTrimBytes) == 1 && mallopt(M_MMAP_THRESHOLD, kMmapBytes) == 1;
#else
    return false;
#endif
}

}  // namespace tp3
