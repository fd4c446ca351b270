// Frames in flight on a swapchain: acquire, record through the renderer, submit, present, and
// recreate the swapchain when the surface changes. No GLFW: the caller passes the framebuffer
// size in pixels.
#pragma once
#include <array>
#include <cstdint>
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/swapchain.h"
#include "render/renderer.h"
#include "scene/state.h"

namespace tp3w {

constexpr uint32_t kFramesInFlight = 2;

struct FrameSync {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkSemaphore acquired = VK_NULL_HANDLE;  // per frame in flight: acquire signals it
    VkFence done = VK_NULL_HANDLE;          // the frame's commands, uniforms and slot are free
};

struct Presenter {
    tp3::Context* ctx = nullptr;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    tp3::Swapchain swapchain;
    std::array<FrameSync, kFramesInFlight> frames{};
    uint32_t current = 0;      // the frame in flight to record next (also the renderer's slot)
    bool stale = true;         // recreate the swapchain before the next frame
};

struct Capture {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // row 0 at the top
};

enum class FrameResult { Presented, Skipped };

void createPresenter(Presenter& p, tp3::Context& ctx, VkSurfaceKHR surface, VkFormat format);
void destroyPresenter(Presenter& p);

// Draws s (its width and height replaced by the swapchain's) and presents it. Skipped: nothing
// was presented (a minimised window, or a swapchain that went out of date and was recreated);
// the caller waits for events or tries again. With capture, the presented image is also read
// back (the swapchain must allow TRANSFER_SRC).
FrameResult drawFrame(Presenter& p, tp3::Renderer& r, const tp3::State& s, VkExtent2D framebuffer,
                      Capture* capture = nullptr);

}  // namespace tp3w
