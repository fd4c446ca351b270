#include "window/shm_presenter.h"
#include <cstring>
#include <utility>
#include "gpu/check.h"
#include "gpu/host_import.h"
#include "gpu/targets.h"

namespace tp3w {

VkFormat shmColourFormat(PixelOrder order) {
    // A 24-bit TrueColor pixel 0x00RRGGBB, little-endian, is the bytes B, G, R, X in memory.
    return order == PixelOrder::BGRX ? VK_FORMAT_B8G8R8A8_UNORM : VK_FORMAT_R8G8B8A8_UNORM;
}

ShmPresenter::ShmPresenter(tp3::Context& ctx, X11Shm x)
    : ctx_(ctx), x_(std::move(x)), format_(shmColourFormat(x_.order)) {
    importAlignment_ = tp3::hostImportAlignment(ctx);
    try {
        tp3::createFrameCommands(ctx, commands_);
    } catch (...) {
        closeX11Shm(x_);
        throw;
    }
}

ShmPresenter::~ShmPresenter() {
    vkDeviceWaitIdle(ctx_.device);
    destroyTargets();
    tp3::destroyFrameCommands(ctx_, commands_);
    closeX11Shm(x_);
}

std::string ShmPresenter::describe() const {
    return std::string("shm (MIT-SHM on ") + x_.display + ", " + std::to_string(kShmSegments) +
           " segments, " +
           (importAlignment_ ? "imported with VK_EXT_external_memory_host"
                             : "copied from a mapped buffer") +
           ")";
}

void ShmPresenter::destroyTargets() {
    for (tp3::Buffer& b : imported_) tp3::destroyBuffer(ctx_, b);  // before the segments go
    tp3::destroyBuffer(ctx_, readback_);
    tp3::destroyImage(ctx_, colour_);
    tp3::destroyImage(ctx_, depth_);
    extent_ = {};
}

void ShmPresenter::createTargets(VkExtent2D extent) {
    destroyTargets();
    const size_t bytes = size_t(extent.width) * extent.height * 4;
    // The server may still be reading the old segments: it handles our requests in order, so
    // their detach (in resizeSegments) comes after the last ShmPutImage from them.
    resizeSegments(x_, bytes, size_t(importAlignment_));
    for (ShmSegment& s : x_.segments) s.busy = false;  // fresh segments: nothing reads them
    colour_ = tp3::createImage(ctx_, extent, format_,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT);
    depth_ = tp3::createImage(ctx_, extent, tp3::kDepthFormat,
                              VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
    if (importAlignment_) {
        for (size_t i = 0; i < kShmSegments; ++i)
            imported_[i] = tp3::importHostBuffer(ctx_, x_.segments[i].data, x_.segments[i].size);
    } else {
        readback_ = tp3::createBuffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    }
    extent_ = extent;
}

FrameResult ShmPresenter::drawFrame(tp3::Renderer& r, const tp3::State& s, VkExtent2D framebuffer,
                                    Capture* capture) {
    if (framebuffer.width == 0 || framebuffer.height == 0) return FrameResult::NotReady;
    if (framebuffer.width != extent_.width || framebuffer.height != extent_.height) {
        try {
            createTargets(framebuffer);
        } catch (...) {
            destroyTargets();  // the next frame tries again from nothing
            throw;
        }
    }
    tp3::State frame = s;
    frame.width = int(extent_.width);
    frame.height = int(extent_.height);
    const tp3::FramePlan plan = tp3::prepareFrame(r, frame);  // outside the command buffer

    const size_t k = next_;
    waitForSegment(x_, k);  // the server has finished reading this segment's previous frame
    ShmSegment& segment = x_.segments[k];
    const tp3::RenderTarget target{colour_.image, colour_.view, colour_.format,
                                   depth_.image,  depth_.view,  depth_.format, extent_};
    // Drawn again, before it is put, while its lists overflow.
    tp3::drawUntilListsHold(r, frame, plan, 0, [&](const tp3::FramePlan& p) {
        VkCommandBuffer cmd = tp3::beginFrameCommands(commands_);
        tp3::recordFrame(r, cmd, frame, p, target, 0);  // one frame at a time: slot 0
        tp3::recordCopyToHost(cmd, colour_, importAlignment_ ? imported_[k].buffer : readback_.buffer);
        tp3::submitAndWait(ctx_, commands_);
    });
    const size_t bytes = size_t(extent_.width) * extent_.height * 4;
    if (!importAlignment_) std::memcpy(segment.data, readback_.mapped, bytes);

    if (capture) {  // the frame is in host memory already
        *capture = Capture{int(extent_.width), int(extent_.height), std::vector<uint8_t>(bytes)};
        std::memcpy(capture->rgba.data(), segment.data, bytes);
        if (format_ == VK_FORMAT_B8G8R8A8_UNORM)
            for (size_t i = 0; i < bytes; i += 4) std::swap(capture->rgba[i], capture->rgba[i + 2]);
    }
    putSegment(x_, k, extent_.width, extent_.height);
    next_ = (k + 1) % kShmSegments;
    return FrameResult::Presented;
}

}  // namespace tp3w
