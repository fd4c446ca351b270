#include "window/swapchain_presenter.h"
#include <cstring>
#include <stdexcept>
#include "gpu/check.h"
#include "gpu/memory.h"

namespace tp3w {
namespace {

using tp3::Buffer;

void toPresent(VkCommandBuffer cmd, VkImage image) {
    tp3::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                         VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                         {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                         {VK_PIPELINE_STAGE_2_NONE, 0});
}

// The presented image, copied to a host buffer on its way to PRESENT_SRC.
void recordCapture(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, const Buffer& readback) {
    tp3::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT},
                         {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1,
                           &region);
    tp3::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, {VK_PIPELINE_STAGE_2_COPY_BIT, 0},
                         {VK_PIPELINE_STAGE_2_NONE, 0});
    tp3::hostReadBarrier(cmd, readback.buffer);
}

Capture readCapture(const Buffer& readback, VkExtent2D extent, VkFormat format) {
    Capture c{int(extent.width), int(extent.height),
              std::vector<uint8_t>(size_t(extent.width) * extent.height * 4)};
    std::memcpy(c.rgba.data(), readback.mapped, c.rgba.size());
    if (format == VK_FORMAT_B8G8R8A8_UNORM)
        for (size_t i = 0; i < c.rgba.size(); i += 4) std::swap(c.rgba[i], c.rgba[i + 2]);
    return c;
}

// The screenshot's host buffer, destroyed on every way out of drawFrame (a present that fails
// throws past the capture): at once when no copy into it can still be running, else after the
// fence of the submit that copies into it.
struct Readback {
    tp3::Context& ctx;
    Buffer buffer;
    // Set only once a submit copying into the buffer was made and not waited for (a layered
    // frame waits for each): a submit that fails leaves its fence reset with nothing to signal
    // it, and a wait on it would never end (an error exit that hangs).
    VkFence submittedWith = VK_NULL_HANDLE;
    explicit Readback(tp3::Context& c) : ctx(c) {}
    Readback(const Readback&) = delete;
    Readback& operator=(const Readback&) = delete;
    ~Readback() {
        if (!buffer.buffer) return;
        // A destructor cannot throw: a failed wait (a lost device) leaves nothing to wait for.
        if (submittedWith) (void)vkWaitForFences(ctx.device, 1, &submittedWith, VK_TRUE, UINT64_MAX);
        tp3::destroyBuffer(ctx, buffer);
    }
};

}  // namespace

void SwapchainPresenter::submit(VkCommandBuffer cmd, VkFence done, VkSemaphore acquired,
                                VkSemaphore renderFinished) {
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = acquired;
    // The renderer's first use of the image is its layout change at colour-attachment output.
    wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = renderFinished;
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo c{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    c.commandBuffer = cmd;
    VkSubmitInfo2 s{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    s.waitSemaphoreInfoCount = acquired ? 1 : 0;
    s.pWaitSemaphoreInfos = &wait;
    s.commandBufferInfoCount = cmd ? 1 : 0;
    s.pCommandBufferInfos = &c;
    s.signalSemaphoreInfoCount = renderFinished ? 1 : 0;
    s.pSignalSemaphoreInfos = &signal;
    VK_CHECK(vkResetFences(ctx_.device, 1, &done));
    const bool fault = ++submits_ == faults_.submit;  // window/faults.h
    const VkResult r = fault ? VK_ERROR_OUT_OF_DEVICE_MEMORY : vkQueueSubmit2(ctx_.queue, 1, &s, done);
    if (r != VK_SUCCESS) tp3::throwVulkanError("vkQueueSubmit2", r);
}

SwapchainPresenter::SwapchainPresenter(tp3::Context& ctx, VkSurfaceKHR surface, VkFormat format,
                                       const Faults& faults)
    : ctx_(ctx), surface_(surface), format_(format), faults_(faults) {
    try {
        for (InFlight& f : frames_) {
            tp3::createFrameCommands(ctx, f.commands, true);  // the first wait must not block
            VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
            VK_CHECK(vkCreateSemaphore(ctx.device, &si, nullptr, &f.acquired));
        }
    } catch (...) {
        destroy();
        throw;
    }
}

SwapchainPresenter::~SwapchainPresenter() { destroy(); }

void SwapchainPresenter::destroy() {
    VkDevice dev = ctx_.device;
    // Without VK_EXT_swapchain_maintenance1 (lavapipe 22.3 has none) nothing says when a present
    // has finished waiting on its renderFinished semaphore (Vulkan-Docs issues 152, 1678, 2007).
    // Idling the device is the accepted practice, which the validation layer also takes as
    // retiring them, and on Mesa it is exact: its present waits on them with a queue submit.
    vkDeviceWaitIdle(dev);
    for (InFlight& f : frames_) {
        if (f.acquired) vkDestroySemaphore(dev, f.acquired, nullptr);
        tp3::destroyFrameCommands(ctx_, f.commands);
        f = InFlight{};
    }
    tp3::destroySwapchain(ctx_, swapchain_);
}

std::string SwapchainPresenter::describe() const {
    return "swapchain (VK_KHR_swapchain, FIFO)";
}

void SwapchainPresenter::abandonAcquire(InFlight& f) {
    // The acquire left a signal pending on f.acquired: waiting for it in an empty batch (fenced,
    // so the slot's next wait still works) makes the semaphore reusable and destroyable. The
    // acquired image is never presented, so the swapchain is recreated before the next frame.
    submit(VK_NULL_HANDLE, f.commands.done, f.acquired, VK_NULL_HANDLE);
    stale_ = true;
}

FrameResult SwapchainPresenter::drawFrame(tp3::Renderer& r, const tp3::State& s,
                                          VkExtent2D framebuffer, Capture* capture) {
    tp3::Context& ctx = ctx_;
    if (stale_ || !swapchain_.handle) {
        if (framebuffer.width == 0 || framebuffer.height == 0) return FrameResult::NotReady;
        VK_CHECK(vkDeviceWaitIdle(ctx.device));  // no frame may still use the old images
        if (!tp3::createSwapchain(ctx, surface_, format_, framebuffer, swapchain_))
            return FrameResult::NotReady;
        stale_ = false;
    }
    tp3::Swapchain& sc = swapchain_;
    if (capture && !sc.transferSrc)
        throw std::runtime_error("this surface's images cannot be copied: no screenshot possible");

    tp3::State frame = s;  // the camera's aspect follows the image actually drawn
    frame.width = int(sc.extent.width);
    frame.height = int(sc.extent.height);
    // Uploads and pipeline builds happen here, outside any command buffer and before the
    // acquire, so what can fail for want of a file fails with nothing acquired.
    const tp3::FramePlan plan = tp3::prepareFrame(r, frame);

    InFlight& f = frames_[current_];
    // The slot's uniforms and command buffer are reused: its previous frame must be done.
    VK_CHECK(vkWaitForFences(ctx.device, 1, &f.commands.done, VK_TRUE, UINT64_MAX));
    uint32_t image = 0;
    const VkResult acquired =
        vkAcquireNextImageKHR(ctx.device, sc.handle, UINT64_MAX, f.acquired, VK_NULL_HANDLE, &image);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        stale_ = true;
        return FrameResult::Retry;
    }
    if (acquired == VK_SUBOPTIMAL_KHR) stale_ = true;  // still presentable: draw, then recreate
    else if (acquired != VK_SUCCESS) tp3::throwVulkanError("vkAcquireNextImageKHR", acquired);

    Readback readback(ctx);
    bool submitted = false;
    try {
        if (capture)
            readback.buffer = tp3::createBuffer(ctx, VkDeviceSize(sc.extent.width) * sc.extent.height * 4,
                                                VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
        // A frame with lists is waited for before it is shown, and drawn again into the same
        // image while they overflow; only then is the present's semaphore signalled.
        const tp3::FramePlan drawn = tp3::drawUntilListsHold(r, frame, plan, current_, [&](const tp3::FramePlan& p) {
            VkCommandBuffer cmd = tp3::beginFrameCommands(f.commands);
            tp3::recordFrame(r, cmd, frame, p, tp3::renderTargetOf(sc, image), current_);
            if (capture) recordCapture(cmd, sc.images[image], sc.extent, readback.buffer);
            else toPresent(cmd, sc.images[image]);
            VK_CHECK(vkEndCommandBuffer(cmd));
            const VkSemaphore wait = submitted ? VK_NULL_HANDLE : f.acquired;  // waited on once
            submitted = true;  // from here the fence and the semaphore belong to the submit
            submit(cmd, f.commands.done, wait, p.layers ? VK_NULL_HANDLE : sc.renderFinished[image]);
            if (p.layers)
                VK_CHECK(vkWaitForFences(ctx.device, 1, &f.commands.done, VK_TRUE, UINT64_MAX));
            else readback.submittedWith = f.commands.done;  // the copy may still be running
        });
        if (drawn.layers) submit(VK_NULL_HANDLE, f.commands.done, VK_NULL_HANDLE, sc.renderFinished[image]);
    } catch (...) {
        if (submitted) {  // a redraw failed: the image acquired is never presented
            vkDeviceWaitIdle(ctx.device);
            stale_ = true;
        }
        if (!submitted) abandonAcquire(f);
        throw;
    }

    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &sc.renderFinished[image];
    present.swapchainCount = 1;
    present.pSwapchains = &sc.handle;
    present.pImageIndices = &image;
    VkResult presented = vkQueuePresentKHR(ctx.queue, &present);
    if (++presents_ == faults_.present) presented = VK_ERROR_SURFACE_LOST_KHR;  // window/faults.h
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) stale_ = true;
    else if (presented != VK_SUCCESS) tp3::throwVulkanError("vkQueuePresentKHR", presented);

    if (capture) {
        VK_CHECK(vkWaitForFences(ctx.device, 1, &f.commands.done, VK_TRUE, UINT64_MAX));
        *capture = readCapture(readback.buffer, sc.extent, sc.format);
    }
    current_ = (current_ + 1) % kFramesInFlight;
    return FrameResult::Presented;
}

}  // namespace tp3w
