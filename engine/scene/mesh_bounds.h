// What the renderer may assume about a mesh without looking at it again: a bounding sphere,
// and whether it is closed (every back face hidden behind a front face from outside).
#pragma once
#include <glm/glm.hpp>
#include "scene/mesh.h"

namespace tp3 {

struct MeshBounds {
    glm::vec3 centre{0.0f};
    float radius = 0.0f;  // every vertex within radius of centre
    glm::vec3 lo{0.0f}, hi{0.0f};  // the box of the vertices
    // Watertight and consistently wound: every edge, by exact vertex positions, is used once in
    // each direction. From any eye outside such a surface, the nearest point along every ray is
    // on a front face.
    bool closed = false;
};

MeshBounds boundsOf(const Mesh& mesh);

// Closed, in one piece, and no edge folds inwards (the far corner of each edge's other
// triangle lies on or below the triangle's plane, within 1e-5 of the lengths involved: the
// sphere's quads are planar but their corners are floats): such a surface bounds a convex solid. Zero-area triangles
// (a sphere's poles) have no plane and are passed over. For the tests (shapes.h,
// modelIsConvex); the renderer does not call it per mesh.
bool isConvex(const Mesh& mesh);

}  // namespace tp3
