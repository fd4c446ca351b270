#include "gpu/swapchain.h"
#include <algorithm>
#include <stdexcept>
#include "gpu/check.h"

namespace tp3 {
namespace {

VkExtent2D chooseExtent(const VkSurfaceCapabilitiesKHR& caps, VkExtent2D framebuffer) {
    // 0xFFFFFFFF: the surface takes the swapchain's size (Wayland); otherwise it fixes it (X11).
    if (caps.currentExtent.width != UINT32_MAX) return caps.currentExtent;
    return {std::clamp(framebuffer.width, caps.minImageExtent.width, caps.maxImageExtent.width),
            std::clamp(framebuffer.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
}

VkCompositeAlphaFlagBitsKHR chooseCompositeAlpha(VkCompositeAlphaFlagsKHR supported) {
    for (VkCompositeAlphaFlagBitsKHR a :
         {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
          VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR, VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
        if (supported & a) return a;
    throw std::runtime_error("the surface supports no composite alpha mode");
}

// The views, depth image and semaphores that go with sc.handle.
void createPerImage(Context& ctx, Swapchain& sc) {
    uint32_t count = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(ctx.device, sc.handle, &count, nullptr));
    sc.images.resize(count);
    VK_CHECK(vkGetSwapchainImagesKHR(ctx.device, sc.handle, &count, sc.images.data()));
    for (VkImage image : sc.images) {
        VkImageViewCreateInfo v{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        v.image = image;
        v.viewType = VK_IMAGE_VIEW_TYPE_2D;
        v.format = sc.format;
        v.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view;
        VK_CHECK(vkCreateImageView(ctx.device, &v, nullptr, &view));
        sc.views.push_back(view);
        VkSemaphoreCreateInfo s{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore semaphore;
        VK_CHECK(vkCreateSemaphore(ctx.device, &s, nullptr, &semaphore));
        sc.renderFinished.push_back(semaphore);
    }
    sc.depth = createImage(ctx, sc.extent, kDepthFormat, depthUsage(ctx),
                           VK_IMAGE_ASPECT_DEPTH_BIT);
}

void destroyPerImage(Context& ctx, Swapchain& sc) {
    for (VkImageView v : sc.views) vkDestroyImageView(ctx.device, v, nullptr);
    for (VkSemaphore s : sc.renderFinished) vkDestroySemaphore(ctx.device, s, nullptr);
    destroyImage(ctx, sc.depth);
    sc.views.clear();
    sc.renderFinished.clear();
    sc.images.clear();
}

}  // namespace

VkFormat chooseSwapchainFormat(Context& ctx, VkSurfaceKHR surface) {
    uint32_t n = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical, surface, &n, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(n);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical, surface, &n, formats.data()));
    for (VkFormat want : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
        for (const VkSurfaceFormatKHR& f : formats)
            if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return want;
    throw std::runtime_error("the window surface offers neither B8G8R8A8_UNORM nor R8G8B8A8_UNORM");
}

bool createSwapchain(Context& ctx, VkSurfaceKHR surface, VkFormat format, VkExtent2D framebuffer,
                     Swapchain& sc) {
    VkBool32 presentable = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical, ctx.queueFamily, surface, &presentable));
    if (!presentable) throw std::runtime_error("the graphics queue cannot present to the window");
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx.physical, surface, &caps));
    const VkExtent2D extent = chooseExtent(caps, framebuffer);
    if (extent.width == 0 || extent.height == 0) {
        destroySwapchain(ctx, sc);
        return false;
    }

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    // One more than the minimum so the CPU rarely waits for the presentation engine.
    info.minImageCount = caps.minImageCount + 1;
    if (caps.maxImageCount > 0) info.minImageCount = std::min(info.minImageCount, caps.maxImageCount);
    info.imageFormat = format;
    info.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    info.imageExtent = extent;
    info.imageArrayLayers = 1;
    const bool transferSrc = caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                      (transferSrc ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = chooseCompositeAlpha(caps.supportedCompositeAlpha);
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available, no tearing, paced
    info.clipped = VK_TRUE;
    info.oldSwapchain = sc.handle;

    Swapchain fresh;
    fresh.format = format;
    fresh.extent = extent;
    fresh.transferSrc = transferSrc;
    VK_CHECK(vkCreateSwapchainKHR(ctx.device, &info, nullptr, &fresh.handle));
    destroySwapchain(ctx, sc);  // retired by the creation above; the device is idle
    try {
        createPerImage(ctx, fresh);
    } catch (...) {
        destroySwapchain(ctx, fresh);
        throw;
    }
    sc = fresh;
    return true;
}

void destroySwapchain(Context& ctx, Swapchain& sc) {
    destroyPerImage(ctx, sc);
    if (sc.handle) vkDestroySwapchainKHR(ctx.device, sc.handle, nullptr);
    sc = Swapchain{};
}

RenderTarget renderTargetOf(const Swapchain& sc, uint32_t image) {
    return {sc.images.at(image), sc.views.at(image), sc.format,
            sc.depth.image,      sc.depth.view,      sc.depth.format, sc.extent};
}

}  // namespace tp3
