#include "gpu/targets.h"
#include <stdexcept>
#include "gpu/check.h"

namespace tp3 {

OffscreenTarget createOffscreenTarget(Context& ctx, VkExtent2D extent, VkFormat colourFormat) {
    const bool eightBit = colourFormat == VK_FORMAT_R8G8B8A8_UNORM || colourFormat == VK_FORMAT_B8G8R8A8_UNORM;
    if (!eightBit && colourFormat != VK_FORMAT_R32G32B32A32_SFLOAT)
        throw std::runtime_error("offscreen target: unsupported colour format");
    OffscreenTarget t;
    t.bytesPerPixel = eightBit ? 4 : 16;
    try {
        t.colour = createImage(ctx, extent, colourFormat,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT);
        t.depth = createImage(ctx, extent, kDepthFormat, depthUsage(ctx),
                              VK_IMAGE_ASPECT_DEPTH_BIT);
        t.readback = createBuffer(ctx, VkDeviceSize(extent.width) * extent.height * t.bytesPerPixel,
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    } catch (...) {
        destroyOffscreenTarget(ctx, t);
        throw;
    }
    return t;
}

void destroyOffscreenTarget(Context& ctx, OffscreenTarget& t) {
    destroyImage(ctx, t.colour);
    destroyImage(ctx, t.depth);
    destroyBuffer(ctx, t.readback);
}

bool depthCopyable(const Context& ctx) {
    VkFormatProperties p{};
    vkGetPhysicalDeviceFormatProperties(ctx.physical, kDepthFormat, &p);
    return (p.optimalTilingFeatures & VK_FORMAT_FEATURE_TRANSFER_SRC_BIT) != 0;
}

VkImageUsageFlags depthUsage(const Context& ctx) {
    return VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | (depthCopyable(ctx) ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
}

RenderTarget renderTargetOf(const OffscreenTarget& t) {
    return {t.colour.image, t.colour.view, t.colour.format,
            t.depth.image, t.depth.view, t.depth.format, t.colour.extent};
}

void recordCopyToHost(VkCommandBuffer cmd, const Image& colour, VkBuffer buffer) {
    transitionImage(cmd, colour.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                    {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                    {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {colour.extent.width, colour.extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, colour.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
    hostReadBarrier(cmd, buffer);
}

void recordReadback(VkCommandBuffer cmd, const OffscreenTarget& t) {
    recordCopyToHost(cmd, t.colour, t.readback.buffer);
}

}  // namespace tp3
