// The seven models of key m, and where each is placed.
#pragma once
#include <glm/glm.hpp>
#include "scene/mesh.h"
#include "scene/state.h"

namespace tp3 {

// 24 vertices, six faces of four, each face with its own normal. texnumero (TextureChoice)
// picks the texture coordinates: TextureDice maps each face to its cell of the die atlas
// (+z 1, -z 6, -x 2, +x 5, +y 4, -y 3); anything else runs 0..3 across each face.
Mesh makeCube(float half, int texnumero = TextureNone);
// In the xy plane (axis z); u = angle around the ring, v = angle around the tube, in [0,1].
Mesh makeTorus(float tubeRadius, float ringRadius, int sides, int rings);
// Poles on the z axis; u = longitude, v = latitude (0 at z = -radius), in [0,1].
Mesh makeSphere(float radius, int slices, int stacks);
// Along +z from z=0 (radius r0) to z=height (radius r1), GLU-style, with flat caps where r>0.
Mesh makeCylinder(float r0, float r1, float height, int slices, int stacks);
// Newell's 32 bicubic patches in the data's own frame (z up), N x N points per patch:
// the vertices are patch after patch, N*N each, row by row (v), u fastest.
Mesh makeTeapot(int pointsPerPatchSide = 14);

// The model's mesh with REFERENCE.md's sizes; tessellation 0 means the default one, otherwise
// the segments per direction (the teapot then has tessellation+1 points per patch side).
// texnumero only matters for the cubes.
Mesh makeModelMesh(int model, int tessellation, int texnumero = TextureNone);
// makeModelMesh(model, tessellation)'s triangle count, without making it (the teapot at 64
// segments takes 35 ms to make: too long for a question asked in a frame's idle time).
size_t modelTriangleCount(int model, int tessellation);
// Placement of the mesh inside the model frame (teapot rotation, cylinder shift, ...).
glm::mat4 modelPlacement(int model);
const char* modelName(int model);
// Whether the model's mesh bounds a convex solid at every tessellation (cube, second cube,
// sphere, capped cylinder and cone; not the torus or the teapot): then any ray meets at most one
// front face and one back face, the front one nearer, so the transparent texels composite
// exactly in two blended passes, without per-pixel lists (render/pass_shape.cpp). Pinned against
// the meshes by tests/unit/visibility_test.cpp (scene/mesh_bounds.h, isConvex).
bool modelIsConvex(int model);

}  // namespace tp3
