// The model's pipelines: made lazily per key and kept; über or specialized by the effect set;
// in hybrid mode a missing variant is built on a worker thread while the über one draws.
// ModelPipelines owns the model's shader modules: the one place they are held.
//
// llvmpipe (lavapipe) compiles a pipeline's code at its first draw, on the queue thread, not in
// vkCreateGraphicsPipelines: a variant the worker has created would still cost its first frame
// 4-8 ms (Mesa's cache warm) to 100 ms (cold). With warmFirst, a created variant waits in
// `created` until the renderer has drawn one frame with it off-screen (first_draws.h
// warmNextVariant, in the window's idle time), and only then joins `ready`.
#pragma once
#include <chrono>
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
#include "render/idle_priority.h"
#include "render/wireframe.h"
#include "scene/state.h"

namespace tp3 {

// Which fragments a pass of the model draws (transparent black texels, render/layers.h).
enum class ModelLayer {
    All,          // everything, opaque
    Opaque,       // the fragments of alpha 1; the others write neither colour nor depth
    Partial,      // 0 < alpha < 1: appended to their pixel's list, nothing written
    Merged,       // Opaque and Partial in one pass (the filled wireframe's: render/layers.h)
    Blended,      // where the lists are not supported: everything, alpha-blended
};

// Hybrid's bound on the variants kept (RendererOptions::maxVariants). One variant costs about
// 2.1-3.6 MB resident on lavapipe (its driver code and state; tp3 --soak 1000 at 320x240 with
// --max-variants 8, 12, 16, 48 and none: 253, 268, 291, 359 and 586 MB against über's 200 MB),
// so 12 keeps the hybrid soak at about 1.35x über's memory, under the 1.5x asked, while the
// effect sets of a session's last dozen keys stay ready.
constexpr size_t kDefaultMaxVariants = 12;

struct PipelineKey {
    SpecializationValues constants = kUberSpecialization;
    bool lambert = false;  // the geometry-shader stage
    bool wireframe = false;
    ModelLayer layer = ModelLayer::All;  // (the cull mode is set per draw)
    // The wireframe's style (render/wireframe.h: never Auto nor PerModel); only with wireframe.
    WireframeStyle wireframeStyle = WireframeStyle::PolygonLines;
    auto operator<=>(const PipelineKey&) const = default;
};
std::string describe(const PipelineKey& k);

// What the pipelines are made from; shared by the main thread and the workers (read-only).
struct PipelineSources {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkShaderModule vertex = VK_NULL_HANDLE, geometry = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE,
                   partialFragment = VK_NULL_HANDLE,  // model_partial.frag
                   mergedFragment = VK_NULL_HANDLE;   // model_merged.frag
    VkFormat colourFormat = VK_FORMAT_UNDEFINED, depthFormat = VK_FORMAT_UNDEFINED;
    bool fillModeNonSolid = false;
    // model_lines.geom, for GeometryLines (where the device has a geometry stage).
    VkShaderModule lineGeometry = VK_NULL_HANDLE;
    VkPipelineCache cache = VK_NULL_HANDLE;
};

// How the model pipelines are made, set once at creation (createRenderer, from RendererOptions)
// and handed whole to a reload's set (ShaderSetRecipe): the one place these are stored.
struct PipelineSettings {
    Shading shading = Shading::Specialized;
    bool guards = true;  // false: the numerical guards compiled out (benchmark only)
    // Hybrid on a CPU device: a created variant waits in `created` for its off-screen first draw.
    bool warmFirst = false;
    // Hybrid: at most maxVariants variants are kept (0: no bound; the über pipelines are not
    // counted and always kept); past it the least recently drawn one is retired, and destroyed
    // once no frame in flight can use it: framesInFlight frames after the last that drew it.
    // Drawn again, it is built again by a worker like any new variant.
    size_t maxVariants = 0;
    uint32_t framesInFlight = 1;
    // Test seam: called on the worker before a hybrid variant is built; a throw fails it.
    std::function<void(const PipelineKey&)> beforeBuild;
};

struct ModelPipelines {
    PipelineSettings settings;
    PipelineSources sources;  // its three shader modules are owned here
    std::map<PipelineKey, VkPipeline> ready;
    std::map<PipelineKey, std::future<VkPipeline>> building;  // hybrid only
    // Hybrid with warmFirst: created by a worker, not drawn yet; the state of the frame that
    // asked for it is what its off-screen first draw shows.
    struct Created {
        VkPipeline pipeline = VK_NULL_HANDLE;
        State askedBy;
    };
    std::map<PipelineKey, Created> created;
    std::map<PipelineKey, State> askedBy;  // for the variants being built
    std::set<PipelineKey> failed;    // hybrid: variants whose build failed; über draws them
    std::vector<PipelineKey> built;  // every pipeline made, in order (for reports and tests)
    std::vector<PipelineKey> warmed; // every variant first drawn off-screen, in order
    int fallbackDraws = 0;           // hybrid: draws that used the über pipeline meanwhile
    int framePasses = 0;             // hybrid: the frames' pipeline look-ups (not the off-screen draws')
    int mainThreadBuilds = 0;        // pipelines created on the calling (main) thread
    // Start-up warm draws: every pass draws with its über pipeline, whatever the shading.
    bool uberOnly = false;
    uint64_t frame = 0;                         // prepareFrame calls so far
    std::map<PipelineKey, uint64_t> lastDrawn;  // variants in ready: the frame that last drew each
    struct Retired {
        VkPipeline pipeline = VK_NULL_HANDLE;
        uint64_t destroyAt = 0;  // the first frame that cannot find it in flight
    };
    std::vector<Retired> retired;
    int evictions = 0;
    // Variants built ahead of any frame asking for them (render/anticipation.h): their workers
    // run at idle priority, and their off-screen first draws wait for idle time that can hold
    // them. A frame that asks for one takes it off this set: it is then needed like any other.
    std::set<PipelineKey> speculative;
    int anticipatedBuilds = 0;  // variants built ahead of their key, so far
    // Passed over by the eviction while another variant can go: the current frame's variants
    // and those anticipated for the states one key away, so that anticipating never evicts
    // what it has just made (or the frame's own) to make room for the next.
    std::set<PipelineKey> pinned;
    // The variants the latest frame asked for (prepareFrame, not the off-screen first draws):
    // never evicted, whatever pinned says (it may still be the previous state's) and whatever
    // the bound (a bound below one frame's need would evict one of its two layers to make the
    // other, for ever).
    std::set<PipelineKey> frameOwn;
    // Since when a frame has waited for each variant it asked for and that is not ready yet:
    // the window first-draws a variant that has waited long enough whatever it costs
    // (longestWaitSeconds), so that a moving heavy state does not stay on über.
    std::map<PipelineKey, std::chrono::steady_clock::time_point> waitingSince;
    // Made-ahead variants dropped unused, no longer one key away (dropStaleAnticipated).
    int dropped = 0;
    // Work nobody waits for any more: a speculative build that a frame's own build at normal
    // priority replaced, and the workers of a set that a reload replaced, with the shader modules
    // they read. Their pipelines are destroyed as they finish (beginFramePipelines), the modules
    // once none of their workers runs; only the teardown waits for them.
    struct Leftover {
        std::vector<std::future<VkPipeline>> workers;
        std::vector<VkShaderModule> modules;
    };
    std::vector<Leftover> leftovers;
    // The idle-priority workers started so far that may still run (pruned as they end).
    std::vector<std::shared_ptr<IdleThread>> idleThreads;
};

// The pipeline for the frame's effects and pass; never blocks in hybrid mode once the über
// pipeline of that pass exists. fallback (optional) says whether the über one was returned
// in place of a variant that is not ready.
VkPipeline pipelineFor(Context& ctx, ModelPipelines& m, const Effects& effects, PipelineKey pass,
                       const State* state = nullptr, bool* fallback = nullptr);
// Hybrid: starts building variant on a worker unless it is ready, being built, waiting for its
// first draw or failed; askedBy (optional): the state its off-screen first draw shows.
// speculative: no frame has asked for it yet; the worker runs at idle priority (SCHED_IDLE:
// on a core nothing else wants, so never slowing a frame). Returns whether it started one.
bool startVariantBuild(Context& ctx, ModelPipelines& m, const PipelineKey& variant, const State* askedBy,
                       bool speculative);
// Exactly this pipeline, built now if it is not ready.
VkPipeline pipelineForKey(Context& ctx, ModelPipelines& m, const PipelineKey& key);
// Waits for every worker (hybrid) and moves what they made into ready (created with
// warmFirst); a failed build is reported on stderr and its variant drawn by über from then on.
// Never throws for a worker.
void finishBuilding(Context& ctx, ModelPipelines& m);
// Moves the workers that have finished, without waiting for the others.
void collectBuilt(ModelPipelines& m);
// At the start of each frame's preparation: counts it, and destroys the retired pipelines no
// frame in flight can still use.
void beginFramePipelines(Context& ctx, ModelPipelines& m);
// A variant joins ready (drawn from now on); past maxVariants the least recently drawn other
// variant is retired.
void addReadyVariant(ModelPipelines& m, const PipelineKey& key, VkPipeline p);
// Hybrid, at each frame's preparation: keys are the variants it draws with (frameOwn); those
// not ready start waiting (waitingSince) unless they already do.
void noteFrameVariants(ModelPipelines& m, const std::vector<PipelineKey>& keys);
// Anticipation: the made-ahead variants that are not pinned (no longer one key away, nor the
// frame's) and were never drawn are destroyed (no frame can use them); returns how many.
int dropStaleAnticipated(Context& ctx, ModelPipelines& m);
// Every variant but the latest frame's own (frameOwn), ready or made and waiting for its first
// draw, is retired, destroyed once no frame in flight can use it; returns how many. For the
// soak's memory readings (bench/window/soak.h): which dozen variants the bound keeps depends on
// the keys just before, and one costs 2-4 MB, so both readings hold the über pipelines and the
// same frame's variants only.
int retireVariantsButTheFrames(ModelPipelines& m);
// The longest a frame has waited so far for a variant it asked for (0 when none waits).
double longestWaitSeconds(const ModelPipelines& m);
// Whether a worker at idle priority still runs (speculative, or left over).
bool idleWorkRunning(const ModelPipelines& m);
// Every idle-priority worker that still runs back to normal priority, so that waiting for it
// is bounded; false where the system refuses (they stay idle: waiting may take indefinitely).
bool raiseIdleWork(ModelPipelines& m);
// Key v: from's workers and the shader modules they read go to to's leftovers, so that from
// can be destroyed at once without waiting for them.
void handOverWorkers(ModelPipelines& from, ModelPipelines& to);
// A variant waiting in created joins ready (drawn from now on; its off-screen first draw is
// the caller's next step) and is counted in warmed. Returns the state that asked for it.
State takeCreated(ModelPipelines& m, PipelineKey key);
// Every model pipeline kept: ready (über and variants) and made, waiting for a first draw
// (ahead of its key or asked for). The retired ones are not counted: they go within
// framesInFlight + 1 frames (SpecializedVsUber.EvictionNeverDestroysAPipelineInFlight).
size_t pipelinesAlive(const ModelPipelines& m);
// One line on what hybrid did: "hybrid: 40 variants built (31 ahead of their key), 40 first
// drawn off-screen, 3 frames drawn by über meanwhile, 28 evicted".
std::string hybridSummary(const ModelPipelines& m);
// Waits for every worker, then destroys the pipelines and the shader modules.
void destroyModelPipelines(Context& ctx, ModelPipelines& m);

}  // namespace tp3
