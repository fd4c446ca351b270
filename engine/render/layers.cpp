#include "render/layers.h"
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include "gpu/check.h"
#include "gpu/pipelines.h"
#include "gpu/shaders.h"

namespace tp3 {
namespace {

constexpr VkDeviceSize kHeader = 16;  // count, capacity, width, pad
constexpr VkDeviceSize kNodeSize = 16;
// The lists hold partly transparent fragments only (texel edges), usually a few per cent of
// the pixels; a state whose material alpha is below 1 makes every fragment partial.
constexpr uint32_t kMinCapacity = 1 << 16;
constexpr VkDeviceSize kMaxNodesBytes = VkDeviceSize(512) << 20;

void writeSet(Context& ctx, const Layers& l) {
    const VkDescriptorBufferInfo buffers[2] = {{l.heads.buffer, 0, VK_WHOLE_SIZE},
                                               {l.nodes.buffer, 0, VK_WHOLE_SIZE}};
    VkWriteDescriptorSet w[2]{};
    for (uint32_t i = 0; i < 2; ++i) {
        w[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w[i].dstSet = l.set;
        w[i].dstBinding = i;
        w[i].descriptorCount = 1;
        w[i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        w[i].pBufferInfo = &buffers[i];
    }
    vkUpdateDescriptorSets(ctx.device, 2, w, 0, nullptr);
}

void bufferBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
    VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    VkDependencyInfo d{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    d.memoryBarrierCount = 1;
    d.pMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &d);
}

}  // namespace

void createLayers(Context& ctx, Layers& l, uint32_t slots) {
    VkDescriptorSetLayoutBinding bindings[2]{};
    for (uint32_t i = 0; i < 2; ++i)
        bindings[i] = {i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = 2;
    info.pBindings = bindings;
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &info, nullptr, &l.setLayout));
    l.supported = ctx.features.fragmentStoresAndAtomics;
    if (!l.supported) return;
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2};
    VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool.maxSets = 1;
    pool.poolSizeCount = 1;
    pool.pPoolSizes = &size;
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &pool, nullptr, &l.pool));
    VkDescriptorSetAllocateInfo a{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    a.descriptorPool = l.pool;
    a.descriptorSetCount = 1;
    a.pSetLayouts = &l.setLayout;
    VK_CHECK(vkAllocateDescriptorSets(ctx.device, &a, &l.set));
    l.asked = createBuffer(ctx, VkDeviceSize(std::max(slots, 1u)) * sizeof(uint32_t),
                           VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    std::memset(l.asked.mapped, 0, l.asked.size);  // no slot has asked for anything yet
}

void destroyLayers(Context& ctx, Layers& l) {
    destroyBuffer(ctx, l.heads);
    destroyBuffer(ctx, l.nodes);
    destroyBuffer(ctx, l.asked);
    if (l.pool) vkDestroyDescriptorPool(ctx.device, l.pool, nullptr);
    if (l.setLayout) vkDestroyDescriptorSetLayout(ctx.device, l.setLayout, nullptr);
    l = Layers{};
}

LayersResolve buildLayersResolve(Context& ctx, const Layers& l, VkPipelineLayout layout, VkFormat colourFormat,
                                 const std::vector<uint32_t>& vertex, const std::vector<uint32_t>& fragment) {
    LayersResolve r;
    if (!l.supported) return r;
    try {
        r.vertex = createShaderModule(ctx, vertex);
        r.fragment = createShaderModule(ctx, fragment);
        PipelineDesc d;
        d.vertex = r.vertex;
        d.fragment = r.fragment;
        d.vertexLayout = VertexLayout::None;
        d.blend = Blend::Premultiplied;
        d.depthTest = d.depthWrite = false;
        d.colourFormat = colourFormat;
        d.depthFormat = VK_FORMAT_UNDEFINED;  // the resolve's rendering has no depth
        r.pipeline = createGraphicsPipeline(ctx, layout, d);
    } catch (...) {
        destroyLayersResolve(ctx, r);
        throw;
    }
    return r;
}

void destroyLayersResolve(Context& ctx, LayersResolve& r) {
    if (r.pipeline) vkDestroyPipeline(ctx.device, r.pipeline, nullptr);
    for (VkShaderModule m : {r.vertex, r.fragment})
        if (m) vkDestroyShaderModule(ctx.device, m, nullptr);
    r = LayersResolve{};
}

bool layersFit(const Context& ctx, const Layers& l, uint32_t width, uint32_t height) {
    return l.supported && VkDeviceSize(width) * height * sizeof(uint32_t) <= ctx.properties.limits.maxStorageBufferRange;
}

void prepareLayers(Context& ctx, Layers& l, uint32_t width, uint32_t height) {
    const uint32_t pixels = width * height;
    const VkDeviceSize maxBytes = std::min<VkDeviceSize>(kMaxNodesBytes, ctx.properties.limits.maxStorageBufferRange);
    const VkDeviceSize maxNodes = (maxBytes - kHeader) / kNodeSize;
    uint32_t capacity = uint32_t(std::min<VkDeviceSize>(std::max({l.capacity, kMinCapacity, pixels}), maxNodes));
    if (l.wanted > capacity) capacity = uint32_t(std::min<VkDeviceSize>(VkDeviceSize(l.wanted) * 5 / 4, maxNodes));
    if (l.wanted > capacity && !l.warnedFull) {
        std::fprintf(stderr, "tp3: warning: %u partly transparent fragments, room for %u: the farthest are left out\n",
                     l.wanted, capacity);
        l.warnedFull = true;
    }
    if (l.heads.buffer && width == l.width && height == l.height && capacity == l.capacity) return;
    VK_CHECK(vkDeviceWaitIdle(ctx.device));  // the frames in flight use the old buffers
    if (width != l.width || height != l.height || !l.heads.buffer) {
        destroyBuffer(ctx, l.heads);
        l.heads = createBuffer(ctx, VkDeviceSize(std::max(pixels, 1u)) * sizeof(uint32_t),
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
    }
    if (capacity != l.capacity || !l.nodes.buffer) {
        destroyBuffer(ctx, l.nodes);
        l.nodes = createBuffer(ctx, kHeader + VkDeviceSize(capacity) * kNodeSize,
                               VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                   VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                               false);
    }
    l.width = width;
    l.height = height;
    l.capacity = capacity;
    writeSet(ctx, l);
}

uint32_t layerNodesAsked(Layers& l, uint32_t slot) {
    if (!l.asked.mapped) return 0;
    const uint32_t asked = static_cast<const uint32_t*>(l.asked.mapped)[slot];
    l.wanted = std::max(l.wanted, asked);
    return asked;
}

void recordLayersClear(VkCommandBuffer cmd, const Layers& l) {
    // The previous frame's resolve and count copy read these buffers.
    bufferBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT |
                      VK_ACCESS_2_TRANSFER_READ_BIT,
                  VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    vkCmdFillBuffer(cmd, l.heads.buffer, 0, VK_WHOLE_SIZE, 0xFFFFFFFFu);
    const std::array<uint32_t, 4> header{0, l.capacity, l.width, 0};
    vkCmdUpdateBuffer(cmd, l.nodes.buffer, 0, sizeof header, header.data());
    bufferBarrier(cmd, VK_PIPELINE_STAGE_2_CLEAR_BIT | VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
}

void recordLayersResolve(VkCommandBuffer cmd, const Layers& l, const LayersResolve& resolve,
                         VkPipelineLayout layout, const RenderTarget& target, VkRect2D area, uint32_t slot) {
    // The lists are complete; the colour target's writes come before the blend reads them.
    bufferBarrier(cmd, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT |
                      VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
                      VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
    VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    colour.imageView = target.colourView;
    colour.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    colour.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, target.extent};
    info.layerCount = 1;
    info.colorAttachmentCount = 1;
    info.pColorAttachments = &colour;
    vkCmdBeginRendering(cmd, &info);
    const VkViewport viewport{0, 0, float(target.extent.width), float(target.extent.height), 0.0f, 1.0f};
    // The full-screen triangle cut to the area: llvmpipe then bins and shades only its tiles.
    const uint32_t x = std::min(uint32_t(std::max(area.offset.x, 0)), target.extent.width);
    const uint32_t y = std::min(uint32_t(std::max(area.offset.y, 0)), target.extent.height);
    const VkRect2D scissor{{int32_t(x), int32_t(y)},
                           {std::min(area.extent.width, target.extent.width - x),
                            std::min(area.extent.height, target.extent.height - y)}};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, resolve.pipeline);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 1, 1, &l.set, 0, nullptr);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    vkCmdEndRendering(cmd);
    const VkBufferCopy count{0, VkDeviceSize(slot) * sizeof(uint32_t), sizeof(uint32_t)};
    vkCmdCopyBuffer(cmd, l.nodes.buffer, l.asked.buffer, 1, &count);
    hostReadBarrier(cmd, l.asked.buffer);
}

}  // namespace tp3
