// Transparent texels composited in depth order (statement E12): the opaque fragments
// are drawn as usual (a fully transparent one writes nothing), the partly transparent ones join
// per-pixel lists (shaders/model_partial.frag), and a pass composites each list nearest first
// over what is drawn (shaders/layers_resolve.frag), in the tiles of 16x16 pixels where a list
// begins only (an indirect draw the partial layer fills: shaders/layers_tiles.vert). Exact on
// any model, whatever its triangle order, where the two blended passes it replaces were exact
// on convex ones only. The filled wireframe draws both layers in one pass instead
// (shaders/model_merged.frag, LayersPass::merged): its partial fragments are then tested against
// the depth drawn before them only, so each node keeps its window depth and the resolve leaves
// out those at or behind the final opaque depth, copied after the pass: the depth test's LESS,
// bit for bit, one pass later.
#pragma once
#include <cstdint>
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/memory.h"
#include "gpu/targets.h"

namespace tp3 {

// More nodes than one storage buffer can hold (lavapipe: 2^27 bytes, 8,388,607 nodes; a
// full-screen 4K frame of half-transparent teapot asks for 9.7 million): the layered passes
// run band by band (rows [bands[i], bands[i + 1]) of the target, each cut by a scissor), each
// band with the whole buffer, so that every fragment is kept at any frame size.
constexpr uint32_t kMaxLayerBands = 1024;

struct Layers {
    bool supported = false;  // the device's fragmentStoresAndAtomics
    bool depthCopy = false;  // depthCopyable (gpu/targets.h): the merged layers (LayersPass::merged) can be drawn
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;  // set 1: heads, nodes, tiles
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    // Shared by the frames in flight: each frame's commands wait for the previous frame's.
    // nodeDepths: each node's window depth; opaqueDepth: a merged frame's depth, per pixel.
    Buffer heads, nodes, nodeDepths, opaqueDepth;
    // The resolve's indirect draw, the grid of tiles, each tile's mark, the tiles listed.
    Buffer tiles;
    uint32_t tilesX = 0, tilesY = 0;
    uint32_t width = 0, height = 0, capacity = 0;
    uint32_t maxNodes = 0;  // what one buffer may hold here (RendererOptions::maxLayerNodes lowers it)
    uint32_t wanted = 0;    // the most nodes a band asked for: the next prepare grows to it
    std::vector<uint32_t> bands;  // the bands' first rows, then the height
    bool warnedFull = false;
    Buffer asked;  // host-visible: per frame slot, one count per band
};

// The pass that composites the lists, over the tiles that hold one; remade with the shaders (key v).
struct LayersResolve {
    VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;  // the scene's, set 1 the lists' (not owned)
};

// A frame's layered passes, as prepareFrame resolves them (FramePlan::layers).
struct LayersPass {
    VkRect2D area{};     // the pixels the model can cover (the resolve's only work)
    uint32_t bands = 1;  // the bands the partial layer and the resolve run in
    // An off-screen first draw (render/first_draws.h): the resolve draws the first tile
    // whatever the lists hold, so that llvmpipe compiles it (an empty indirect draw is not drawn).
    bool firstDraw = false;
    // The opaque and partial layers drawn in one pass (shaders/model_merged.frag: a wireframe's,
    // whose partial layer would otherwise rasterize and shade every edge again): the opaque
    // depth is copied after it and the resolve leaves out the nodes behind it.
    bool merged = false;
};

// The set layout (always: the pipeline layout names it), and the rest where supported.
void createLayers(Context& ctx, Layers& l, uint32_t slots);
void destroyLayers(Context& ctx, Layers& l);
// From the SPIR-V of layers_tiles.vert and layers_resolve.frag (nothing where the lists are not
// supported); throws, having made nothing, if it cannot be built.
LayersResolve buildLayersResolve(Context& ctx, const Layers& l, VkPipelineLayout layout, VkFormat colourFormat,
                                 const std::vector<uint32_t>& vertex, const std::vector<uint32_t>& fragment);
void destroyLayersResolve(Context& ctx, LayersResolve& r);
// Whether a frame of width x height can draw layers here (the device supports them and one
// storage buffer can hold its heads).
bool layersFit(const Context& ctx, const Layers& l, uint32_t width, uint32_t height);
// Outside any command buffer, before a frame of width x height that draws layers: makes or
// grows the buffers (waiting for the device when they change); a new size starts from one band.
// maxNodes: 0, or fewer nodes than the device allows (a test seam).
void prepareLayers(Context& ctx, Layers& l, uint32_t width, uint32_t height, uint32_t maxNodes = 0);
// With slot's frame finished on the device: whether a band's list overflowed (fragments were
// left out) and the lists have been made to hold it (the next prepareLayers grows the buffer,
// or the bands were cut smaller): then that frame must be drawn again, not shown. Bands far
// from full are merged for the next frames. False for a frame that holds every fragment, or
// one that cannot be helped (a row alone needs more than a buffer: said once, on stderr).
bool layersOverflowed(Layers& l, uint32_t slot);

// Before the frame's rendering: empty lists, no tile listed; pass says whether they are merged.
void recordLayersClear(VkCommandBuffer cmd, const Layers& l, const LayersPass& pass);
// A merged frame, after the rendering that drew the model: its depth within pass.area, copied
// where the resolve reads it; the depth image is back in DEPTH_ATTACHMENT_OPTIMAL after.
void recordOpaqueDepthCopy(VkCommandBuffer cmd, const Layers& l, const LayersPass& pass, const RenderTarget& target);
// Between two bands (after the first band's resolve): the next band's lists and tiles start empty; the
// colour and depth written so far are visible to the next band's rendering.
void recordLayersNextBand(VkCommandBuffer cmd, const Layers& l);
// After the rendering that drew band's layers has ended: composites them over the colour
// target in the tiles that hold a list, within pass.area and the band's rows, and records the
// band's count in slot.
void recordLayersResolve(VkCommandBuffer cmd, const Layers& l, const LayersResolve& resolve, const LayersPass& pass,
                         const RenderTarget& target, uint32_t slot, uint32_t band);
// The rows of band, as a scissor over the target.
VkRect2D layersBandRect(const Layers& l, uint32_t band);

}  // namespace tp3
