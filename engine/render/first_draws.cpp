#include "render/first_draws.h"
#include <algorithm>
#include <chrono>
#include "gpu/frame_commands.h"
#include "io/texture_io.h"
#include "render/pass_shape.h"
#include "render/scene_resources.h"
#include "render/shader_sets.h"

namespace tp3 {

bool warmDrawsOn(const Renderer& r) {
    return r.options.warmDraws && r.ctx && r.ctx->properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

double firstDrawSeconds(const Renderer& r, const std::vector<PipelineKey>& variants) {
    if (allDrawnBefore(r.drawnBefore, variants)) return r.warmDrawSeconds;
    return std::max(r.warmDrawSeconds, r.coldDrawSeconds);
}

void warmFrame(Renderer& r, const State& s, const std::vector<PipelineKey>& variants) {
    Context& ctx = *r.ctx;
    const auto start = std::chrono::steady_clock::now();
    // Small: llvmpipe's code does not depend on the target's size, only on its formats.
    if (!r.warmTarget.colour.image) r.warmTarget = createOffscreenTarget(ctx, {16, 16}, r.colourFormat);
    if (!r.warmCommands.cmd) createFrameCommands(ctx, r.warmCommands);
    // The plan of the frame itself (its size: the same passes, culls and layers), without the
    // lens: the lens draws the frame into an image of the same formats, so the model's code is
    // the same, and the lens's own images, numbers and per-slot records stay the window's.
    State w = s;
    w.lens = LensFrame;
    const std::optional<LensStats> lensNumbers = r.lastLensStats;
    FramePlan plan = prepareWarmPlan(r, w, r.warmTarget.colour.extent);
    VkCommandBuffer cmd = beginFrameCommands(r.warmCommands);
    recordFrame(r, cmd, w, plan, renderTargetOf(r.warmTarget), r.warmSlot);
    submitAndWait(ctx, r.warmCommands);
    r.lastLensStats = lensNumbers;
    ++r.warmFrames;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // A slow one is remembered for a while (Mesa's cache cold, the next is likely slow too),
    // then forgotten as quick ones follow: the expected cost errs on the long side. Variants
    // never drawn here have a memory of their own, with a floor: a cheap one says little of
    // the next (render/drawn_before.h).
    if (allDrawnBefore(r.drawnBefore, variants))
        r.warmDrawSeconds = std::max(seconds, r.warmDrawSeconds * 0.75);
    else
        r.coldDrawSeconds = std::max({seconds, r.coldDrawSeconds * 0.75, kColdFirstDrawSeconds});
    for (const PipelineKey& k : variants) noteDrawn(r.drawnBefore, k);
}

FramePlan prepareWarmPlan(Renderer& r, const State& s, VkExtent2D small) {
    r.warming = true;
    FramePlan plan;
    try {
        plan = prepareFrame(r, s);
    } catch (...) {
        r.warming = false;
        throw;
    }
    r.warming = false;
    // The resolve over the whole small target, and drawn there whatever the lists hold (one
    // tile): the frame's own rectangle (the model's, at the frame's size) mostly falls outside
    // it, few of its fragments land in it, and a resolve cut to nothing, or an indirect draw of
    // no tile, is never first drawn, so the key that first shows transparent texels compiled it
    // on its frame.
    // One band: the frame's own are rows of the frame's size, outside the small target (review
    // F4: render areas outside it; the code compiled is the same for any band).
    if (plan.layers) *plan.layers = LayersPass{{{0, 0}, small}, 1, true};
    return plan;
}

namespace {

// The first variant a frame has asked for that is made and not yet first drawn (collected
// first); the anticipated ones wait for idle time that can hold their first draw
// (render/anticipation.h).
const PipelineKey* nextAskedVariant(ModelPipelines& m) {
    collectBuilt(m);
    for (const auto& [key, created] : m.created)
        if (!m.speculative.count(key)) return &key;
    return nullptr;
}

}  // namespace

bool warmNextVariant(Renderer& r) {
    ModelPipelines& m = r.modelPipelines;
    const PipelineKey* next = nextAskedVariant(m);
    if (!next) return false;
    // From here prepareFrame picks it for the state that asked.
    const PipelineKey key = *next;
    warmFrame(r, takeCreated(m, key), {key});
    return true;
}

double nextVariantDrawSeconds(Renderer& r) {
    const PipelineKey* next = nextAskedVariant(r.modelPipelines);
    return next ? firstDrawSeconds(r, {*next}) : r.warmDrawSeconds;
}

std::vector<State> warmUpStates(const Renderer& r, const State& like) {
    State base = like;
    if (!r.ctx->features.geometryShader) base.lambertByDerivatives = true;
    // Lines and the marker's triangles: the overlays' pipelines are drawn in every warm frame.
    base.showAxes = base.showLightMarker = true;
    // Each wireframe style the renderer draws, from like's model if it draws in it, else from
    // the first model that does: on llvmpipe the teapot's wireframe is filled edges and the
    // others' polygon-mode lines, and the first frame of the style the warm-up had left out
    // compiled there (the second cube's wireframe after the teapot's: 157 ms, the key table's
    // `m`, Mesa's cache cold). Filled edges from like's model only: another's would make its
    // de-indexed copy (the teapot's, 3 vertices a triangle) at start-up for the warm draw alone,
    // and the mesh cache would drop it later (the über soak's heap fell 7% after frame 2,000).
    std::vector<int> wireframeModels;
    for (WireframeStyle style : wireframeStyles(r)) {
        State w = base;
        w.wireframe = true;
        for (int model = -1; model < ModelCount; ++model) {
            if (model >= 0 && style == WireframeStyle::FilledEdges) break;
            if (model >= 0) w.model = model;  // like's own first
            if (wireframeOf(r, w) != style) continue;
            wireframeModels.push_back(w.model);
            break;
        }
    }
    std::vector<State> states;
    for (int lambert : {0, 1})
        for (bool wireframe : {false, true})
            for (int model : wireframe ? wireframeModels : std::vector{base.model})
                for (int t : {int(TextureNone), int(TextureDice), int(TextureCheckerboard)})
                    for (int black : {int(BlackTexelBlack), int(BlackTexelTransparent)}) {
                        if (t == TextureNone && black == BlackTexelTransparent) continue;  // opaque then
                        if (t != TextureNone && !r.textures.count(t)) continue;  // its file is unusable
                        State s = base;
                        s.model = model;
                        s.varsUnif.typeIllumination = lambert ? Lambert : Gouraud;
                        s.wireframe = wireframe;
                        s.varsUnif.texnumero = t;
                        s.varsUnif.afficheTexelNoir = black;
                        states.push_back(s);
                    }
    return states;
}

WarmUpReport warmUp(Renderer& r, const State& like) {
    WarmUpReport report;
    ModelPipelines& m = r.modelPipelines;
    const int builds = m.mainThreadBuilds;
    for (int t : {TextureDice, TextureCheckerboard}) {
        try {
            prepareTexture(r, t);
        } catch (const TextureError&) {
            // An unusable file: the key that asks for it says so then, and the state stays.
        }
    }
    State base = like;
    if (!r.ctx->features.geometryShader) base.lambertByDerivatives = true;
    for (int model = 0; model < ModelCount; ++model) {
        State s = base;
        s.model = model;
        for (int t : {int(TextureNone), int(TextureDice), int(TextureCheckerboard)}) {
            s.varsUnif.texnumero = t;
            (void)modelMesh(r, s, true);
        }
    }
    if (m.settings.shading != Shading::Specialized) buildUberPipelines(r, m);
    if (m.settings.shading != Shading::Specialized && warmDrawsOn(r)) {
        m.uberOnly = true;  // hybrid: no variant is asked for by these frames
        try {
            for (const State& s : warmUpStates(r, like)) {
                warmFrame(r, s);
                ++report.frames;
            }
        } catch (...) {
            m.uberOnly = false;
            throw;
        }
        m.uberOnly = false;
    }
    report.pipelines = m.mainThreadBuilds - builds;
    return report;
}

}  // namespace tp3
