// The one descriptor set layout: bindings 0-3 the uniform blocks LightSource, FrontMaterial,
// LightModel, varsUnif; binding 4 the combined image sampler.
#pragma once
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"

namespace tp3 {

enum Binding : uint32_t {
    BindingLightSource = 0,
    BindingFrontMaterial = 1,
    BindingLightModel = 2,
    BindingVarsUnif = 3,
    BindingTexture = 4,
    UniformBlockCount = 4,
};

VkDescriptorSetLayout createSceneSetLayout(Context& ctx);
VkDescriptorPool createScenePool(Context& ctx, uint32_t maxSets);
VkDescriptorSet allocateSceneSet(Context& ctx, VkDescriptorPool pool, VkDescriptorSetLayout layout);

// Points the four uniform bindings at ranges of one buffer and binding 4 at an image.
struct SceneBindings {
    VkBuffer uniformBuffer;
    VkDeviceSize offsets[UniformBlockCount];
    VkDeviceSize sizes[UniformBlockCount];
    VkImageView textureView;
    VkSampler sampler;
};
void writeSceneSet(Context& ctx, VkDescriptorSet set, const SceneBindings& b);

// One binding of a set: a buffer range, or an image with its sampler (read by shaders).
struct DescriptorItem {
    uint32_t binding = 0;
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    VkDescriptorBufferInfo buffer{};
    VkDescriptorImageInfo image{};
};
DescriptorItem bufferItem(uint32_t binding, VkDescriptorType type, VkBuffer buffer, VkDeviceSize offset = 0,
                          VkDeviceSize size = VK_WHOLE_SIZE);
// A combined image sampler, its image in SHADER_READ_ONLY_OPTIMAL.
DescriptorItem imageItem(uint32_t binding, VkImageView view, VkSampler sampler);
// Points each item's binding of set at its buffer or image, in one vkUpdateDescriptorSets.
void writeDescriptors(Context& ctx, VkDescriptorSet set, const std::vector<DescriptorItem>& items);

}  // namespace tp3
