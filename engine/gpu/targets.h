// What the renderer draws into: a swapchain image or an offscreen image with readback.
#pragma once
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/memory.h"

namespace tp3 {

// The renderer's view of a target; it leaves the colour image in COLOR_ATTACHMENT_OPTIMAL.
struct RenderTarget {
    VkImage colour = VK_NULL_HANDLE;
    VkImageView colourView = VK_NULL_HANDLE;
    VkFormat colourFormat = VK_FORMAT_UNDEFINED;
    VkImage depth = VK_NULL_HANDLE;
    VkImageView depthView = VK_NULL_HANDLE;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
};

constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
// Whether kDepthFormat can be copied out of an image of optimal tiling (its TRANSFER_SRC format
// feature, which Vulkan makes mandatory for no depth format; lavapipe has it): the filled
// wireframe's transparent frame copies its depth (render/layers.h), and draws its layers apart
// where it cannot.
bool depthCopyable(const Context& ctx);
// The depth images' usage: a transfer source too where depthCopyable.
VkImageUsageFlags depthUsage(const Context& ctx);

struct OffscreenTarget {
    Image colour;
    Image depth;
    Buffer readback;  // host-visible, tightly packed rows
    uint32_t bytesPerPixel = 4;
};

// colourFormat: VK_FORMAT_R8G8B8A8_UNORM (PNG), VK_FORMAT_B8G8R8A8_UNORM (a swapchain's, for
// warming pipelines) or VK_FORMAT_R32G32B32A32_SFLOAT (exact values).
OffscreenTarget createOffscreenTarget(Context& ctx, VkExtent2D extent, VkFormat colourFormat);
void destroyOffscreenTarget(Context& ctx, OffscreenTarget& t);
RenderTarget renderTargetOf(const OffscreenTarget& t);
// After the frame: copy the colour image into the readback buffer, visible to the host.
void recordReadback(VkCommandBuffer cmd, const OffscreenTarget& t);
// The same into any buffer of at least width x height x 4 bytes, tightly packed (the window's
// shared-memory segments); the image goes from COLOR_ATTACHMENT_OPTIMAL to TRANSFER_SRC_OPTIMAL.
void recordCopyToHost(VkCommandBuffer cmd, const Image& colour, VkBuffer buffer);

}  // namespace tp3
