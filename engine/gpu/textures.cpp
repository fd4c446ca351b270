#include "gpu/textures.h"
#include <algorithm>
#include <cstring>
#include <stdexcept>
#include "gpu/check.h"

namespace tp3 {

Image createTexture(Context& ctx, const std::vector<ImageRGBA8>& mips) {
    if (mips.empty() || mips[0].width <= 0 || mips[0].height <= 0)
        throw std::invalid_argument("createTexture: no image");
    VkDeviceSize total = 0;
    for (const ImageRGBA8& m : mips) total += m.rgba.size();
    Buffer staging = createBuffer(ctx, total, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    std::vector<VkBufferImageCopy> regions;
    VkDeviceSize offset = 0;
    for (uint32_t level = 0; level < mips.size(); ++level) {
        const ImageRGBA8& m = mips[level];
        std::memcpy(static_cast<uint8_t*>(staging.mapped) + offset, m.rgba.data(), m.rgba.size());
        VkBufferImageCopy r{};
        r.bufferOffset = offset;
        r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
        r.imageExtent = {uint32_t(m.width), uint32_t(m.height), 1};
        regions.push_back(r);
        offset += m.rgba.size();
    }
    const uint32_t levels = uint32_t(mips.size());
    Image img;
    try {
        img = createImage(ctx, {uint32_t(mips[0].width), uint32_t(mips[0].height)},
                          VK_FORMAT_R8G8B8A8_UNORM,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                          VK_IMAGE_ASPECT_COLOR_BIT, levels);
        submitOnce(ctx, [&](VkCommandBuffer cmd) {
            transitionImage(cmd, img.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                            VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, {VK_PIPELINE_STAGE_2_NONE, 0},
                            {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT}, levels);
            vkCmdCopyBufferToImage(cmd, staging.buffer, img.image,
                                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(regions.size()),
                                   regions.data());
            transitionImage(cmd, img.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                            {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
                            {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                             VK_ACCESS_2_SHADER_SAMPLED_READ_BIT},
                            levels);
        });
    } catch (...) {
        destroyBuffer(ctx, staging);
        destroyImage(ctx, img);
        throw;
    }
    destroyBuffer(ctx, staging);
    return img;
}

VkSampler createTextureSampler(Context& ctx, TextureFilter filter) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    const bool nearest = filter == TextureFilter::Nearest;
    info.magFilter = info.minFilter = nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
    info.mipmapMode = nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR;
    // The white texel is the whole texture: no wrapping to compute.
    info.addressModeU = info.addressModeV = info.addressModeW =
        nearest ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE : VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.maxLod = nearest ? 0.0f : VK_LOD_CLAMP_NONE;
    if (filter == TextureFilter::Anisotropic && ctx.features.samplerAnisotropy) {
        info.anisotropyEnable = VK_TRUE;
        info.maxAnisotropy = std::min(16.0f, ctx.properties.limits.maxSamplerAnisotropy);
    }
    VkSampler s;
    VK_CHECK(vkCreateSampler(ctx.device, &info, nullptr, &s));
    return s;
}

}  // namespace tp3
