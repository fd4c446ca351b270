#include "render/shader_sets.h"
#include <stdexcept>
#include "gpu/shaders.h"
#include "render/first_draws.h"
#include "render/pass_shape.h"

namespace tp3 {
namespace {

// The renderer's pipelines and the set's change places (moves only).
void swapShaderSet(Renderer& r, ShaderSet& set) {
    std::swap(r.modelPipelines, set.model);
    std::swap(r.overlays, set.overlays);
    std::swap(r.layersResolve, set.resolve);
    std::swap(r.lensShaders, set.lens);
}

}  // namespace

const std::vector<std::string>& shaderStageNames() {
    static const std::vector<std::string> names{"model.vert",         "model.geom",      "model.frag",
                                                "line.vert",          "line.frag",       "model_partial.frag",
                                                "fullscreen.vert",    "layers_resolve.frag",
                                                "exact.frag",         "lens.frag",       "model_lines.geom",
                                                "layers_tiles.vert",  "model_merged.frag"};
    return names;
}

std::vector<std::vector<uint32_t>> builtShaderSpirv() {
    std::vector<std::vector<uint32_t>> spirv;
    for (const std::string& name : shaderStageNames())
        spirv.push_back(readSpirv(spirvDirectory() + "/" + name + ".spv"));
    return spirv;
}

void initModelPipelines(const Renderer& r, const std::vector<std::vector<uint32_t>>& spirv,
                        const PipelineSettings& settings, ModelPipelines& m) {
    Context& ctx = *r.ctx;
    m = ModelPipelines{};
    m.settings = settings;
    m.sources.layout = r.layout;
    m.sources.colourFormat = r.colourFormat;
    m.sources.depthFormat = kDepthFormat;
    m.sources.fillModeNonSolid = ctx.features.fillModeNonSolid;
    m.sources.cache = r.pipelineCache.cache;
    m.sources.vertex = createShaderModule(ctx, spirv.at(0));
    // A geometry stage's module needs the feature; without it Lambert uses derivatives.
    if (ctx.features.geometryShader) m.sources.geometry = createShaderModule(ctx, spirv.at(1));
    if (r.wireframe == WireframeStyle::GeometryLines) m.sources.lineGeometry = createShaderModule(ctx, spirv.at(10));
    m.sources.fragment = createShaderModule(ctx, spirv.at(2));
    m.sources.partialFragment = createShaderModule(ctx, spirv.at(5));
    m.sources.mergedFragment = createShaderModule(ctx, spirv.at(12));
}

void buildUberPipelines(const Renderer& r, ModelPipelines& m) {
    for (bool lambert : {false, true}) {
        if (lambert && !r.ctx->features.geometryShader) continue;
        for (bool wireframe : {false, true})
            for (WireframeStyle style : wireframe ? wireframeStyles(r) : std::vector{WireframeStyle::PolygonLines}) {
                pipelineForKey(*r.ctx, m, {kUberSpecialization, lambert, wireframe, ModelLayer::All, style});
                for (ModelLayer layer : transparentLayers(r, mergedLayers(r, wireframe, style)))
                    pipelineForKey(*r.ctx, m, {kUberSpecialization, lambert, wireframe, layer, style});
            }
    }
}

ShaderSetRecipe shaderSetRecipe(const Renderer& r, const State* current) {
    const ModelPipelines& m = r.modelPipelines;
    ShaderSetRecipe recipe;
    recipe.settings = m.settings;
    // Every über stage layout, plus what was in use, except in hybrid mode: there the current
    // frame's variants only, the others made again by the workers as frames ask for them.
    // Rebuilding a long session's variants here froze the window (the hybrid soak: 7 s for 152
    // variants).
    if (m.settings.shading != Shading::Hybrid) {
        for (const auto& [key, p] : m.ready) recipe.keep.push_back(key);
    } else if (current) {
        recipe.keep = variantKeysOf(r, *current);
        recipe.current = *current;
    }
    return recipe;
}

std::unique_ptr<ShaderSet> buildShaderSet(const Renderer& r, const ShaderSetRecipe& recipe,
                                          const std::vector<std::vector<uint32_t>>& spirv) {
    if (spirv.size() != shaderStageNames().size())
        throw std::invalid_argument("replaceShaders: one SPIR-V blob per stage is needed");
    Context& ctx = *r.ctx;
    auto set = std::make_unique<ShaderSet>();
    try {
        set->overlays = buildOverlays(ctx, r.layout, r.colourFormat, spirv.at(3), spirv.at(4));
        set->resolve = buildLayersResolve(ctx, r.layers, r.layout, r.colourFormat, spirv.at(11), spirv.at(7));
        // The lens's pipelines now too (pipelinesNow): a broken exact.frag or lens.frag is found
        // by the reload, not by the next frame that turns the lens on.
        set->lens = buildLensShaders(ctx, r.lens, r.layout, r.colourFormat, r.pipelineCache.cache, spirv.at(6),
                                     spirv.at(8), spirv.at(9), true);
        initModelPipelines(r, spirv, recipe.settings, set->model);
        for (const PipelineKey& key : recipe.keep) pipelineForKey(ctx, set->model, key);
        buildUberPipelines(r, set->model);
        set->current = recipe.current;
        set->identity = drawnBeforeIdentity(ctx.properties, spirv);
    } catch (...) {
        destroyShaderSet(ctx, *set);
        throw;
    }
    return set;
}

void destroyShaderSet(Context& ctx, ShaderSet& set) {
    destroyModelPipelines(ctx, set.model);
    destroyOverlays(ctx, set.overlays);
    destroyLayersResolve(ctx, set.resolve);
    destroyLensShaders(ctx, set.lens);
}

bool warmShaderSetStep(Renderer& r, ShaderSet& set, const State& like) {
    if (!warmDrawsOn(r) || set.model.settings.shading == Shading::Specialized) return false;
    const std::vector<State> states = warmUpStates(r, like);
    const bool current = set.warmed == states.size() && set.current;  // last, with its variants
    if (set.warmed >= states.size() && !current) return false;
    swapShaderSet(r, set);
    r.modelPipelines.uberOnly = !current;
    try {
        warmFrame(r, current ? *set.current : states[set.warmed]);
    } catch (...) {
        r.modelPipelines.uberOnly = false;
        swapShaderSet(r, set);
        throw;
    }
    r.modelPipelines.uberOnly = false;
    swapShaderSet(r, set);
    ++set.warmed;
    return true;
}

void installShaderSet(Renderer& r, ShaderSet& set) {
    Context& ctx = *r.ctx;
    swapShaderSet(r, set);
    // Edited shaders: their variants compile again at their first draws (the same SPIR-V as
    // before, a reload that changed nothing, keeps what was drawn).
    restartDrawnBefore(r.drawnBefore, set.identity);
    // The previous set's workers (idle-priority ones may get no core for seconds on a busy
    // machine) finish unwaited, with the modules they read, their pipelines destroyed then.
    handOverWorkers(set.model, r.modelPipelines);
    destroyShaderSet(ctx, set);  // the previous pipelines
}

void replaceShaders(Renderer& r, const std::vector<std::vector<uint32_t>>& spirv) {
    finishBuilding(*r.ctx, r.modelPipelines);  // no worker still builds from the old modules
    std::unique_ptr<ShaderSet> set = buildShaderSet(r, shaderSetRecipe(r), spirv);
    try {
        while (warmShaderSetStep(r, *set, State{})) {}
    } catch (...) {
        destroyShaderSet(*r.ctx, *set);
        throw;
    }
    installShaderSet(r, *set);
}

}  // namespace tp3
