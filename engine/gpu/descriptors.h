// The one descriptor set layout: bindings 0-3 the uniform blocks LightSource, FrontMaterial,
// LightModel, varsUnif; binding 4 the combined image sampler.
#pragma once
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

}  // namespace tp3
