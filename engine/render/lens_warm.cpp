// warmLens (declared in render/first_draws.h): the lens's pipelines made and first drawn before
// the frame that turns the lens on, so that frame pays neither (llvmpipe compiles at the first
// draw, on the queue's thread).
#include "gpu/check.h"
#include "render/first_draws.h"

namespace tp3 {
namespace {

// llvmpipe's code keys on whether each sampled view's dimensions are powers of two
// (../shared/LAVAPIPE.md): the small images are, or are not, as the frame's.
uint32_t warmSide(int side) {
    const bool pot = side > 0 && (side & (side - 1)) == 0;
    return pot ? 16u : 24u;
}

}  // namespace

bool warmLens(Renderer& r, const State& asked) {
    const int shape = exactShapeOf(asked.model);
    if (shape < 0 || r.lensShaders.warmedShapes.count(shape)) return false;
    Context& ctx = *r.ctx;
    prepareLensPipeline(ctx, r.lens, r.lensShaders, r.pipelineCache.cache);
    const VkPipeline exact = exactPipelineFor(ctx, r.lensShaders, r.pipelineCache.cache, shape);
    r.lensShaders.warmedShapes.insert(shape);
    if (!warmDrawsOn(r)) return true;  // other drivers compile in vkCreateGraphicsPipelines

    // The model's frame as the lens draws it (no axes, no marker), prepared at the frame's size
    // (the same passes, and the transparency lists' size unchanged), drawn small.
    State w = asked;
    w.lens = LensFrame;
    w.showAxes = w.showLightMarker = false;
    const std::optional<LensStats> lensNumbers = r.lastLensStats;
    const uint32_t width = warmSide(asked.width), height = warmSide(asked.height);
    const FramePlan plan = prepareWarmPlan(r, w, {width, height});
    // The exact surface at the small size, so that its pass shades pixels.
    State small = asked;
    small.width = int(width);
    small.height = int(height);

    Lens warm = createWarmLens(ctx, r.lens, width, height, r.colourFormat);
    Image out;
    try {
        out = createImage(ctx, {width, height}, r.colourFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                          VK_IMAGE_ASPECT_COLOR_BIT);
        const RenderTarget target{out.image, out.view, out.format, VK_NULL_HANDLE, VK_NULL_HANDLE,
                                  VK_FORMAT_UNDEFINED, out.extent};
        if (!r.warmCommands.cmd) createFrameCommands(ctx, r.warmCommands);
        VkCommandBuffer cmd = beginFrameCommands(r.warmCommands);
        recordLensBegin(cmd, warm, 0);
        recordFrame(r, cmd, w, plan, lensFrameTarget(warm), r.warmSlot);
        recordLensEnd(cmd, warm, r.lensShaders, lensPassOf(small, exact, shape), r.slots.at(r.warmSlot).set,
                      target, 0);
        submitAndWait(ctx, r.warmCommands);
    } catch (...) {
        destroyImage(ctx, out);
        destroyWarmLens(ctx, warm);
        r.lastLensStats = lensNumbers;
        throw;
    }
    destroyImage(ctx, out);
    destroyWarmLens(ctx, warm);
    r.lastLensStats = lensNumbers;  // recordFrame forgot them: the window's, not this draw's
    ++r.warmFrames;
    return true;
}

}  // namespace tp3
