// CPU double-precision oracle: the statement's lighting equations, rasterized the way the GPU
// must (Vulkan rules), written independently of the shaders.
#pragma once
#include <cstdint>
#include <vector>
#include <glm/glm.hpp>
#include "scene/mesh.h"
#include "scene/state.h"
#include "scene/camera.h"

namespace tp3 {

struct OracleImage {
    int width = 0, height = 0;
    std::vector<glm::dvec4> color;  // row 0 is the top row, RGBA in [0,1]
    std::vector<uint8_t> covered;   // 1 where a triangle of the mesh is the front-most surface
    std::vector<uint8_t> edge;      // 1 where coverage or the front-most surface changes within one pixel
};

// Renders the State's model (background + mesh only: no axes, no light marker).
OracleImage renderOracle(const State& s, const Mesh& mesh);

// The lit colour of one surface point, in eye space (exposed for unit tests).
// pos: eye-space position; n: eye-space unit normal.
glm::dvec4 oracleLight(const State& s, const glm::dvec3& pos, const glm::dvec3& n);

}  // namespace tp3
