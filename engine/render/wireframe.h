// How the wireframe (key g) is drawn. Polygon mode LINE is the course's way and fast on a GPU;
// llvmpipe sends every triangle of it through its draw module's slow path on the submitting
// thread (../shared/LAVAPIPE.md, "Lines"): 32 ms for the teapot at 1800x1200, once per pass.
// There the wireframe of a model of many triangles (PerModel) is filled triangles instead, one ordinary pass over the triangles'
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

// A third way (GeometryLines): polygon mode FILL with a geometry stage that emits each triangle's three
// edges as a line strip (shaders/model_lines.geom): the same lines as LINE's, rasterized by
// llvmpipe's native line setup. The cull mode has no effect on them: passes that culled one
// side draw every edge once instead (renderer.cpp). On llvmpipe (Mesa 22.3) it is no faster
// than LINE: the geometry stage also runs in the draw module, per primitive, on the
// submitting thread; measured 0.44-1.5x LINE's frame time depending on the state (slower at
// 900x600 on the teapot and the textured transparent torus, faster at 1800x1200), so Auto
// never picks it; it stays for the comparison (--wireframe geometry).
enum class WireframeStyle {
    Auto,           // on llvmpipe see drawnWireframe; polygon-mode lines elsewhere
    PolygonLines,   // polygon mode LINE wherever the device has it (the coverage tests' reference)
    FilledEdges,    // filled edges everywhere
    GeometryLines,  // lines from a geometry stage wherever the device has one
    // Auto on llvmpipe: per model, filled edges where its triangles are many (so small on the
    // screen, and its silhouettes, which lose half their pixels filled, a small share of its
    // lines), polygon-mode lines elsewhere (wireframeFor).
    PerModel,
};

// PerModel's filled edges: models of at least this many triangles. Measured on llvmpipe
// (tests/render/wireframe_test.cpp, tp3 window frames, the report of commit "Auto wireframe"):
// the teapot (12,544) is 2-5x faster filled at 900x600 and 1800x1200 and loses 5% of LINE's
// pixels; the 2,048-triangle models lose 8-10% and are about as fast either way, the cube (12)
// 3-4x slower filled.
constexpr size_t kFilledWireframeTriangles = 8192;
// ... and at most this many: the de-indexed copy takes three vertices a triangle (the teapot at
// 64 segments, 262,144 triangles: 25 MB), made and uploaded on the frame that first needs it,
// which cost that frame a quarter of a second more than polygon-mode lines (the paced hybrid
// soak's frame 2,939 then stalled past 1 s). The teapot at its default and at 32 segments is
// within; a sphere, torus, cylinder or cone at 64 segments (8,192) too.
constexpr size_t kFilledWireframeMaxTriangles = 65536;

// How this device draws the asked style: never Auto (PerModel for Auto on llvmpipe). A device without fillModeNonSolid cannot
// draw LINE, one without a geometry shader cannot make lines: each falls back to what it can.
WireframeStyle drawnWireframe(const Context& ctx, WireframeStyle style);

const char* wireframeStyleName(WireframeStyle style);

// The style a model of that many triangles is drawn in: drawn (drawnWireframe's) unless PerModel.
WireframeStyle wireframeFor(WireframeStyle drawn, size_t triangles);

// Every triangle's corners one after another: vertex 3k + i is corner i of triangle k.
std::vector<Vertex> cornersOf(const Mesh& mesh);

}  // namespace tp3
