#include "render/headless.h"
#include <cstring>
#include <stdexcept>

namespace tp3 {
namespace {

void ensureTarget(Headless& h, const State& s) {
    const VkExtent2D want{uint32_t(s.width), uint32_t(s.height)};
    if (h.target.colour.image && h.target.colour.extent.width == want.width &&
        h.target.colour.extent.height == want.height)
        return;
    destroyOffscreenTarget(h.ctx, h.target);
    h.target = createOffscreenTarget(h.ctx, want, h.format);
}

const void* render(Headless& h, const State& s) {
    if (s.width <= 0 || s.height <= 0) throw std::runtime_error("frame size must be positive");
    ensureTarget(h, s);
    // Lists that overflowed: grown or cut into bands, and the same frame drawn again (the
    // window's presenters do the same before they show it).
    drawUntilListsHold(h.renderer, s, prepareFrame(h.renderer, s), 0, [&](const FramePlan& plan) {
        VkCommandBuffer cmd = beginFrameCommands(h.commands);
        recordFrame(h.renderer, cmd, s, plan, renderTargetOf(h.target), 0);
        recordReadback(cmd, h.target);
        submitAndWait(h.ctx, h.commands);
    });
    return h.target.readback.mapped;
}

}  // namespace

void createHeadless(Headless& h, const ContextOptions& options, VkFormat format,
                    const RendererOptions& rendererOptions) {
    h.format = format;
    createContext(h.ctx, options);
    try {
        createFrameCommands(h.ctx, h.commands);
        createRenderer(h.renderer, h.ctx, format, 1, rendererOptions);
    } catch (...) {
        destroyFrameCommands(h.ctx, h.commands);
        destroyContext(h.ctx);
        throw;
    }
}

void destroyHeadless(Headless& h) {
    if (!h.ctx.device) return;
    destroyRenderer(h.renderer);  // waits for the device
    destroyOffscreenTarget(h.ctx, h.target);
    destroyFrameCommands(h.ctx, h.commands);
    destroyContext(h.ctx);
}

void drawFrame(Headless& h, const State& s) { render(h, s); }

void renderFrameInto(Headless& h, const State& s, FrameRGBA8& out) {
    if (h.format != VK_FORMAT_R8G8B8A8_UNORM) throw std::logic_error("renderFrame needs an RGBA8 target");
    const void* data = render(h, s);
    out.width = s.width;
    out.height = s.height;
    out.rgba.resize(size_t(s.width) * s.height * 4);  // no reallocation while the size stays
    std::memcpy(out.rgba.data(), data, out.rgba.size());
}

FrameRGBA8 renderFrame(Headless& h, const State& s) {
    FrameRGBA8 f;
    renderFrameInto(h, s, f);
    return f;
}

FrameRGBA32F renderFrameFloat(Headless& h, const State& s) {
    if (h.format != VK_FORMAT_R32G32B32A32_SFLOAT)
        throw std::logic_error("renderFrameFloat needs an RGBA32F target");
    const void* data = render(h, s);
    FrameRGBA32F f{s.width, s.height, std::vector<float>(size_t(s.width) * s.height * 4)};
    std::memcpy(f.rgba.data(), data, f.rgba.size() * sizeof(float));
    return f;
}

}  // namespace tp3
