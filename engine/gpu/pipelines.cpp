#include "gpu/pipelines.h"
#include <vector>
#include "gpu/check.h"

namespace tp3 {

VkPipelineLayout createScenePipelineLayout(Context& ctx, VkDescriptorSetLayout sceneSet,
                                           VkDescriptorSetLayout layersSet) {
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT |
                                 VK_SHADER_STAGE_FRAGMENT_BIT,
                             0, kPushConstantSize};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    const VkDescriptorSetLayout sets[2] = {sceneSet, layersSet};
    info.setLayoutCount = 2;
    info.pSetLayouts = sets;
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &push;
    VkPipelineLayout layout;
    VK_CHECK(vkCreatePipelineLayout(ctx.device, &info, nullptr, &layout));
    return layout;
}

namespace {

struct VertexInput {
    VkVertexInputBindingDescription binding;
    std::vector<VkVertexInputAttributeDescription> attributes;
};

VertexInput vertexInput(VertexLayout layout) {
    if (layout == VertexLayout::Lit)
        return {{0, 32, VK_VERTEX_INPUT_RATE_VERTEX},
                {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                 {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12},
                 {2, 0, VK_FORMAT_R32G32_SFLOAT, 24}}};
    if (layout == VertexLayout::None) return {{0, 0, VK_VERTEX_INPUT_RATE_VERTEX}, {}};
    return {{0, 24, VK_VERTEX_INPUT_RATE_VERTEX},
            {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12}}};
}

VkPipelineShaderStageCreateInfo stage(VkShaderStageFlagBits s, VkShaderModule m,
                                      const VkSpecializationInfo* specialization) {
    VkPipelineShaderStageCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    info.stage = s;
    info.module = m;
    info.pName = "main";
    info.pSpecializationInfo = specialization;
    return info;
}

}  // namespace

VkPipeline createGraphicsPipeline(Context& ctx, VkPipelineLayout layout, const PipelineDesc& d) {
    std::vector<VkSpecializationMapEntry> entries;
    for (uint32_t i = 0; i < d.specialization.size(); ++i)
        entries.push_back({i, uint32_t(i * sizeof(int32_t)), sizeof(int32_t)});
    VkSpecializationInfo specialization{uint32_t(entries.size()), entries.data(),
                                        d.specialization.size() * sizeof(int32_t),
                                        d.specialization.data()};
    const VkSpecializationInfo* spec = entries.empty() ? nullptr : &specialization;
    std::vector<VkPipelineShaderStageCreateInfo> stages{stage(VK_SHADER_STAGE_VERTEX_BIT, d.vertex, spec)};
    if (d.geometry) stages.push_back(stage(VK_SHADER_STAGE_GEOMETRY_BIT, d.geometry, spec));
    stages.push_back(stage(VK_SHADER_STAGE_FRAGMENT_BIT, d.fragment, spec));

    VertexInput vi = vertexInput(d.vertexLayout);
    VkPipelineVertexInputStateCreateInfo vertex{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertex.vertexBindingDescriptionCount = d.vertexLayout == VertexLayout::None ? 0 : 1;
    vertex.pVertexBindingDescriptions = &vi.binding;
    vertex.vertexAttributeDescriptionCount = uint32_t(vi.attributes.size());
    vertex.pVertexAttributeDescriptions = vi.attributes.data();

    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = d.topology;

    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;

    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = d.polygonMode;
    raster.cullMode = d.cullMode;
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;

    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = d.depthTest ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = d.depthWrite ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = d.depthCompare;

    VkPipelineColorBlendAttachmentState attachment{};
    if (d.colourWrite)
        attachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                    VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    if (d.blend != Blend::None) {
        attachment.blendEnable = VK_TRUE;
        attachment.srcColorBlendFactor =
            d.blend == Blend::Straight ? VK_BLEND_FACTOR_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
        attachment.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        attachment.colorBlendOp = VK_BLEND_OP_ADD;
        attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        attachment.alphaBlendOp = VK_BLEND_OP_ADD;
    }
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &attachment;

    VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR,
                                      VK_DYNAMIC_STATE_CULL_MODE};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = d.dynamicCull ? 3 : 2;
    dynamic.pDynamicStates = dynamicStates;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &d.colourFormat;
    rendering.depthAttachmentFormat = d.depthFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = uint32_t(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertex;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout;
    VkPipeline pipeline;
    VK_CHECK(vkCreateGraphicsPipelines(ctx.device, d.cache, 1, &info, nullptr, &pipeline));
    return pipeline;
}

}  // namespace tp3
