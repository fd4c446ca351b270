// The frame: a function of (State, RenderTarget). It does not know whether the target is a
// window or memory. Prepare, then record: prepareFrame resolves (loads, decodes, uploads,
// builds) whatever the state needs; recordFrame only writes the slot's uniforms and commands.
#pragma once
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/frame_commands.h"
#include "gpu/memory.h"
#include "gpu/pipeline_cache.h"
#include "gpu/targets.h"
#include "render/effects.h"
#include "render/frame_data.h"
#include "render/layers.h"
#include "render/lens.h"
#include "render/mesh_cache.h"
#include "render/model_pipelines.h"
#include "render/wireframe.h"
#include "scene/mesh_bounds.h"
#include "scene/state.h"

namespace tp3 {

// Per frame in flight: its own uniform memory and descriptor set.
struct FrameSlot {
    Buffer uniforms;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VkImageView boundView = VK_NULL_HANDLE;  // what binding 4 shows
    VkSampler boundSampler = VK_NULL_HANDLE;
};

struct RendererOptions {
    Shading shading = Shading::Specialized;
    // Where the VkPipelineCache lives between runs; empty: in memory only.
    std::string pipelineCachePath;
    // false: specialized variants with the numerical guards compiled out (the benchmark that
    // prices them; never for display).
    bool guards = true;
    // Test seam: the models' triangles in the reverse order (transparency must not care).
    bool reverseTriangles = false;
    // Opaque models draw their front faces, then their back faces only if one can show (not
    // for a closed mesh seen from outside); false draws all in one pass, in the mesh's order,
    // for the test that this changes no surface pixel and for the benchmark.
    bool cullHiddenBackFaces = true;
    // false: transparent texels by two blended passes (back faces, then front faces), as on a
    // device that cannot keep per-pixel lists; for the benchmark that prices the lists.
    bool transparencyLists = true;
    // Test seam: at most this many list nodes per band (0: what one storage buffer holds on
    // the device), so that a small frame is cut into several bands.
    uint32_t maxLayerNodes = 0;
    // On a CPU device (llvmpipe compiles a pipeline's code at its first draw, keyed on the
    // render state): hybrid variants are first drawn off-screen (warmNextVariant) before frames
    // use them, and warmUp draws every über pipeline once. Ignored on other devices, whose
    // drivers compile in vkCreateGraphicsPipelines.
    bool warmDraws = false;
    // Hybrid: the variants kept at most (the least recently drawn go first; über pipelines are
    // always kept); 0: no bound. What one costs: model_pipelines.h, kDefaultMaxVariants.
    size_t maxVariants = kDefaultMaxVariants;
    // How the wireframe is drawn (render/wireframe.h); PolygonLines: the course's LINE even on
    // llvmpipe, for the test that compares the two and for the benchmark.
    WireframeStyle wireframe = WireframeStyle::Auto;
    // Hybrid: the über pipelines (the fallbacks) are built by createRenderer. The window says
    // false: it shows its first frame first (building only that frame's über pipeline, on
    // demand), then calls warmUp, which builds the others (340 ms of a 0.6 s start on lavapipe).
    bool uberAtCreation = true;
};

// The axes and the light marker: unlit, from line.vert / line.frag.
struct OverlayPipelines {
    VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
    VkPipeline lines = VK_NULL_HANDLE;      // axes, marker line
    VkPipeline triangles = VK_NULL_HANDLE;  // marker sphere
};

struct Renderer {
    Context* ctx = nullptr;
    VkFormat colourFormat = VK_FORMAT_UNDEFINED;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    RendererOptions options;
    PipelineCache pipelineCache;
    ModelPipelines modelPipelines;  // the model's shaders and pipelines (made on first use)
    OverlayPipelines overlays;
    Layers layers;             // transparent texels in depth order
    LayersResolve layersResolve;
    Lens lens;  // the accuracy lens (render/lens.h)
    LensShaders lensShaders;
    // The numbers of the latest lens frame known to have finished (read when its slot is
    // recorded again), for the window.
    std::optional<LensStats> lastLensStats;
    std::vector<FrameSlot> slots;
    VkDeviceSize blockOffsets[4]{}, blockSizes[4]{};
    Image whiteTexture;  // binding 4 while no texture is chosen
    std::map<int, Image> textures;  // by texnumero, loaded on first use
    std::set<int> refusedTextures;  // whose file could not be used when last tried
    VkSampler whiteSampler = VK_NULL_HANDLE;        // nearest, for whiteTexture
    VkSampler sampler = VK_NULL_HANDLE;             // trilinear
    VkSampler anisotropicSampler = VK_NULL_HANDLE;  // trilinear and anisotropic
    std::map<MeshKey, GpuMesh> meshes;  // (model, tessellation, texnumero); bounded (render/mesh_cache.h)
    MeshUse meshUse;
    GpuMesh axes, markerSphere, markerLine;
    // The off-screen first draws: a small target of the frame's formats, its own command
    // buffer and a frame slot of its own (the last of slots), bound to the frame's texture and
    // sampler, so the real frames' slots are never touched while in flight.
    OffscreenTarget warmTarget;
    FrameCommands warmCommands;
    uint32_t warmSlot = 0;
    int warmFrames = 0;  // off-screen first draws so far
    // What the next one may cost (the queue thread is busy meanwhile: a frame submitted then
    // waits): the last one's, or a decaying memory of a slower one before it. The window takes
    // one only where it fits (tools/window/pacing.h firstDrawNow, render/anticipation.h).
    double warmDrawSeconds = 0.0;
    bool warming = false;  // inside warmFrame: its prepareFrame does not count as a frame
    // How the wireframe is drawn, decided once from the device (render/wireframe.h): never
    // Auto; PerModel: wireframeOf decides per frame.
    WireframeStyle wireframe = WireframeStyle::PolygonLines;
    // The models' triangle counts, as (model, tessellation): PerModel's choice (wireframeOf).
    mutable std::map<std::pair<int, int>, size_t> triangleCounts;
};

// Everything one frame draws with, resolved by prepareFrame.
struct FramePlan {
    FrameMatrices matrices;
    UniformBlocks uniforms;
    const GpuMesh* mesh = nullptr;
    bool corners = false;  // the filled wireframe: mesh's corners drawn, not its index buffer
    VkImageView textureView = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE;
    std::array<VkPipeline, 3> passes{};  // the model's, in order
    std::array<VkCullModeFlags, 3> culls{};
    uint32_t passCount = 0;
    bool layered = false;  // the passes are the opaque and partial layers: clear and resolve them
    VkRect2D layersArea{};  // layered: the pixels the model can cover (the resolve's only work)
    uint32_t bands = 1;     // layered: the bands the partial layer and the resolve run in
    // The lens: none (its passes are not recorded), or what the lens pass shows.
    std::optional<LensOutput> lens;
    VkPipeline exactPipeline = VK_NULL_HANDLE;
    ExactPush exactPush{};
    VkRect2D exactArea{};  // the pixels the exact pass shades
};

void createRenderer(Renderer& r, Context& ctx, VkFormat colourFormat, uint32_t framesInFlight,
                    const RendererOptions& options = {});
// Whether warm draws run here: options.warmDraws on a CPU device.
bool warmDrawsOn(const Renderer& r);
// Before the first frame: everything a key can need that does not depend on the scene's
// numbers. Both textures decoded and uploaded, every model's mesh at like's tessellation, the
// über pipelines of every pass and stage (geometry stage, wireframe, the transparency layers,
// blended; hybrid and über shading), and with warm draws one off-screen frame per combination
// of those pipelines with each texture and sampler a key can pick (axes and marker drawn, so
// the overlays' pipelines too), so that llvmpipe has compiled what the frames will use.
struct WarmUpReport {
    int pipelines = 0;  // made now
    int frames = 0;     // off-screen frames drawn
};
WarmUpReport warmUp(Renderer& r, const State& like);
// The off-screen frames warmUp draws: each über pass and stage with each texture and sampler.
std::vector<State> warmUpStates(const Renderer& r, const State& like);
// Hybrid with warm draws: takes one variant a worker has finished for a frame that asked (not
// an anticipated one), draws that frame once off-screen with it, then lets the frames use it.
// Returns whether it drew (false: nothing was waiting). For the window's idle time, or between
// two unpaced frames.
bool warmNextVariant(Renderer& r);
// The soak's memory readings: what the bounded caches hold beyond the latest frame's own (the
// hybrid variants, ready or made ahead; the meshes of other tessellations; other meshes'
// filled-wireframe corners) is retired, destroyed once no frame in flight can use it, so that
// two readings of one scene hold the same. Returns how many.
int retireAllButTheFrames(Renderer& r);
// Draws s once into the small off-screen target with the pipelines prepareFrame picks.
void warmFrame(Renderer& r, const State& s);
// The plan of an off-screen first draw of s into a target of extent small: s's own (its size:
// the same passes, culls and layers), not counted as a frame, its layers resolved over the
// whole small target in one band.
FramePlan prepareWarmPlan(Renderer& r, const State& s, VkExtent2D small);
// The lens's first frame without its costs, for idle time (implemented in render/lens_warm.cpp):
// makes the lens pipeline and the exact pipeline of s's model (the ones the frame that turns
// the lens on would make), and with warm draws (warmDrawsOn) draws them once off-screen, into
// small images of a lens of their own (the lens's own images are neither made nor touched):
// the model's frame of s, its exact surface and the lens pass, with s's uniforms, texture and
// sampler and s.lens's output (LensExact if s's lens is off: key l's next), at a size as
// power-of-two or not as s's (llvmpipe's code depends on it). Returns false, doing nothing,
// where the model has no exact shape or this shape was already warmed with these shaders.
bool warmLens(Renderer& r, const State& s);
// The variants (specialized keys) of the pipelines prepareFrame draws s with, one per distinct
// pass (two for the transparency layers); none for über shading.
std::vector<PipelineKey> variantKeysOf(const Renderer& r, const State& s);

// The style s's wireframe is drawn in (render/wireframe.h): the renderer's, or with PerModel
// the one for s's model.
WireframeStyle wireframeOf(const Renderer& r, const State& s);
// What the renderer built so far, one line per model pipeline, in order.
std::vector<std::string> builtPipelines(const Renderer& r);
// The stages the renderer uses, by file name ("model.vert", "model.geom", "model.frag",
// "line.vert", "line.frag", "model_partial.frag", "fullscreen.vert", "layers_resolve.frag",
// "exact.frag", "lens.frag").
const std::vector<std::string>& shaderStageNames();
// The build's SPIR-V (spirvDirectory()) of every stage of shaderStageNames(), in that order.
std::vector<std::vector<uint32_t>> builtShaderSpirv();
// Live reload (key v): new SPIR-V for every stage of shaderStageNames(), in that order. The
// device must be idle. Builds everything first and swaps only if all of it succeeded, so a
// failure leaves the previous shaders and pipelines in use; throws with the reason.
void replaceShaders(Renderer& r, const std::vector<std::vector<uint32_t>>& spirv);

// The same in steps, so that the window keeps drawing with the previous pipelines meanwhile:
// the recipe is taken on the main thread; the set is built from it on any thread (it reads
// only what the renderer never changes after creation: device, layouts, formats); its über
// pipelines are first drawn off-screen one per call of warmShaderSetStep in the idle time
// between frames; installShaderSet then swaps all of it in at once (the device idle).
struct ShaderSetRecipe {
    Shading shading = Shading::Specialized;
    bool guards = true, warmFirst = false;
    size_t maxVariants = 0;
    uint32_t framesInFlight = 1;
    std::function<void(const PipelineKey&)> beforeBuild;
    std::vector<PipelineKey> keep;  // rebuilt too (hybrid: the current frame's variants only)
    std::optional<State> current;    // hybrid: the frame whose variants are kept, drawn last
};
struct ShaderSet {
    OverlayPipelines overlays;
    LayersResolve resolve;
    LensShaders lens;
    ModelPipelines model;
    size_t warmed = 0;  // warmUpStates drawn so far (then the current frame, if kept)
    std::optional<State> current;
};
// current (hybrid): the frame on screen, whose variants the set builds and first draws too, so
// that the frames after the swap draw with variants at once rather than with über while the
// workers make them again (the rest of the session's variants come back as frames ask).
ShaderSetRecipe shaderSetRecipe(const Renderer& r, const State* current = nullptr);
// Throws with the reason, having made nothing, if a pipeline cannot be built.
std::unique_ptr<ShaderSet> buildShaderSet(const Renderer& r, const ShaderSetRecipe& recipe,
                                          const std::vector<std::vector<uint32_t>>& spirv);
// One off-screen first draw with the set's pipelines (the renderer's own are untouched);
// false once all are drawn, or where warm draws do not run.
bool warmShaderSetStep(Renderer& r, ShaderSet& set, const State& like);
// Swaps the set in; the previous pipelines are destroyed (no frame may be in flight).
void installShaderSet(Renderer& r, ShaderSet& set);
void destroyShaderSet(Context& ctx, ShaderSet& set);
void destroyRenderer(Renderer& r);
// Loads, mipmaps and uploads texture texnumero now unless it already is; throws TextureError
// for an unusable file, and then nothing changes. Once uploaded, a texture is kept: its file
// is not read again.
void prepareTexture(Renderer& r, int texnumero);
// Resolves what s needs: texture, mesh, pipelines, uniform values. May submit uploads and wait
// for them, so call it outside any command buffer. Throws TextureError (nothing changes).
FramePlan prepareFrame(Renderer& r, const State& s);
// Writes the slot's uniforms and texture binding (the slot must not be in flight) and records
// the frame into cmd. Loads nothing. The colour image ends in COLOR_ATTACHMENT_OPTIMAL. With the
// lens on (plan.lens), the frame goes to the lens's image, without the axes and the light marker
// (they are not the surface, whose error the lens shows), and the target shows the lens.
void recordFrame(Renderer& r, VkCommandBuffer cmd, const State& s, const FramePlan& plan,
                 const RenderTarget& target, uint32_t slot);
// The lens's numbers of the last lens frame recorded into slot, once that frame has finished
// (the window reads them before recording the slot again); nullopt if there is none.
std::optional<LensStats> lensStats(Renderer& r, uint32_t slot);

// Draws the frame of s (its size the target's) so that a frame whose lists overflowed is never
// shown: draw(plan) records plan on slot and submits it and, when plan.layered, returns once
// the device has finished it. If a list overflowed, the lists grow (or the frame is cut into
// more bands) and the same frame is prepared and drawn again into the same target, a one-off
// cost where the frame outgrows them. plan: prepareFrame(r, s)'s. Returns the plan drawn last.
template <class Draw>
FramePlan drawUntilListsHold(Renderer& r, const State& s, FramePlan plan, uint32_t slot, Draw&& draw) {
    for (;;) {
        draw(static_cast<const FramePlan&>(plan));
        if (!plan.layered || !layersOverflowed(r.layers, slot)) return plan;
        plan = prepareFrame(r, s);
    }
}

}  // namespace tp3
