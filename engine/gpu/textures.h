// Sampled images: a texture with its full mip chain, uploaded once.
#pragma once
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/memory.h"
#include "io/image.h"

namespace tp3 {

// mips[0] is the base level, each next one half the size; the image ends in
// SHADER_READ_ONLY_OPTIMAL, device-local, RGBA8 UNORM (the course's textures are not sRGB).
Image createTexture(Context& ctx, const std::vector<ImageRGBA8>& mips);
enum class TextureFilter {
    Nearest,      // one texel, no mip: for the 1x1 white texture (the über shader fetches it)
    Trilinear,
    Anisotropic,  // trilinear, and anisotropic where the device offers it
};
// REPEAT wrapping and the filter.
VkSampler createTextureSampler(Context& ctx, TextureFilter filter);

}  // namespace tp3
