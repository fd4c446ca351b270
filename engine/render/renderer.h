// The frame: a function of (State, RenderTarget). It does not know whether the target is a
// window or memory. Prepare, then record: prepareFrame resolves (loads, decodes, uploads,
// builds) whatever the state needs; recordFrame only writes the slot's uniforms and commands.
// Its other rooms: scene_resources (textures, meshes, frame slots), pass_shape (which passes
// draw the model), shader_sets (the shaders and key v's reload), first_draws (llvmpipe's
// off-screen first draws), anticipation (variants made ahead of their key).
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
#include "render/drawn_before.h"
#include "render/frame_data.h"
#include "render/frame_plan.h"
#include "render/layers.h"
#include "render/lens.h"
#include "render/mesh_cache.h"
#include "render/model_pipelines.h"
#include "render/overlays.h"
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

// What createRenderer is asked for. The shading, guards and maxVariants are read once, into
// the model pipelines' settings (ModelPipelines::settings), which the renderer uses from then on.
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
    // The same for a first draw of variants never drawn on this machine (drawnBefore): llvmpipe
    // compiles them then, 40-150 ms here. Never below kColdFirstDrawSeconds.
    double coldDrawSeconds = kColdFirstDrawSeconds;
    DrawnBefore drawnBefore;  // render/drawn_before.h
    bool warming = false;  // inside warmFrame: its prepareFrame does not count as a frame
    // How the wireframe is drawn, decided once from the device (render/wireframe.h): never
    // Auto; PerModel: wireframeOf decides per frame.
    WireframeStyle wireframe = WireframeStyle::PolygonLines;
};

void createRenderer(Renderer& r, Context& ctx, VkFormat colourFormat, uint32_t framesInFlight,
                    const RendererOptions& options = {});
void destroyRenderer(Renderer& r);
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
// What the bounded caches hold beyond the latest frame's own (the hybrid variants, ready or made
// ahead; the meshes of other tessellations; other meshes' filled-wireframe corners) is retired,
// destroyed once no frame in flight can use it, so that two readings of one scene hold the same
// (the soak's memory readings). Returns how many.
int retireAllButTheFrames(Renderer& r);
// What the renderer built so far, one line per model pipeline, in order.
std::vector<std::string> builtPipelines(const Renderer& r);

// Draws the frame of s (its size the target's) so that a frame whose lists overflowed is never
// shown: draw(plan) records plan on slot and submits it and, when plan.layers, returns once
// the device has finished it. If a list overflowed, the lists grow (or the frame is cut into
// more bands) and the same frame is prepared and drawn again into the same target, a one-off
// cost where the frame outgrows them. plan: prepareFrame(r, s)'s. Returns the plan drawn last.
template <class Draw>
FramePlan drawUntilListsHold(Renderer& r, const State& s, FramePlan plan, uint32_t slot, Draw&& draw) {
    for (;;) {
        draw(static_cast<const FramePlan&>(plan));
        if (!plan.layers || !layersOverflowed(r.layers, slot)) return plan;
        plan = prepareFrame(r, s);
    }
}

}  // namespace tp3
