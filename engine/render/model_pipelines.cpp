#include "render/model_pipelines.h"
#include <chrono>
#include "gpu/pipelines.h"
#include "gpu/targets.h"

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

}  // namespace

VkPipeline pipelineForKey(Context& ctx, ModelPipelines& m, const PipelineKey& key) {
    auto it = m.ready.find(key);
    if (it != m.ready.end()) return it->second;
    VkPipeline p = build(ctx, m.sources, key);
    m.ready[key] = p;
    m.built.push_back(key);
    return p;
}

namespace {

// Moves finished workers' pipelines into ready; with wait, waits for all of them.
void collect(ModelPipelines& m, bool wait) {
    for (auto it = m.building.begin(); it != m.building.end();) {
        if (!wait && it->second.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
            ++it;
            continue;
        }
        VkPipeline p = it->second.get();  // rethrows a worker's failure here, on the main thread
        m.ready[it->first] = p;
        m.built.push_back(it->first);
        it = m.building.erase(it);
    }
}

}  // namespace

VkPipeline pipelineFor(Context& ctx, ModelPipelines& m, const Effects& effects, PipelineKey pass,
                       const State* state) {
    pass.constants = kUberSpecialization;
    if (m.shading == Shading::Uber) return pipelineForKey(ctx, m, pass);
    PipelineKey variant = pass;
    variant.constants = specializationOf(effects);
    if (m.shading == Shading::Specialized) return pipelineForKey(ctx, m, variant);

    collect(m, false);
    if (auto it = m.ready.find(variant); it != m.ready.end()) return it->second;
    if (!m.building.count(variant)) {
        const PipelineSources sources = m.sources;  // by value: the worker owns its copy
        std::function<void()> warm;
        if (m.warm && state) warm = [w = m.warm, s = *state] { w(s); };
        m.building[variant] = std::async(std::launch::async, [&ctx, sources, variant, warm] {
            VkPipeline p = build(ctx, sources, variant);
            if (warm) warm();
            return p;
        });
    }
    ++m.fallbackDraws;
    return pipelineForKey(ctx, m, pass);
}

void finishBuilding(Context&, ModelPipelines& m) { collect(m, true); }

void destroyModelPipelines(Context& ctx, ModelPipelines& m) {
    try {
        collect(m, true);
    } catch (...) {  // a worker's failure was already reported or will not matter now
    }
    for (auto& [key, p] : m.ready) vkDestroyPipeline(ctx.device, p, nullptr);
    m.ready.clear();
}

}  // namespace tp3
