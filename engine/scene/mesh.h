// Indexed triangle meshes in model space, as the renderer and the oracle consume them.
#pragma once
#include <cstdint>
#include <vector>
#include <glm/glm.hpp>

namespace tp3 {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;    // unit, outward
    glm::vec2 texCoord;
};

// Triangle list; front faces are counter-clockwise seen from outside.
struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
};

}  // namespace tp3
