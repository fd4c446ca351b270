#include "window/presenter.h"
#include <cstring>
#include <stdexcept>
#include "gpu/check.h"
#include "gpu/memory.h"

namespace tp3w {
namespace {

using tp3::Buffer;

void toPresent(VkCommandBuffer cmd, VkImage image) {
    tp3::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, 0);
}

// The presented image, copied to a host buffer on its way to PRESENT_SRC.
void recordCapture(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, const Buffer& readback) {
    tp3::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                         VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                         VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                         VK_ACCESS_2_TRANSFER_READ_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer, 1,
                           &region);
    tp3::transitionImage(cmd, image, VK_IMAGE_ASPECT_COLOR_BIT,
                         VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                         VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_NONE, 0);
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

void submit(tp3::Context& ctx, const FrameSync& f, VkSemaphore renderFinished) {
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = f.acquired;
    // The renderer's first use of the image is its layout change at colour-attachment output.
    wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = renderFinished;
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo c{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    c.commandBuffer = f.cmd;
    VkSubmitInfo2 s{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    s.waitSemaphoreInfoCount = 1;
    s.pWaitSemaphoreInfos = &wait;
    s.commandBufferInfoCount = 1;
    s.pCommandBufferInfos = &c;
    s.signalSemaphoreInfoCount = 1;
    s.pSignalSemaphoreInfos = &signal;
    VK_CHECK(vkResetFences(ctx.device, 1, &f.done));
    VK_CHECK(vkQueueSubmit2(ctx.queue, 1, &s, f.done));
}

}  // namespace

void createPresenter(Presenter& p, tp3::Context& ctx, VkSurfaceKHR surface, VkFormat format) {
    p.ctx = &ctx;
    p.surface = surface;
    p.format = format;
    try {
        for (FrameSync& f : p.frames) {
            VkCommandBufferAllocateInfo a{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
            a.commandPool = ctx.commandPool;  // created with RESET_COMMAND_BUFFER
            a.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
            a.commandBufferCount = 1;
            VK_CHECK(vkAllocateCommandBuffers(ctx.device, &a, &f.cmd));
            VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
            VK_CHECK(vkCreateSemaphore(ctx.device, &si, nullptr, &f.acquired));
            VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
            fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;  // the first wait must not block
            VK_CHECK(vkCreateFence(ctx.device, &fi, nullptr, &f.done));
        }
    } catch (...) {
        destroyPresenter(p);
        throw;
    }
}

void destroyPresenter(Presenter& p) {
    if (!p.ctx) return;
    VkDevice dev = p.ctx->device;
    vkDeviceWaitIdle(dev);
    for (FrameSync& f : p.frames) {
        if (f.done) vkDestroyFence(dev, f.done, nullptr);
        if (f.acquired) vkDestroySemaphore(dev, f.acquired, nullptr);
        if (f.cmd) vkFreeCommandBuffers(dev, p.ctx->commandPool, 1, &f.cmd);
    }
    tp3::destroySwapchain(*p.ctx, p.swapchain);
    p = Presenter{};
}

FrameResult drawFrame(Presenter& p, tp3::Renderer& r, const tp3::State& s, VkExtent2D framebuffer,
                      Capture* capture) {
    tp3::Context& ctx = *p.ctx;
    if (p.stale || !p.swapchain.handle) {
        if (framebuffer.width == 0 || framebuffer.height == 0) return FrameResult::Skipped;
        VK_CHECK(vkDeviceWaitIdle(ctx.device));  // no frame may still use the old images
        if (!tp3::createSwapchain(ctx, p.surface, p.format, framebuffer, p.swapchain))
            return FrameResult::Skipped;
        p.stale = false;
    }
    tp3::Swapchain& sc = p.swapchain;
    if (capture && !sc.transferSrc)
        throw std::runtime_error("this surface's images cannot be copied: no screenshot possible");

    tp3::State frame = s;  // the camera's aspect follows the image actually drawn
    frame.width = int(sc.extent.width);
    frame.height = int(sc.extent.height);
    // Uploads and pipeline builds happen here, outside any command buffer.
    const tp3::FramePlan plan = tp3::prepareFrame(r, frame);

    FrameSync& f = p.frames[p.current];
    // The slot's uniforms and command buffer are reused: its previous frame must be done.
    VK_CHECK(vkWaitForFences(ctx.device, 1, &f.done, VK_TRUE, UINT64_MAX));
    uint32_t image = 0;
    const VkResult acquired =
        vkAcquireNextImageKHR(ctx.device, sc.handle, UINT64_MAX, f.acquired, VK_NULL_HANDLE, &image);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        p.stale = true;
        return FrameResult::Skipped;
    }
    if (acquired == VK_SUBOPTIMAL_KHR) p.stale = true;  // still presentable: draw, then recreate
    else if (acquired != VK_SUCCESS) tp3::throwVulkanError("vkAcquireNextImageKHR", acquired);

    Buffer readback;
    if (capture)
        readback = tp3::createBuffer(ctx, VkDeviceSize(sc.extent.width) * sc.extent.height * 4,
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    try {
        VK_CHECK(vkResetCommandBuffer(f.cmd, 0));
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        VK_CHECK(vkBeginCommandBuffer(f.cmd, &begin));
        tp3::recordFrame(r, f.cmd, frame, plan, tp3::renderTargetOf(sc, image), p.current);
        if (capture) recordCapture(f.cmd, sc.images[image], sc.extent, readback);
        else toPresent(f.cmd, sc.images[image]);
        VK_CHECK(vkEndCommandBuffer(f.cmd));
        submit(ctx, f, sc.renderFinished[image]);
    } catch (...) {
        tp3::destroyBuffer(ctx, readback);  // the frame was never submitted
        throw;
    }

    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &sc.renderFinished[image];
    present.swapchainCount = 1;
    present.pSwapchains = &sc.handle;
    present.pImageIndices = &image;
    const VkResult presented = vkQueuePresentKHR(ctx.queue, &present);
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) p.stale = true;
    else if (presented != VK_SUCCESS) tp3::throwVulkanError("vkQueuePresentKHR", presented);

    if (capture) {
        VK_CHECK(vkWaitForFences(ctx.device, 1, &f.done, VK_TRUE, UINT64_MAX));
        *capture = readCapture(readback, sc.extent, sc.format);
        tp3::destroyBuffer(ctx, readback);
    }
    p.current = (p.current + 1) % kFramesInFlight;
    return FrameResult::Presented;
}

}  // namespace tp3w
