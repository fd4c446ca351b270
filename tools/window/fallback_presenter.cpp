#include "window/fallback_presenter.h"
#include <cstdio>
#include <stdexcept>
#include <utility>
#include <vector>
#include "gpu/check.h"
#include "window/swapchain_presenter.h"
#include "window/x11_shm.h"

namespace tp3w {
namespace {

// createSwapchain's colour space, with the renderer's format: its pipelines are built for it.
bool surfaceOffers(tp3::Context& ctx, VkSurfaceKHR surface, VkFormat format) {
    uint32_t n = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical, surface, &n, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(n);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx.physical, surface, &n, formats.data()));
    for (const VkSurfaceFormatKHR& f : formats)
        if (f.format == format && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return true;
    return false;
}

}  // namespace

FallbackPresenter::FallbackPresenter(tp3::Context& ctx, std::unique_ptr<Presenter> shm,
                                     std::function<VkSurfaceKHR()> makeSurface, VkFormat format,
                                     const Faults& faults)
    : ctx_(ctx), current_(std::move(shm)), makeSurface_(std::move(makeSurface)), format_(format),
      faults_(faults) {}

std::string FallbackPresenter::describe() const { return current_ ? current_->describe() : "none"; }

void FallbackPresenter::framebufferResized() {
    if (current_) current_->framebufferResized();
}

FrameResult FallbackPresenter::drawFrame(tp3::Renderer& r, const tp3::State& s, VkExtent2D framebuffer,
                                         Capture* capture) {
    if (!current_) throw std::logic_error("no present path left");  // a fallback that threw
    if (onSwapchain_) return current_->drawFrame(r, s, framebuffer, capture);
    try {
        return current_->drawFrame(r, s, framebuffer, capture);
    } catch (const X11Error& e) {
        // The shm path lets out only the errors of its last way, core PutImage: every frame
        // was waited for, so no copy is running when it goes.
        const VkSurfaceKHR surface = makeSurface_();
        if (!surfaceOffers(ctx_, surface, format_)) throw;
        current_.reset();  // waits for the device; the segments and our X connection go
        current_ = std::make_unique<SwapchainPresenter>(ctx_, surface, format_, faults_);
        onSwapchain_ = true;
        std::printf("present: %s: frames go through the %s from now on\n", e.what(), current_->describe().c_str());
        std::fflush(stdout);
        return FrameResult::Retry;  // nothing was shown: the same frame again, on the swapchain
    }
}

}  // namespace tp3w
