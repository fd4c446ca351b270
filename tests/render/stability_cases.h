// The catalogue of the lighting's hard cases (the singular points of its formulas): for each, the State that produces it,
// the mesh when no model can, and the behaviour expected. Used by stability_test.cpp, which
// renders every case with every illumination x specular x spot model.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>
#include "scene/mesh.h"
#include "scene/state.h"

namespace tp3::test {

struct HardCase {
    std::string group;         // the catalogue's section (one test per group and path)
    std::string name;          // a GoogleTest-safe name
    std::string expectation;   // what must hold, in words (printed when the case fails)
    State state;               // the lighting models are set per run on top of it
    std::optional<Mesh> mesh;  // drawn in place of the state's model (test-only mesh)
    // Both projections (orthographic and perspective) unless the case fixes one.
    bool bothProjections = true;
    // An extra check of the GPU frame beyond the oracle comparison, "" if it holds.
    std::function<std::string(const State&, const std::vector<float>& rgba)> extra;
};

// The frame size of the catalogue and of the sweeps: small, every case runs 12 to 24 times.
constexpr int kCaseWidth = 160, kCaseHeight = 120;

std::vector<HardCase> hardCases();
// The groups, in catalogue order, for the test parameters.
std::vector<std::string> hardCaseGroups();

// ---- meshes the models cannot give ----

// A flat n x n grid over [-h,h]^2 in the plane z, every normal `normal` (no culling draws both
// sides), counter-clockwise seen from +z.
Mesh flatGrid(int n, float h, float z, const glm::vec3& normal);
// A four-sided pyramid with its apex at `apex`, its square base (half side h) at depth `depth`
// below it along -z; outward normals, the base's facing -z.
Mesh pyramid(const glm::vec3& apex, float h, float depth);
// A grid with zero-area triangles (a repeated corner, three collinear points) and slivers
// appended after every quad: they reach the geometry shader, which must survive them.
Mesh withDegenerateTriangles(const Mesh& base);
// The model's mesh with broken normals: every 5th zero, every 3rd scaled by 4, every 7th by
// 1e-3, every 11th by 1e-25 (its squared length underflows), every 13th by 1e25 (overflows).
Mesh withBrokenNormals(const Mesh& base);

}  // namespace tp3::test
