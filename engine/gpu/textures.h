// Sampled images: a texture with its full mip chain, uploaded once.
#pragma once
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/memory.h"
#include "scene/image.h"

namespace tp3 {

// mips[0] is the base level, each next one half the size; the image ends in
// SHADER_READ_ONLY_OPTIMAL, device-local, RGBA8 UNORM (the course's textures are not sRGB).
Image createTexture(Context& ctx, const std::vector<ImageRGBA8>& mips);
// REPEAT wrapping, trilinear filtering, and anisotropy where the device offers it and it is
// asked for.
VkSampler createTextureSampler(Context& ctx, bool anisotropic);

}  // namespace tp3
