#include "gpu/descriptors.h"
#include "gpu/check.h"

namespace tp3 {

VkDescriptorSetLayout createSceneSetLayout(Context& ctx) {
    const VkShaderStageFlags stages =
        VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_GEOMETRY_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    VkDescriptorSetLayoutBinding bindings[5]{};
    for (uint32_t i = 0; i < UniformBlockCount; ++i)
        bindings[i] = {i, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr};
    bindings[4] = {BindingTexture, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr};
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = 5;
    info.pBindings = bindings;
    VkDescriptorSetLayout layout;
    VK_CHECK(vkCreateDescriptorSetLayout(ctx.device, &info, nullptr, &layout));
    return layout;
}

VkDescriptorPool createScenePool(Context& ctx, uint32_t maxSets) {
    VkDescriptorPoolSize sizes[2] = {
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, UniformBlockCount * maxSets},
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, maxSets},
    };
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.maxSets = maxSets;
    info.poolSizeCount = 2;
    info.pPoolSizes = sizes;
    VkDescriptorPool pool;
    VK_CHECK(vkCreateDescriptorPool(ctx.device, &info, nullptr, &pool));
    return pool;
}

VkDescriptorSet allocateSceneSet(Context& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout) {
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pool;
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set;
    VK_CHECK(vkAllocateDescriptorSets(ctx.device, &info, &set));
    return set;
}

void writeSceneSet(Context& ctx, VkDescriptorSet set, const SceneBindings& b) {
    std::vector<DescriptorItem> items;
    for (uint32_t i = 0; i < UniformBlockCount; ++i)
        items.push_back(
            bufferItem(i, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, b.uniformBuffer, b.offsets[i], b.sizes[i]));
    items.push_back(imageItem(BindingTexture, b.textureView, b.sampler));
    writeDescriptors(ctx, set, items);
}

DescriptorItem bufferItem(uint32_t binding, VkDescriptorType type, VkBuffer buffer, VkDeviceSize offset,
                          VkDeviceSize size) {
    DescriptorItem item;
    item.binding = binding;
    item.type = type;
    item.buffer = {buffer, offset, size};
    return item;
}

DescriptorItem imageItem(uint32_t binding, VkImageView view, VkSampler sampler) {
    DescriptorItem item;
    item.binding = binding;
    item.type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    item.image = {sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    return item;
}

void writeDescriptors(Context& ctx, VkDescriptorSet set, const std::vector<DescriptorItem>& items) {
    std::vector<VkWriteDescriptorSet> writes(items.size(), {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
    for (size_t i = 0; i < items.size(); ++i) {
        const DescriptorItem& item = items[i];
        writes[i].dstSet = set;
        writes[i].dstBinding = item.binding;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = item.type;
        if (item.type == VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER)
            writes[i].pImageInfo = &item.image;
        else
            writes[i].pBufferInfo = &item.buffer;
    }
    vkUpdateDescriptorSets(ctx.device, uint32_t(writes.size()), writes.data(), 0, nullptr);
}

}  // namespace tp3
