// Transparent texels composited in depth order (statement E12): the opaque fragments
// are drawn as usual (a fully transparent one writes nothing), the partly transparent ones join
// per-pixel lists (shaders/model_partial.frag), and a full-screen pass composites each list
// nearest first over what is drawn (shaders/layers_resolve.frag). Exact on any model, whatever
// its triangle order, where the two blended passes it replaces were exact on convex ones only.
#pragma once
#include <cstdint>
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/memory.h"
#include "gpu/targets.h"

namespace tp3 {

struct Layers {
    bool supported = false;  // the device's fragmentStoresAndAtomics
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;  // set 1: heads, nodes
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkDescriptorSet set = VK_NULL_HANDLE;
    // Shared by the frames in flight: each frame's commands wait for the previous frame's.
    Buffer heads, nodes;
    uint32_t width = 0, height = 0, capacity = 0;
    uint32_t wanted = 0;   // the most nodes a frame asked for: the next prepare grows to it
    bool warnedFull = false;
    Buffer asked;          // host-visible, one count per frame slot
};

// The full-screen pass that composites the lists, remade with the shaders (key v).
struct LayersResolve {
    VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
};

// The set layout (always: the pipeline layout names it), and the rest where supported.
void createLayers(Context& ctx, Layers& l, uint32_t slots);
void destroyLayers(Context& ctx, Layers& l);
// From the SPIR-V of fullscreen.vert and layers_resolve.frag (nothing where the lists are not
// supported); throws, having made nothing, if it cannot be built.
LayersResolve buildLayersResolve(Context& ctx, const Layers& l, VkPipelineLayout layout, VkFormat colourFormat,
                                 const std::vector<uint32_t>& vertex, const std::vector<uint32_t>& fragment);
void destroyLayersResolve(Context& ctx, LayersResolve& r);
// Whether a frame of width x height can draw layers here (the device supports them and one
// storage buffer can hold its heads).
bool layersFit(const Context& ctx, const Layers& l, uint32_t width, uint32_t height);
// Outside any command buffer, before a frame of width x height that draws layers: makes or
// grows the buffers (waiting for the device when they change).
void prepareLayers(Context& ctx, Layers& l, uint32_t width, uint32_t height);
// With slot's previous frame finished: how many nodes it asked for (more than the capacity:
// some fragments were left out). Notes it, so that the next prepareLayers grows.
uint32_t layerNodesAsked(Layers& l, uint32_t slot);

// Before the frame's rendering: empty lists.
void recordLayersClear(VkCommandBuffer cmd, const Layers& l);
// After the rendering that drew the layers has ended: composites them over the colour target
// within area (the pixels that can have a list: no list is read elsewhere), and records slot's
// count.
void recordLayersResolve(VkCommandBuffer cmd, const Layers& l, const LayersResolve& resolve,
                         VkPipelineLayout layout, const RenderTarget& target, VkRect2D area, uint32_t slot);

}  // namespace tp3
