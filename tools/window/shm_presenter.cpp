#include "window/shm_presenter.h"
#include <cstdio>
#include <cstring>
#include <utility>
#include "gpu/check.h"
#include "gpu/host_import.h"
#include "gpu/targets.h"

namespace tp3w {
namespace {

void say(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

}  // namespace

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
    const std::string size = std::to_string(extent.width) + "x" + std::to_string(extent.height);
    const bool wasSocket = socket_;
    socket_ = shmBroken_;
    if (!socket_) {
        try {
            // The server may still be reading the old segments: it handles our requests in
            // order, so their detach (in resizeSegments) comes after the last ShmPutImage.
            resizeSegments(x_, bytes, size_t(importAlignment_));
            for (ShmSegment& s : x_.segments) s.busy = false;  // fresh segments: nothing reads them
            if (wasSocket) say("present: " + size + " fits in shared memory: frames go through MIT-SHM again");
        } catch (const std::runtime_error& e) {
            // E.g. shmget's EINVAL over kernel.shmmax after a resize: this size goes through the
            // X connection (a copy more in the server); each new size tries segments again.
            socket_ = true;
            if (!wasSocket)
                say("present: no shared-memory segments at " + size + " (" + e.what() +
                    "): frames go through the X connection (PutImage) until a size that fits");
        }
    }
    colour_ = tp3::createImage(ctx_, extent, format_,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT);
    depth_ = tp3::createImage(ctx_, extent, tp3::kDepthFormat,
                              tp3::depthUsage(ctx_), VK_IMAGE_ASPECT_DEPTH_BIT);
    if (!socket_ && importAlignment_) importSegments();
    if (!imported_[0].buffer) readback_ = tp3::createBuffer(ctx_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    extent_ = extent;
}

void ShmPresenter::importSegments() {
    try {
        if (x_.faults.import) throw std::runtime_error("refused by TP3_FAULT");
        for (size_t i = 0; i < kShmSegments; ++i)
            imported_[i] = tp3::importHostBuffer(ctx_, x_.segments[i].data, x_.segments[i].size);
    } catch (const std::exception& e) {
        // A pointer the device cannot take, or no coherent memory type: the copy through a
        // mapped buffer gives the same frames for one memcpy more, so it is used from now on.
        for (tp3::Buffer& b : imported_) tp3::destroyBuffer(ctx_, b);
        importAlignment_ = 0;
        say(std::string("present: the segments cannot be imported as device memory (") + e.what() +
            "): frames are copied through a mapped buffer");
    }
}

void ShmPresenter::waitForSegmentOrFallBack(size_t k) {
    if (!socket_) {
        try {
            waitForSegment(x_, k);
            return;
        } catch (const X11Error& e) {
            // The server refused a request on the segments (a put, a detach): shared memory is
            // not used again. Every frame was waited for (submitAndWait), so no copy is still
            // writing into an imported segment.
            for (tp3::Buffer& b : imported_) tp3::destroyBuffer(ctx_, b);
            dropSegments(x_);
            shmBroken_ = socket_ = true;
            if (!readback_.buffer)
                readback_ = tp3::createBuffer(ctx_, VkDeviceSize(extent_.width) * extent_.height * 4,
                                              VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
            say(std::string("present: ") + e.what() + ": frames go through the X connection (PutImage) from now on");
        }
    }
    pollEvents(x_);  // an X error now, on core PutImage, throws (window/fallback_presenter.h)
}

VkBuffer ShmPresenter::hostBufferFor(size_t k) const {
    return imported_[k].buffer ? imported_[k].buffer : readback_.buffer;
}

void ShmPresenter::show(size_t k, Capture* capture) {
    const size_t bytes = size_t(extent_.width) * extent_.height * 4;
    ShmSegment& segment = x_.segments[k];
    const uint8_t* frame = imported_[k].buffer ? segment.data : static_cast<const uint8_t*>(readback_.mapped);
    if (capture) {  // the frame is in host memory already
        *capture = Capture{int(extent_.width), int(extent_.height), std::vector<uint8_t>(frame, frame + bytes)};
        if (format_ == VK_FORMAT_B8G8R8A8_UNORM)
            for (size_t i = 0; i < bytes; i += 4) std::swap(capture->rgba[i], capture->rgba[i + 2]);
    }
    if (socket_) {
        putPixels(x_, frame, extent_.width, extent_.height);
        return;
    }
    if (!imported_[k].buffer) std::memcpy(segment.data, frame, bytes);
    putSegment(x_, k, extent_.width, extent_.height);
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
    waitForSegmentOrFallBack(k);  // the server has finished reading this segment's previous frame
    const tp3::RenderTarget target{colour_.image, colour_.view, colour_.format,
                                   depth_.image,  depth_.view,  depth_.format, extent_};
    // Drawn again, before it is shown, while its lists overflow.
    tp3::drawUntilListsHold(r, frame, plan, 0, [&](const tp3::FramePlan& p) {
        VkCommandBuffer cmd = tp3::beginFrameCommands(commands_);
        tp3::recordFrame(r, cmd, frame, p, target, 0);  // one frame at a time: slot 0
        tp3::recordCopyToHost(cmd, colour_, hostBufferFor(k));
        tp3::submitAndWait(ctx_, commands_);
    });
    show(k, capture);
    next_ = (k + 1) % kShmSegments;
    return FrameResult::Presented;
}

}  // namespace tp3w
