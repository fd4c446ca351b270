// The work a frame asks of the rasterizer, counted on the CPU: the device enables no
// pipeline-statistics queries, and the counts do not depend on the lighting.
#pragma once
#include <cstdint>
#include "scene/mesh.h"
#include "scene/state.h"

namespace tp3::bench {

// Fragments the model's triangles generate before the depth test (both faces: the model is
// drawn without culling), one sample per pixel centre, shared edges counted once. Up to the
// GPU's 1/256-pixel snapping, which moves only samples that lie on an edge.
uint64_t countFragments(const State& s, const Mesh& mesh);

}  // namespace tp3::bench
