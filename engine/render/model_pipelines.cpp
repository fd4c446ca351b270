#include "render/model_pipelines.h"
#include <chrono>
#include <cstdio>
#include "gpu/pipelines.h"
#include "gpu/targets.h"
#include "render/warmup.h"

namespace tp3 {

std::string describe(const PipelineKey& k) {
    std::string d = k.constants == kUberSpecialization ? "uber" : "specialized";
    d += "[";
    for (size_t i = 0; i < k.constants.size(); ++i) d += (i ? "," : "") + std::to_string(k.constants[i]);
    d += "]";
    if (k.lambert) d += "+geometry";
    if (k.wireframe) d += "+wireframe";
    if (k.blend) d += k.cull == VK_CULL_MODE_FRONT_BIT ? "+blend/back-faces" : "+blend/front-faces";
    return d;
}

namespace {

VkPipeline build(Context& ctx, const PipelineSources& s, const PipelineKey& key) {
    PipelineDesc d;
    d.vertex = s.vertex;
    d.geometry = key.lambert ? s.geometry : VK_NULL_HANDLE;
    d.fragment = s.fragment;
    d.polygonMode = key.wireframe && s.fillModeNonSolid ? VK_POLYGON_MODE_LINE : VK_POLYGON_MODE_FILL;
    d.cullMode = key.cull;
    d.blend = key.blend;
    d.colourFormat = s.colourFormat;
    d.depthFormat = s.depthFormat;
    d.cache = s.cache;
    if (key.constants != kUberSpecialization)
        d.specialization.assign(key.constants.begin(), key.constants.end());
    return createGraphicsPipeline(ctx, s.layout, d);
}

// Moves finished workers' pipelines into ready; with wait, waits for all of them. Each future
// leaves the map before its result is read, so a failure cannot leave an empty future behind.
void collect(ModelPipelines& m, bool wait) {
    for (auto it = m.building.begin(); it != m.building.end();) {
        if (!wait && it->second.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
            ++it;
            continue;
        }
        const PipelineKey key = it->first;
        std::future<VkPipeline> result = std::move(it->second);
        it = m.building.erase(it);
        try {
            m.ready[key] = result.get();
            m.built.push_back(key);
        } catch (const std::exception& e) {
            m.failed.insert(key);
            std::fprintf(stderr, "tp3: warning: building %s failed (%s); the uber pipeline draws it\n",
                         describe(key).c_str(), e.what());
        }
    }
}

}  // namespace

VkPipeline pipelineForKey(Context& ctx, ModelPipelines& m, const PipelineKey& key) {
    auto it = m.ready.find(key);
    if (it != m.ready.end()) return it->second;
    VkPipeline p = build(ctx, m.sources, key);
    m.ready[key] = p;
    m.built.push_back(key);
    return p;
}

VkPipeline pipelineFor(Context& ctx, ModelPipelines& m, const Effects& effects, PipelineKey pass,
                       const State* state, bool* fallback) {
    if (fallback) *fallback = false;
    pass.constants = kUberSpecialization;
    if (m.shading == Shading::Uber) return pipelineForKey(ctx, m, pass);
    PipelineKey variant = pass;
    variant.constants = specializationOf(effects);
    if (m.shading == Shading::Specialized) return pipelineForKey(ctx, m, variant);

    collect(m, false);
    if (auto it = m.ready.find(variant); it != m.ready.end()) return it->second;
    if (!m.building.count(variant) && !m.failed.count(variant)) {
        // By value: the worker owns its copies (the renderer may replace its own meanwhile).
        m.building[variant] = std::async(
            std::launch::async, [&ctx, sources = m.sources, variant, warm = m.warm,
                                 before = m.beforeBuild, s = state ? *state : State{}, drawIt = state != nullptr] {
                if (before) before(variant);
                VkPipeline p = build(ctx, sources, variant);
                if (warm && drawIt) warmDraw(*warm, s);
                return p;
            });
    }
    ++m.fallbackDraws;
    if (fallback) *fallback = true;
    return pipelineForKey(ctx, m, pass);
}

void finishBuilding(Context&, ModelPipelines& m) { collect(m, true); }

void destroyModelPipelines(Context& ctx, ModelPipelines& m) {
    collect(m, true);  // no worker may still use the modules or the cache below
    for (auto& [key, p] : m.ready) vkDestroyPipeline(ctx.device, p, nullptr);
    for (VkShaderModule s : {m.sources.vertex, m.sources.geometry, m.sources.fragment})
        if (s) vkDestroyShaderModule(ctx.device, s, nullptr);
    m.ready.clear();
    m.sources.vertex = m.sources.geometry = m.sources.fragment = VK_NULL_HANDLE;
}

}  // namespace tp3
