// libFuzzer target: texture loading (tp3::loadTexture) on arbitrary bytes.
//
// The bytes go through the real entry point, as a file (loadTexture reads the whole file, then
// hands it to libspng, which reads the header, then the rows), so the empty-file, header and
// size checks are exercised along with the decoder. libspng is Debian's library, not
// instrumented: coverage is that of our side (tests/fuzz/CMakeLists.txt says why).
// Properties checked on every input:
//   - nothing crashes, and the only exception is tp3::TextureError, whose message names the file;
//   - an accepted image has both sides in 1..kMaxTextureSide and exactly width*height*4 bytes;
//   - its mip chain (small images only, to keep executions fast) has floor(log2(max side))+1
//     levels, the last 1x1, each level's bytes matching its size.
// Run by hand for longer: tests/fuzz/README.md.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unistd.h>
#include "io/texture_io.h"

namespace {

std::string gPath;

void removeScratch() {
    if (gPath.empty()) return;
    std::remove(gPath.c_str());
    rmdir(gPath.substr(0, gPath.rfind('/')).c_str());
}

[[noreturn]] void broken(const char* property) {
    std::fprintf(stderr, "fuzz_texture: property violated: %s\n", property);
    std::abort();
}

void writeScratch(const uint8_t* data, size_t size) {
    FILE* f = std::fopen(gPath.c_str(), "wb");
    if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
        std::perror(gPath.c_str());
        std::abort();
    }
}

int floorLog2(int v) {
    int n = 0;
    while (v > 1) {
        v /= 2;
        ++n;
    }
    return n;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    const char* tmp = std::getenv("TMPDIR");
    std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/tp3-fuzz-texture-XXXXXX";
    if (!mkdtemp(dir.data())) {
        std::perror("fuzz_texture: mkdtemp");
        std::abort();
    }
    gPath = dir + "/texture.png";
    std::atexit(removeScratch);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    writeScratch(data, size);
    tp3::ImageRGBA8 image;
    try {
        image = tp3::loadTexture(gPath);
    } catch (const tp3::TextureError& e) {
        if (std::strncmp(e.what(), gPath.c_str(), gPath.size()) != 0)
            broken("a TextureError names the file first");
        return 0;
    }
    if (image.width < 1 || image.height < 1 || image.width > tp3::kMaxTextureSide ||
        image.height > tp3::kMaxTextureSide)
        broken("an accepted image has both sides in 1..kMaxTextureSide");
    if (image.rgba.size() != size_t(image.width) * size_t(image.height) * 4)
        broken("an accepted image has width*height*4 bytes");
    if (size_t(image.width) * size_t(image.height) <= 4096) {
        const auto chain = tp3::buildMipChain(image);
        if (int(chain.size()) != floorLog2(std::max(image.width, image.height)) + 1)
            broken("the mip chain has floor(log2(max side))+1 levels");
        if (chain.back().width != 1 || chain.back().height != 1) broken("the last level is 1x1");
        for (const auto& level : chain)
            if (level.rgba.size() != size_t(level.width) * size_t(level.height) * 4)
                broken("each level has width*height*4 bytes");
    }
    return 0;
}
