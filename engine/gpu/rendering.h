// Dynamic rendering's begin, in one place: the attachments and the VkRenderingInfo that every
// pass (the scene, a band of the lists, their resolve, the lens's two) starts with.
#pragma once
#include <vulkan/vulkan.h>

namespace tp3 {

// A colour attachment in COLOR_ATTACHMENT_OPTIMAL; clear is used with LOAD_OP_CLEAR.
VkRenderingAttachmentInfo colourAttachment(VkImageView view, VkAttachmentLoadOp load, VkAttachmentStoreOp store,
                                           VkClearColorValue clear = {});
// A depth attachment in DEPTH_ATTACHMENT_OPTIMAL, cleared to 1 with LOAD_OP_CLEAR.
VkRenderingAttachmentInfo depthAttachment(VkImageView view, VkAttachmentLoadOp load, VkAttachmentStoreOp store);
// Begins a rendering over area of one layer, one colour attachment and depth if given.
void beginRendering(VkCommandBuffer cmd, VkRect2D area, const VkRenderingAttachmentInfo& colour,
                    const VkRenderingAttachmentInfo* depth = nullptr);

}  // namespace tp3
