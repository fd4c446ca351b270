// The model's pipelines: made lazily per key and kept; über or specialized by the effect set;
// in hybrid mode a missing variant is built on a worker thread while the über one draws.
// ModelPipelines owns the model's shader modules: the one place they are held.
#pragma once
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "render/effects.h"
#include "scene/state.h"

namespace tp3 {

struct Warmup;  // render/warmup.h

struct PipelineKey {
    SpecializationValues constants = kUberSpecialization;
    bool lambert = false;  // the geometry-shader stage
    bool wireframe = false;
    // Transparent black texels: blended, drawn as back faces then front faces.
    VkCullModeFlags cull = VK_CULL_MODE_NONE;
    bool blend = false;
    auto operator<=>(const PipelineKey&) const = default;
};
std::string describe(const PipelineKey& k);

// What the pipelines are made from; shared by the main thread and the workers (read-only).
struct PipelineSources {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkShaderModule vertex = VK_NULL_HANDLE, geometry = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
    VkFormat colourFormat = VK_FORMAT_UNDEFINED, depthFormat = VK_FORMAT_UNDEFINED;
    bool fillModeNonSolid = false;
    VkPipelineCache cache = VK_NULL_HANDLE;
};

struct ModelPipelines {
    Shading shading = Shading::Specialized;
    PipelineSources sources;  // its three shader modules are owned here
    std::map<PipelineKey, VkPipeline> ready;
    std::map<PipelineKey, std::future<VkPipeline>> building;  // hybrid only
    std::set<PipelineKey> failed;    // hybrid: variants whose build failed; über draws them
    std::vector<PipelineKey> built;  // every pipeline made, in order (for reports and tests)
    int fallbackDraws = 0;           // hybrid: draws that used the über pipeline meanwhile
    // Hybrid: drawn by the worker after the variant is created and before it is used. llvmpipe
    // compiles a pipeline at its first draw, not at creation, so a device of its own draws the
    // frame once: Mesa's shader cache then holds the compiled variant (render/warmup.h).
    std::shared_ptr<Warmup> warm;
    // Test seam: called on the worker before a hybrid variant is built; a throw fails it.
    std::function<void(const PipelineKey&)> beforeBuild;
};

// The pipeline for the frame's effects and pass; never blocks in hybrid mode once the über
// pipeline of that pass exists. fallback (optional) says whether the über one was returned
// in place of a variant that is not ready.
VkPipeline pipelineFor(Context& ctx, ModelPipelines& m, const Effects& effects, PipelineKey pass,
                       const State* state = nullptr, bool* fallback = nullptr);
// Exactly this pipeline, built now if it is not ready.
VkPipeline pipelineForKey(Context& ctx, ModelPipelines& m, const PipelineKey& key);
// Waits for every worker (hybrid) and moves what they made into ready; a failed build is
// reported on stderr and its variant drawn by über from then on. Never throws for a worker.
void finishBuilding(Context& ctx, ModelPipelines& m);
// Waits for every worker, then destroys the pipelines and the shader modules.
void destroyModelPipelines(Context& ctx, ModelPipelines& m);

}  // namespace tp3
