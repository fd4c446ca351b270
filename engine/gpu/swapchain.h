// The window's target: a FIFO swapchain on a surface, its image views, a depth image of the same
// size and one render-finished semaphore per image. Vulkan only: the surface comes from the
// caller (GLFW in tools/), so nothing here needs a display library.
#pragma once
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/memory.h"
#include "gpu/targets.h"

namespace tp3 {

struct Swapchain {
    VkSwapchainKHR handle = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    std::vector<VkImage> images;
    std::vector<VkImageView> views;
    // Indexed by image, not by frame in flight: a present may still wait on an image's
    // semaphore when another frame is recorded, but not once that image is acquired again.
    std::vector<VkSemaphore> renderFinished;
    // One depth image is enough for every frame in flight: the renderer's depth barrier orders
    // each frame's depth writes after the previous frame's on the one queue.
    Image depth;
    bool transferSrc = false;  // images can be copied out (screenshots)
};

// B8G8R8A8_UNORM or R8G8B8A8_UNORM (UNORM, not SRGB: the course writes linear values to a
// non-sRGB framebuffer, as tp3-dump does). Throws if the surface offers neither. The choice does
// not change when the swapchain is recreated, so one renderer serves every swapchain.
VkFormat chooseSwapchainFormat(Context& ctx, VkSurfaceKHR surface);

// (Re)creates sc for the surface, sized from `framebuffer` (pixels) unless the surface fixes its
// own extent. The device must be idle; the previous swapchain, if any, is retired and destroyed.
// Returns false, leaving sc empty, when the surface has no area (a minimised window).
bool createSwapchain(Context& ctx, VkSurfaceKHR surface, VkFormat format, VkExtent2D framebuffer,
                     Swapchain& sc);
void destroySwapchain(Context& ctx, Swapchain& sc);

RenderTarget renderTargetOf(const Swapchain& sc, uint32_t image);

}  // namespace tp3
