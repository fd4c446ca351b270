// What a run measures: the list of cases, in an order that lets one reference serve many.
#pragma once
#include <optional>
#include <string>
#include <vector>
#include "scene/state.h"

namespace tp3::bench {

struct Size {
    int width = 0, height = 0;
    auto operator<=>(const Size&) const = default;
};

struct BenchCase {
    int model = Sphere;
    int segments = 0;      // the ladder's value (0 for the cubes, which have no tessellation)
    int tessellation = 0;  // State::tessellation: the teapot's is segments / 4 per patch side
    int illumination = Phong;
    bool derivatives = false;  // Lambert's face normal from dFdx/dFdy instead of the geometry shader
    bool blinn = false;
    bool direct = false;
    Size size;
};

struct PlanRequest {
    bool quick = false;
    std::vector<int> models;    // empty: the mode's own list
    std::vector<int> segments;  // empty: the mode's own ladder
    std::vector<Size> sizes;    // empty: the mode's own (cross product at the middle size,
                                // a resolution ladder for a subset)
    std::optional<bool> lambertByDerivatives;  // set: Lambert measured that way only
};

// Lambert is measured both ways (geometry shader; derivatives, with the default lights only).
// Default: every model x Lambert/Gouraud/Phong x Phong/Blinn specular x OpenGL/Direct3D spot x
// segments 8..256 at 900x600 (384 cases), plus cube, torus, sphere and teapot x illumination x
// segments at 450x300 and 1800x1200 with Phong specular and OpenGL spot (114 cases).
// --quick: cube, torus, sphere and teapot at segments 8 and 32 at 900x600 (84 cases), and the
// sphere's resolution ladder (12 cases). Explicit models, segments or sizes replace the mode's
// lists and run the full cross product over them.
std::vector<BenchCase> makePlan(const PlanRequest& r);

// The teapot has 32 patches: segments / 4 per patch side gives about twice the triangles of a
// sphere with that many segments, where the same number would give 32 times. The cubes are
// the same mesh at any tessellation.
int tessellationFor(int model, int segments);

const char* modelSlug(int model);  // "cube", ..., "second-cube", ...; names for files and CSV
int modelFromSlug(const std::string& name);  // -1 if unknown
// The way a case lights: "lambert" (geometry shader), "lambert-derivatives", "gouraud", "phong";
// lightingRank orders them so in tables.
const char* lightingName(const BenchCase& c);
int lightingRank(const BenchCase& c);
const char* lightingNameOfRank(int rank);
State benchState(const BenchCase& c);  // the frame a case renders

}  // namespace tp3::bench
