// The accuracy lens: the exact surface rendered on the GPU (shaders/exact.frag: one ray per pixel
// against the model's true shape, the twin of engine/reference/exact.h's castExact and
// shadeExact), and the error of the frame against it (shaders/lens.frag). With the lens on, the
// renderer draws the frame into an image of its own, the exact surface into another, then shows
// one of frame, exact image or error map in the target, counting the error as it goes; with it
// off nothing of this is recorded.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <vector>
#include <glm/glm.hpp>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/memory.h"
#include "gpu/targets.h"
#include "scene/state.h"

namespace tp3 {

// What the lens pass writes into the target (lens.frag's mode).
enum class LensOutput : int32_t { Exact = 1, Error = 2 };

// The exact pass's push constants (exact.frag's ExactMatrices).
struct ExactPush {
    glm::mat4 pixelToShape;  // inverse(projection * view * model), from window pixels
    glm::mat4 modelView;
};
static_assert(sizeof(ExactPush) == 128);

// A frame's lens passes, as prepareFrame resolves them (FramePlan::lens).
struct LensPass {
    LensOutput output = LensOutput::Exact;  // what the lens pass writes into the target
    VkPipeline exactPipeline = VK_NULL_HANDLE;
    ExactPush push{};
    VkRect2D exactArea{};  // the pixels the exact pass shades
    glm::vec4 background{0.0f};  // the scene's clear colour
};
LensPass lensPassOf(const State& s, VkPipeline exactPipeline, int shape);

// The modules and pipelines, remade with the shaders (key v).
struct LensShaders {
    VkShaderModule vertex = VK_NULL_HANDLE, exact = VK_NULL_HANDLE, lens = VK_NULL_HANDLE;
    VkPipeline lensPipeline = VK_NULL_HANDLE;
    std::map<int, VkPipeline> exactPipelines;  // by exact.frag's SC_SHAPE, made on first use
    VkPipelineLayout sceneLayout = VK_NULL_HANDLE;  // the renderer's (not owned)
    VkFormat colourFormat = VK_FORMAT_UNDEFINED;
    int builds = 0;              // pipelines made so far (lens and exact)
    std::set<int> warmedShapes;  // shapes whose exact pipeline warmLens has first drawn
};

struct Lens {
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;  // set 1 of the lens pass
    VkPipelineLayout layout = VK_NULL_HANDLE;          // set 0 the scene's, set 1 the lens's
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE;  // nearest (lens.frag only fetches texels)
    // Shared by the frames in flight, like the transparency lists: each frame's commands are
    // ordered after the previous frame's by the barriers at their start.
    Image frameColour, frameDepth, exactColour;
    VkFormat frameFormat = VK_FORMAT_UNDEFINED;
    Buffer stats;  // host-visible, one LensCounts (lens.frag) per frame slot
    VkQueryPool timestamps = VK_NULL_HANDLE;  // 3 per slot: start, frame done, exact done
    bool timed = false;                       // the queue has timestamps
    std::vector<bool> recorded;               // per slot: a lens frame was recorded into it
    uint64_t lastDrawn = 0;  // the frame (ModelPipelines::frame) that last drew with the images
};

// The lens's images (12 bytes a pixel: 6.5 MB at 900x600) go once it has not drawn for this
// many frames, and never while a frame in flight may read them; its pipelines stay (see
// releaseIdleLens).
constexpr uint64_t kLensIdleFrames = 60;

// The lens's numbers for one frame, as tp3-bench's measureError counts them: the covered pixels
// off the silhouette, errors in 1/255.
struct LensStats {
    uint64_t pixels = 0;
    double rmse = 0.0;  // over the three channels
    int maxError = 0;   // worst channel
    double frameMs = 0.0, exactMs = 0.0;  // GPU time of each image (0 without timestamps)
};

// The exact.frag specialization of a model, or -1 for a model without an exact shape (the teapot).
int exactShapeOf(int model);
ExactPush exactPushOf(const State& s);
// The pixels the exact surface of shape can cover (its true box, projected; render/visibility.h):
// the exact pass shades only those, the clear gives the rest.
VkRect2D exactAreaOf(int shape, const State& s);

void createLens(Context& ctx, Lens& l, VkDescriptorSetLayout sceneSet, uint32_t slots);
void destroyLens(Context& ctx, Lens& l);
// From the SPIR-V of fullscreen.vert, exact.frag and lens.frag. With pipelinesNow (a reload:
// a broken shader must be found at once) it builds the lens pipeline and the cube's exact one;
// otherwise they are made on the lens's first use, so that a renderer that never turns the lens
// on compiles nothing for it. Throws, having made nothing.
LensShaders buildLensShaders(Context& ctx, const Lens& l, VkPipelineLayout sceneLayout, VkFormat colourFormat,
                             VkPipelineCache cache, const std::vector<uint32_t>& vertex,
                             const std::vector<uint32_t>& exact, const std::vector<uint32_t>& lens,
                             bool pipelinesNow);
void destroyLensShaders(Context& ctx, LensShaders& s);
VkPipeline exactPipelineFor(Context& ctx, LensShaders& s, VkPipelineCache cache, int shape);
void prepareLensPipeline(Context& ctx, const Lens& l, LensShaders& s, VkPipelineCache cache);
// Outside any command buffer: the frame's and the exact image at width x height (waits for the
// device when they change). frameFormat is the renderer's colour format.
void prepareLens(Context& ctx, Lens& l, uint32_t width, uint32_t height, VkFormat frameFormat);
// Destroys the images (prepareLens makes them again) when frame is more than kLensIdleFrames
// (and framesInFlight) after lastDrawn: a frame prepared at F may be in flight until
// framesInFlight more have been prepared. Returns whether it did.
bool releaseIdleLens(Context& ctx, Lens& l, uint64_t frame, uint32_t framesInFlight);
// A lens of l's layouts and sampler (not owned) with images of its own at width x height, a set
// from a pool of its own and one slot of counts: for an off-screen first draw (warmLens).
Lens createWarmLens(Context& ctx, const Lens& l, uint32_t width, uint32_t height, VkFormat frameFormat);
void destroyWarmLens(Context& ctx, Lens& warm);
// The lens's own frame target (the frame is drawn there while the lens is on).
RenderTarget lensFrameTarget(const Lens& l);

// Before the frame is recorded into lensFrameTarget: clears slot's counts, starts its clock.
void recordLensBegin(VkCommandBuffer cmd, Lens& l, uint32_t slot);
// After the frame: the exact surface (scene set bound at set 0 of sceneLayout), then the lens
// pass into target. target's colour ends in COLOR_ATTACHMENT_OPTIMAL.
void recordLensEnd(VkCommandBuffer cmd, Lens& l, const LensShaders& shaders, const LensPass& pass,
                   VkDescriptorSet sceneSet, const RenderTarget& target, uint32_t slot);
// Slot's numbers, once its frame has finished; nullopt if no lens frame was recorded into it.
std::optional<LensStats> readLensStats(Context& ctx, const Lens& l, uint32_t slot);

}  // namespace tp3
