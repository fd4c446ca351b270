// The matrices of a frame, derived from the State.
#pragma once
#include <glm/glm.hpp>
#include "scene/state.h"

namespace tp3 {

// Conventions: right-handed eye space looking down -z, clip space of Vulkan with depth in [0,1]
// and y up (the renderer uses a negative-height viewport, so NDC y = +1 is the top row).
struct FrameMatrices {
    glm::mat4 model;       // rotation, scale 5, then the model's placement
    glm::mat4 view;        // look-at from (0,0,distance) to the origin, up +y
    glm::mat4 projection;
    glm::mat3 normal;      // inverse-transpose of the upper 3x3 of view*model
};

FrameMatrices computeMatrices(const State& s);
// The model frame without the placement: rotation only (axes are drawn in it).
glm::mat4 rotationMatrix(const State& s);
// How far the sliding texture has moved at this frame (texture units, in [0,1) per axis;
// REPEAT wrapping makes the wrap invisible). Zero unless textureSliding.
glm::vec2 textureOffset(const State& s);

}  // namespace tp3
