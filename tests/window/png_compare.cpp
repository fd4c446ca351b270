// png_compare A.png B.png [TOLERANCE]: exit 0 when the two images have the same size and no
// channel of any pixel differs by more than TOLERANCE (default 2); prints the statistics.
// Exit 1 when they differ, 2 when an image cannot be read. When they differ, B is the expected
// image and A the actual one (the window tests compare the window's frame A with tp3-dump's B):
// both and their difference go to the test's artifact folder (tests/artifacts.h), named by
// $TP3_TEST_NAME, and the folder is printed.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include "artifacts.h"
#include "io/texture_io.h"

namespace {

using Png = tp3::ImageRGBA8;

bool load(const char* path, Png& p) {
    try {
        p = tp3::loadTexture(path);
        return true;
    } catch (const tp3::TextureError& e) {
        std::fprintf(stderr, "png_compare: cannot read %s\n", e.what());
        return false;
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3 || argc > 4) {
        std::fprintf(stderr, "usage: png_compare A.png B.png [TOLERANCE]\n");
        return 2;
    }
    const int tolerance = argc == 4 ? std::atoi(argv[3]) : 2;
    Png a, b;
    if (!load(argv[1], a) || !load(argv[2], b)) return 2;
    auto saveImages = [&] {
        const auto saved = tp3::test::writeComparisonArtifacts(tp3::test::testNameFromEnvironment("png_compare"),
                                                               "", b, a);
        std::printf("png_compare: %s\n", saved.note.c_str());
    };
    if (a.width != b.width || a.height != b.height) {
        std::printf("png_compare: sizes differ: %dx%d and %dx%d\n", a.width, a.height, b.width,
                    b.height);
        saveImages();
        return 1;
    }
    int maxDiff = 0;
    long differing = 0, beyond = 0;
    const long pixels = long(a.width) * a.height;
    for (long i = 0; i < pixels; ++i) {
        int d = 0;
        for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c])));
        maxDiff = std::max(maxDiff, d);
        differing += d > 0;
        beyond += d > tolerance;
    }
    std::printf("png_compare: %dx%d, max channel difference %d, %ld pixel(s) differ, %ld beyond %d\n",
                a.width, a.height, maxDiff, differing, beyond, tolerance);
    if (maxDiff <= tolerance) return 0;
    saveImages();
    return 1;
}
