// The seven models of key m, and where each is placed.
#pragma once
#include <glm/glm.hpp>
#include "scene/mesh.h"
#include "scene/state.h"

namespace tp3 {

Mesh makeCube(float half);  // 24 vertices, six faces of four
Mesh makeTorus(float tubeRadius, float ringRadius, int sides, int rings);
Mesh makeSphere(float radius, int slices, int stacks);
// Along +z from z=0 (radius r0) to z=height (radius r1), GLU-style, with flat caps where r>0.
Mesh makeCylinder(float r0, float r1, float height, int slices, int stacks);
Mesh makeTeapot(int pointsPerPatchSide);  // Newell's 32 bicubic patches

// The model's mesh with REFERENCE.md's sizes; tessellation 0 means the default one.
Mesh makeModelMesh(int model, int tessellation);
// Placement of the mesh inside the model frame (teapot rotation, cylinder shift, ...).
glm::mat4 modelPlacement(int model);
const char* modelName(int model);

}  // namespace tp3
