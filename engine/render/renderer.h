// The frame: a function of (State, RenderTarget). It does not know whether the target is a
// window or memory.
#pragma once
#include <map>
#include <string>
#include <tuple>
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/memory.h"
#include "gpu/pipeline_cache.h"
#include "gpu/targets.h"
#include "render/effects.h"
#include "render/model_pipelines.h"
#include "scene/state.h"

namespace tp3 {

struct GpuMesh {
    Buffer vertices;
    Buffer indices;     // empty for non-indexed overlays
    uint32_t count = 0;  // indices, or vertices when not indexed
};

// Per frame in flight: its own uniform memory and descriptor set.
struct FrameSlot {
    Buffer uniforms;
    VkDescriptorSet set = VK_NULL_HANDLE;
    int boundTexture = TextureNone;  // what binding 4 shows
    bool boundAnisotropic = false;
};

struct RendererOptions {
    Shading shading = Shading::Specialized;
    // Where the VkPipelineCache lives between runs; empty: in memory only.
    std::string pipelineCachePath;
};

struct Renderer {
    Context* ctx = nullptr;
    VkFormat colourFormat = VK_FORMAT_UNDEFINED;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VkShaderModule modelVert = VK_NULL_HANDLE, modelGeom = VK_NULL_HANDLE,
                   modelFrag = VK_NULL_HANDLE, lineVert = VK_NULL_HANDLE, lineFrag = VK_NULL_HANDLE;
    RendererOptions options;
    PipelineCache pipelineCache;
    ModelPipelines modelPipelines;  // created on first use
    VkPipeline linePipeline = VK_NULL_HANDLE;    // axes, marker line
    VkPipeline markerPipeline = VK_NULL_HANDLE;  // marker sphere (unlit triangles)
    std::vector<FrameSlot> slots;
    VkDeviceSize blockOffsets[4]{}, blockSizes[4]{};
    Image whiteTexture;  // binding 4 while no texture is chosen
    std::map<int, Image> textures;  // by texnumero, loaded on first use
    VkSampler sampler = VK_NULL_HANDLE;             // trilinear
    VkSampler anisotropicSampler = VK_NULL_HANDLE;  // trilinear and anisotropic
    std::map<std::tuple<int, int, int>, GpuMesh> meshes;  // (model, tessellation, texnumero)
    GpuMesh axes, markerSphere, markerLine;
};

void createRenderer(Renderer& r, Context& ctx, VkFormat colourFormat, uint32_t framesInFlight,
                    const RendererOptions& options = {});
// What the renderer built so far, one line per model pipeline, in order.
std::vector<std::string> builtPipelines(const Renderer& r);
// The stages the renderer uses, by file name ("model.vert", "model.geom", "model.frag",
// "line.vert", "line.frag").
const std::vector<std::string>& shaderStageNames();
// Live reload (key v): new SPIR-V for every stage of shaderStageNames(), in that order. The
// device must be idle. Builds everything first and swaps only if all of it succeeded, so a
// failure leaves the previous shaders and pipelines in use; throws with the reason.
void replaceShaders(Renderer& r, const std::vector<std::vector<uint32_t>>& spirv);
void destroyRenderer(Renderer& r);
// Loads, mipmaps and uploads texture texnumero now unless it already is (recordFrame would do it
// on first use, in the middle of a frame); throws TextureError for an unusable file, and then
// nothing changes. Once uploaded, a texture is kept: its file is not read again.
void preloadTexture(Renderer& r, int texnumero);
// Writes the slot's uniforms (the slot must not be in flight) and records the frame.
// The colour image ends in COLOR_ATTACHMENT_OPTIMAL.
void recordFrame(Renderer& r, VkCommandBuffer cmd, const State& s, const RenderTarget& target,
                 uint32_t slot);

}  // namespace tp3
