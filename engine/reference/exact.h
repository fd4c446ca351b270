// The exact reference image: one ray per pixel centre against the models' true shapes (not
// their meshes), in double precision, lit by the oracle's equations. It is what a renderer
// would show with infinite tessellation, so the distance to it is the error of a mesh and an
// illumination model together.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>
#include <glm/glm.hpp>
#include "scene/state.h"

namespace tp3 {

// A ray in the shape's own space (the mesh's coordinates, before the model's placement):
// the points origin + t * direction, t >= 0. The direction need not be unit.
struct ExactRay {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0, 0.0, -1.0};
};

struct ExactHit {
    double t = 0.0;          // in the ray's parametrisation
    glm::dvec3 normal{0.0};  // unit, outward, shape space
};

// True for the models whose exact shape is analytic: cube ±1 (both cubes), sphere of radius 1,
// torus (tube 0.4, ring 0.8, in the xy plane), cylinder (r 0.3, z in [0,3], flat caps), cone
// (r 0 at z=0 to 0.5 at z=3, flat cap at z=3). False for the teapot.
bool hasExactShape(int model);

// The first intersection at t >= 0 with the model's true shape; nullopt on a miss or for a
// model without an exact shape.
std::optional<ExactHit> intersectExact(int model, const ExactRay& ray);

// The teapot's true surface is its 32 Bézier patches, which have no closed-form intersection:
// its reference is the oracle's Phong shading of a mesh this fine (segments per patch side,
// so 129 x 129 points per patch, about one million triangles).
constexpr int kTeapotReferenceTessellation = 128;

// The visible surface of the reference, per pixel (row 0 at the top).
struct ExactGeometry {
    int width = 0, height = 0;
    std::vector<uint8_t> covered;        // 1 where a ray hits the shape between near and far
    std::vector<glm::dvec3> position;    // eye space, where covered
    std::vector<glm::dvec3> normal;      // eye space, unit, where covered
};

// The ray through the centre of pixel (px, py) (integers: px + 0.5 is the centre) in the
// model's shape space, from the near plane (t = 0) to the far plane (t = 1), through the
// State's camera (orthographic or perspective) and model matrix.
ExactRay pixelRay(const State& s, int px, int py);

// Casts every pixel of s.width x s.height. The teapot goes through renderOracle at
// teapotTessellation (Phong) instead; its position and normal are the oracle's.
ExactGeometry castExact(const State& s, int teapotTessellation = kTeapotReferenceTessellation);

// The reference colours (RGBA in [0,1], clamped): the oracle's lighting of each covered pixel's
// point and normal with s's illumination parameters, the background elsewhere. The
// illumination model (Lambert, Gouraud, Phong) plays no part: the exact surface is lit per
// point. Untextured; afficheNormales is ignored.
std::vector<glm::dvec4> shadeExact(const State& s, const ExactGeometry& g);

// 1 where the exact coverage of a pixel differs from one of its 8 neighbours: the silhouette,
// where one sample per pixel decides between surface and background.
std::vector<uint8_t> exactSilhouette(const ExactGeometry& g);

}  // namespace tp3
