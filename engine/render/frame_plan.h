// Everything one frame draws with, resolved by prepareFrame (render/renderer.h) before anything
// is recorded: recording reads only this, the state and the target.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vulkan/vulkan.h>
#include "render/frame_data.h"
#include "render/layers.h"
#include "render/lens.h"
#include "render/mesh_cache.h"

namespace tp3 {

// A layered plan's passes: the opaque layer's front faces, its back faces, the partial layer.
constexpr uint32_t kPartialPass = 2;

struct FramePlan {
    FrameMatrices matrices;
    UniformBlocks uniforms;
    const GpuMesh* mesh = nullptr;
    bool corners = false;  // the filled wireframe: mesh's corners drawn, not its index buffer
    VkImageView textureView = VK_NULL_HANDLE;
    VkSampler sampler = VK_NULL_HANDLE;
    std::array<VkPipeline, 3> passes{};  // the model's, in order
    std::array<VkCullModeFlags, 3> culls{};
    uint32_t passCount = 0;
    // The passes are the opaque and partial layers: clear the lists first, resolve them after.
    std::optional<LayersPass> layers;
    // The lens: none (its passes are not recorded), or its exact surface and what it shows.
    std::optional<LensPass> lens;
};

}  // namespace tp3
