// Every graphics pipeline the program makes goes through createGraphicsPipeline.
#pragma once
#include <cstdint>
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"

namespace tp3 {

// Lit: pos, normal, uv; Coloured: pos, colour; None: no vertex buffer (a full-screen pass).
enum class VertexLayout { Lit, Coloured, None };
enum class Blend {
    None,
    Straight,       // colour x alpha over the target
    Premultiplied,  // colour already multiplied by its alpha, over the target
};

struct PipelineDesc {
    VkShaderModule vertex = VK_NULL_HANDLE;
    VkShaderModule geometry = VK_NULL_HANDLE;  // optional (Lambert)
    VkShaderModule fragment = VK_NULL_HANDLE;
    VertexLayout vertexLayout = VertexLayout::Lit;
    VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPolygonMode polygonMode = VK_POLYGON_MODE_FILL;
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    bool dynamicCull = false;  // set by vkCmdSetCullMode at each draw (cullMode ignored)
    Blend blend = Blend::None;
    bool colourWrite = true;
    bool depthTest = true;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    bool depthWrite = true;
    VkFormat colourFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    // Specialization constants 0..n-1 (int32), the same for every stage; none: the defaults.
    std::vector<int32_t> specialization;
    VkPipelineCache cache = VK_NULL_HANDLE;
};

// Push constants: view*model and projection, 128 bytes.
constexpr uint32_t kPushConstantSize = 128;

// Set 0: the scene (gpu/descriptors.h); set 1: the transparent layers (render/layers.h).
VkPipelineLayout createScenePipelineLayout(Context& ctx, VkDescriptorSetLayout sceneSet,
                                           VkDescriptorSetLayout layersSet);
VkPipeline createGraphicsPipeline(Context& ctx, VkPipelineLayout layout, const PipelineDesc& d);

}  // namespace tp3
