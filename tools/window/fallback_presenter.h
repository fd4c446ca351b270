// The shared-memory path with the swapchain behind it. The shm path falls back on its own (a
// mapped buffer, then the X connection's core PutImage); an X error on PutImage too leaves the
// X side for good, and the frames go through a swapchain on the same window from then on, with
// one console line. Its surface is made only then, for the renderer's colour format: a surface
// that does not offer that format leaves the X error to end tp3, as without this.
#pragma once
#include <functional>
#include <memory>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "window/faults.h"
#include "window/presenter.h"

namespace tp3w {

class FallbackPresenter final : public Presenter {
public:
    // shm: the path used first. makeSurface: the window's Vulkan surface, made at the fallback
    // (its caller owns it and destroys it after this presenter). format: the renderer's colour
    // format. faults: the test seam's, for the swapchain (window/faults.h).
    FallbackPresenter(tp3::Context& ctx, std::unique_ptr<Presenter> shm,
                      std::function<VkSurfaceKHR()> makeSurface, VkFormat format, const Faults& faults);
    std::string describe() const override;
    FrameResult drawFrame(tp3::Renderer& r, const tp3::State& s, VkExtent2D framebuffer,
                          Capture* capture) override;
    void framebufferResized() override;

private:
    tp3::Context& ctx_;
    std::unique_ptr<Presenter> current_;
    bool onSwapchain_ = false;
    std::function<VkSurfaceKHR()> makeSurface_;
    VkFormat format_;
    Faults faults_;
};

}  // namespace tp3w
