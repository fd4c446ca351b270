// The sanitizer build's own test: each mode makes one mistake that AddressSanitizer,
// UndefinedBehaviorSanitizer or LeakSanitizer must report, with the options ctest gives every
// test (cmake/sanitizers.cmake), so a suite that passes under them is known to have been watched.
// "clean" makes none: the options and suppression files load without a word.
#include <climits>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

// Allocations whose only pointers die with this frame (not left in main's registers or stack).
__attribute__((noinline)) void leak() {
    for (int i = 0; i < 8; ++i) {
        void* volatile p = std::malloc(4096);
        p = nullptr;
    }
}

int main(int argc, char** argv) {
    const char* mode = argc > 1 ? argv[1] : "clean";
    if (std::strcmp(mode, "heap") == 0) {
        char* p = new char[16];
        char copy[32];
        volatile std::size_t n = 17;
        std::memcpy(copy, p, n);  // one byte past the end (memcpy: ASan's, not UBSan's, check)
        delete[] p;
        return copy[0];
    }
    if (std::strcmp(mode, "ub") == 0) {
        volatile int big = INT_MAX;
        const int v = big + argc;  // signed overflow
        std::printf("%d\n", v);
        return 0;  // halt_on_error=1 must have ended the process already
    }
    if (std::strcmp(mode, "leak") == 0) {
        leak();
        return 0;  // LeakSanitizer reports at exit and fails it
    }
    std::printf("canary: clean\n");
    return 0;
}
