// The swapchain present path: acquire, record through the renderer, submit, present, and
// recreate the swapchain when the surface changes. The path for every GPU; on lavapipe under an
// X server without DRI3 (Xvfb) Mesa sends each frame with xcb_put_image (README, "Presenting").
#pragma once
#include <array>
#include <memory>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/frame_commands.h"
#include "gpu/swapchain.h"
#include "window/faults.h"
#include "window/presenter.h"

namespace tp3w {

class SwapchainPresenter final : public Presenter {
public:
    // format: chooseSwapchainFormat(ctx, surface), the renderer's colour format.
    // faults: the test seam's (window/faults.h); present and submit are used here.
    SwapchainPresenter(tp3::Context& ctx, VkSurfaceKHR surface, VkFormat format, const Faults& faults = {});
    ~SwapchainPresenter() override;
    std::string describe() const override;
    FrameResult drawFrame(tp3::Renderer& r, const tp3::State& s, VkExtent2D framebuffer,
                          Capture* capture) override;
    void framebufferResized() override { stale_ = true; }

private:
    struct InFlight {
        tp3::FrameCommands commands;  // reset with RELEASE_RESOURCES; its fence: the slot is free
        VkSemaphore acquired = VK_NULL_HANDLE;  // acquire signals it, the frame's submit waits
    };
    void destroy();
    // Resets done and submits cmd (none: an empty batch) waiting on acquired and signalling
    // renderFinished (each VK_NULL_HANDLE: none) and done; throws when the submit fails.
    void submit(VkCommandBuffer cmd, VkFence done, VkSemaphore acquired, VkSemaphore renderFinished);
    // A throw between acquire and submit: the acquire's signal is consumed by an empty submit.
    void abandonAcquire(InFlight& f);

    tp3::Context& ctx_;
    VkSurfaceKHR surface_;
    VkFormat format_;
    tp3::Swapchain swapchain_;
    std::array<InFlight, kFramesInFlight> frames_{};
    uint32_t current_ = 0;  // the frame in flight to record next (also the renderer's slot)
    bool stale_ = true;     // recreate the swapchain before the next frame
    Faults faults_;
    int presents_ = 0, submits_ = 0;  // made so far, for faults_
};

}  // namespace tp3w
