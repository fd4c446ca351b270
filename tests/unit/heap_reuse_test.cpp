// keepFreedMemoryForReuse (gpu/heap_reuse.h): what a thread frees stays resident for its next
// allocations instead of going back to the kernel (lavapipe's queue thread refaulted megabytes a
// draw). Measured as the resident set around a thread's frees, in a process of its own (ctest
// runs each test alone): first with glibc's defaults, which hand it back, then with the call.
#include <gtest/gtest.h>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>
#include <unistd.h>
#include "gpu/heap_reuse.h"

namespace {

long residentBytes() {
    long pages = 0, resident = 0;
    FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return -1;
    const int n = std::fscanf(f, "%ld %ld", &pages, &resident);
    std::fclose(f);
    return n == 2 ? resident * sysconf(_SC_PAGESIZE) : -1;
}

// What the resident set loses when a thread frees 8 blocks of 1 MB it had written (less than
// the 16 MB kept). Unused under AddressSanitizer, whose allocator is not glibc's.
[[maybe_unused]] long droppedByFrees() {
    long dropped = 0;
    std::thread([&] {
        std::vector<char*> blocks;
        for (int i = 0; i < 8; ++i) {
            blocks.push_back(new char[1 << 20]);
            std::memset(blocks.back(), i + 1, 1 << 20);
        }
        const long before = residentBytes();
        for (char* b : blocks) delete[] b;
        dropped = before - residentBytes();
    }).join();
    return dropped;
}

#if defined(__SANITIZE_ADDRESS__)
// AddressSanitizer's allocator replaces glibc's and keeps its own quarantine: the call says so.
TEST(HeapReuse, NotGlibcsAllocatorUnderAddressSanitizer) { EXPECT_FALSE(tp3::keepFreedMemoryForReuse()); }
#else
TEST(HeapReuse, FreedMemoryStaysForTheNextFrame) {
    EXPECT_GT(droppedByFrees(), 6l << 20) << "glibc's defaults hand the blocks back (the measure sees it)";
    ASSERT_TRUE(tp3::keepFreedMemoryForReuse());
    EXPECT_LT(droppedByFrees(), 2l << 20) << "kept for reuse";
}
#endif

}  // namespace
