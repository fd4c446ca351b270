// PNG writing (libspng at a fast level: the file must not cost more than the frame).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tp3 {

// rgba: width*height*4 bytes, row 0 at the top. Throws naming the file on failure.
void writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba);

}  // namespace tp3
