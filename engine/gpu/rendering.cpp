#include "gpu/rendering.h"

namespace tp3 {

VkRenderingAttachmentInfo colourAttachment(VkImageView view, VkAttachmentLoadOp load, VkAttachmentStoreOp store,
                                           VkClearColorValue clear) {
    VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    a.imageView = view;
    a.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    a.loadOp = load;
    a.storeOp = store;
    a.clearValue.color = clear;
    return a;
}

VkRenderingAttachmentInfo depthAttachment(VkImageView view, VkAttachmentLoadOp load, VkAttachmentStoreOp store) {
    VkRenderingAttachmentInfo a{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    a.imageView = view;
    a.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    a.loadOp = load;
    a.storeOp = store;
    a.clearValue.depthStencil = {1.0f, 0};
    return a;
}

void beginRendering(VkCommandBuffer cmd, VkRect2D area, const VkRenderingAttachmentInfo& colour,
                    const VkRenderingAttachmentInfo* depth) {
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = area;
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &colour;
    info.pDepthAttachment = depth;
    vkCmdBeginRendering(cmd, &info);
}

}  // namespace tp3
