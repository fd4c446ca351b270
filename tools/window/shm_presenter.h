// The shared-memory present path, for CPU devices on X11: the renderer draws into an offscreen
// image, the frame is copied into an MIT-SHM segment (straight into it where the device imports
// host memory, VK_EXT_external_memory_host; else through a mapped buffer and one memcpy), and
// the X server copies it into the window with ShmPutImage. Two segments: one is read by the
// server while the next frame is drawn into the other, each reused after its completion event.
#pragma once
#include <array>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/frame_commands.h"
#include "gpu/memory.h"
#include "window/presenter.h"
#include "window/x11_shm.h"

namespace tp3w {

// The renderer's colour format for an X visual's pixels (so the copy needs no swizzle).
VkFormat shmColourFormat(PixelOrder order);

class ShmPresenter final : public Presenter {
public:
    // x: opened by openX11Shm; the presenter owns it from here.
    ShmPresenter(tp3::Context& ctx, X11Shm x);
    ~ShmPresenter() override;
    std::string describe() const override;
    FrameResult drawFrame(tp3::Renderer& r, const tp3::State& s, VkExtent2D framebuffer,
                          Capture* capture) override;

private:
    void destroyTargets();
    // Segments of the new size (or, when the system refuses them, the X connection's PutImage
    // for this size), imported where the device can, and the images.
    void createTargets(VkExtent2D extent);
    void importSegments();
    // Waits for segment k; on an X error, leaves shared memory for PutImage for good.
    void waitForSegmentOrFallBack(size_t k);
    VkBuffer hostBufferFor(size_t k) const;  // where the frame is copied: segment k or readback_
    void show(size_t k, Capture* capture);   // the copied frame to the window (and capture)

    tp3::Context& ctx_;
    X11Shm x_;
    VkFormat format_;
    VkDeviceSize importAlignment_ = 0;  // 0: the device cannot import host memory
    VkExtent2D extent_{};
    // One image of each: the frame is finished (fence) before the next is recorded, and the
    // pipelining that matters here, the server reading one frame while the next is drawn, is
    // the segments'.
    tp3::Image colour_, depth_;
    std::array<tp3::Buffer, kShmSegments> imported_{};  // over the segments, when importing
    tp3::Buffer readback_;                              // when not importing
    bool socket_ = false;      // this size goes through PutImage: no segments
    bool shmBroken_ = false;   // an X error on the segments: PutImage from now on
    tp3::FrameCommands commands_;
    size_t next_ = 0;  // the segment the next frame goes into
};

}  // namespace tp3w
