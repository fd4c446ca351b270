// An 8-bit RGBA image in memory, shared by the texture maker, the loader and the GPU upload.
#pragma once
#include <cstdint>
#include <vector>

namespace tp3 {

// rgba: width*height*4 bytes, row 0 at the top of the displayed image (the file's first row),
// so texture coordinate t = 0 (GL convention) is the last row.
struct ImageRGBA8 {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

}  // namespace tp3
