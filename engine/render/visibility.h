// What the renderer can tell about a model from its bounding sphere and the view, before
// drawing it: how far from the eye its points can be, and whether its back faces can show.
#pragma once
#include <vulkan/vulkan.h>
#include <glm/glm.hpp>
#include "scene/mesh_bounds.h"

namespace tp3 {

struct ViewOfBounds {
    float eyeExtent = 0.0f;  // a bound on |P|_inf over the model's points in eye space
    // Culling them changes no pixel: the mesh is closed, its winding is kept (det > 0), and it
    // lies wholly beyond the near plane, so the eye is outside and no cut opens it.
    bool backFacesHidden = false;
};

ViewOfBounds viewOf(const MeshBounds& bounds, const glm::mat4& modelView, float nearPlane);

// The pixels of a width x height target (viewport of negative height, as the renderer draws)
// that can hold a fragment of the model: the projection of the part of its vertices' box that
// lies beyond the near plane, one pixel wider on each side. The whole target when that
// projection is not bounded or not finite.
VkRect2D screenRectOf(const MeshBounds& bounds, const glm::mat4& modelView, const glm::mat4& projection,
                      float nearPlane, VkExtent2D extent);

}  // namespace tp3
