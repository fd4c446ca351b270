// Texture files: where they are, decoding them (libspng) and their mip chains, on the CPU.
// Textures are UNORM, like the course's plain GL_RGBA: no sRGB conversion anywhere.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>
#include "io/image.h"

namespace tp3 {

// A texture that cannot be used; the message names the file and the reason.
struct TextureError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

constexpr int kMaxTextureSide = 16384;

// A PNG file, any bit depth and colour type (transparency applied), converted to RGBA8.
// Non-power-of-two sizes are fine. Throws TextureError for a missing, empty, truncated, corrupt
// (every chunk's CRC is checked) or non-PNG file, and for a side of 0 or above kMaxTextureSide
// (checked from the header, before anything is allocated).
ImageRGBA8 loadTexture(const std::string& path);

// $TP3_TEXTURE_DIR when set and not empty, else textures/ beside the executable if it holds
// de.png, else the source tree's textures/ folder (io/program_files.h).
std::string textureDirectory();
// The file of a TextureChoice: 1 (dice) de.png, 2 (checkerboard) echiquier.png, in
// textureDirectory(). Other values throw std::invalid_argument.
std::string texturePath(int texnumero);

// Level 0 is base, then each level half the previous one (rounded down, at least 1) by a 2x2
// box filter, down to 1x1: floor(log2(max side)) + 1 levels, Vulkan's mip sizes. Odd sides
// clamp the filter at the last row or column.
std::vector<ImageRGBA8> buildMipChain(const ImageRGBA8& base);

}  // namespace tp3

namespace tp3 {
// The rows reordered so row 0 is t = 0 (the bottom of the displayed image, GL convention):
// the image as the GPU samples it with v = t, and as the oracle samples it.
ImageRGBA8 flipRows(const ImageRGBA8& image);
}  // namespace tp3
