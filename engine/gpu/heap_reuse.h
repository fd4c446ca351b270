// Keeps the memory a frame frees in the process for the next frame, rather than handing it
// back to the kernel and faulting it in again (glibc's malloc; a no-op elsewhere).
//
// lavapipe's queue thread allocates and frees a few megabytes each draw (Mesa's draw module:
// vertex outputs, bins); glibc returns the free top of that thread's arena with
// madvise(MADV_DONTNEED) once it passes M_TRIM_THRESHOLD, and the next draw takes the page faults
// again: four 2 MB trims a frame for the transparent teapot, 37% of the submitting thread's time
// in the kernel, 22 ms of a 24 ms frame at 180x120 (docs/performance.md). Call it first in main.
#pragma once

namespace tp3 {

// Free memory up to 16 MB at the top of an arena stays mapped (malloc_trim cannot return a
// thread arena's top: the slack is up to that much per thread that allocates); blocks up to 32 MB (glibc's ceiling) come from
// the arenas, not from mmap, so they are reused too. Returns whether the allocator took it.
// TP3_HEAP_REUSE=0 leaves glibc's defaults (to price it).
bool keepFreedMemoryForReuse();

}  // namespace tp3
