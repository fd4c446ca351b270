// Unlit geometry drawn beside the model: the axes and the light marker.
#pragma once
#include <vector>
#include <glm/glm.hpp>

namespace tp3 {

struct ColouredVertex {
    glm::vec3 position;
    glm::vec3 colour;
};

// Three lines from the origin: x red, y green, z blue.
std::vector<ColouredVertex> makeAxes(float length);
// A small sphere as a triangle list (the light's position marker).
std::vector<ColouredVertex> makeMarkerSphere(float radius, glm::vec3 colour);

}  // namespace tp3
