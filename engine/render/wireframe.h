// How the wireframe (key g) is drawn. Polygon mode LINE is the course's way and fast on a GPU;
// llvmpipe sends every triangle of it through its draw module's slow path on the submitting
// thread (../shared/LAVAPIPE.md, "Lines"): 32 ms for the teapot at 1800x1200, once per pass.
// There the wireframe is filled triangles instead, one ordinary pass over the triangles'
// corners one after another (no index buffer: the corner is gl_VertexIndex % 3), whose
// fragments farther than half a pixel from every edge are discarded (shaders/surface.glsl,
// offTheEdges). The lines are then those of LINE between two triangles; a silhouette edge,
// with a triangle on one side only, keeps only its inner half
// (tests/render/wireframe_test.cpp measures both against LINE).
#pragma once
#include <vector>
#include "gpu/context.h"
#include "scene/mesh.h"

namespace tp3 {

enum class WireframeStyle {
    Auto,          // filled edges on llvmpipe, polygon-mode lines elsewhere
    PolygonLines,  // polygon mode LINE wherever the device has it (the coverage test's reference)
    FilledEdges,   // filled edges everywhere
};

// Whether the wireframe is drawn as filled edges on this device: asked for, Auto on llvmpipe,
// or a device without fillModeNonSolid (which cannot draw LINE at all).
bool filledWireframe(const Context& ctx, WireframeStyle style);

// Every triangle's corners one after another: vertex 3k + i is corner i of triangle k.
std::vector<Vertex> cornersOf(const Mesh& mesh);

}  // namespace tp3
