// Unlit geometry drawn beside the model: the axes and the light marker.
#pragma once
#include <cstdint>
#include <vector>
#include <glm/glm.hpp>
#include <vulkan/vulkan.h>
#include "gpu/context.h"

namespace tp3 {

struct ColouredVertex {
    glm::vec3 position;
    glm::vec3 colour;
};

// Three lines from the origin: x red, y green, z blue.
std::vector<ColouredVertex> makeAxes(float length);
// A small sphere as a triangle list (the light's position marker).
std::vector<ColouredVertex> makeMarkerSphere(float radius, glm::vec3 colour);

// Their pipelines: unlit, from line.vert / line.frag; remade with the shaders (key v).
struct OverlayPipelines {
    VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE;
    VkPipeline lines = VK_NULL_HANDLE;      // axes, marker line
    VkPipeline triangles = VK_NULL_HANDLE;  // marker sphere
};
// Throws, having made nothing, if they cannot be built.
OverlayPipelines buildOverlays(Context& ctx, VkPipelineLayout layout, VkFormat colourFormat,
                               const std::vector<uint32_t>& vertex, const std::vector<uint32_t>& fragment);
void destroyOverlays(Context& ctx, OverlayPipelines& o);

}  // namespace tp3
