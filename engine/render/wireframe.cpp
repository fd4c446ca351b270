#include "render/wireframe.h"

namespace tp3 {

WireframeStyle drawnWireframe(const Context& ctx, WireframeStyle style) {
    if (style == WireframeStyle::Auto)
        style = ctx.driverId == VK_DRIVER_ID_MESA_LLVMPIPE ? WireframeStyle::PerModel : WireframeStyle::PolygonLines;
    if (style == WireframeStyle::GeometryLines && !ctx.features.geometryShader) style = WireframeStyle::PolygonLines;
    if ((style == WireframeStyle::PolygonLines || style == WireframeStyle::PerModel) && !ctx.features.fillModeNonSolid)
        style = WireframeStyle::FilledEdges;
    return style;
}

const char* wireframeStyleName(WireframeStyle style) {
    switch (style) {
    case WireframeStyle::Auto: return "auto";
    case WireframeStyle::PolygonLines: return "polygon-mode lines";
    case WireframeStyle::FilledEdges: return "filled edges";
    case WireframeStyle::GeometryLines: return "geometry-stage lines";
    case WireframeStyle::PerModel: return "filled edges for models of many triangles, polygon-mode lines for the others";
    }
    return "?";
}

WireframeStyle wireframeFor(WireframeStyle drawn, size_t triangles) {
    if (drawn != WireframeStyle::PerModel) return drawn;
    return triangles >= kFilledWireframeTriangles && triangles <= kFilledWireframeMaxTriangles
               ? WireframeStyle::FilledEdges
               : WireframeStyle::PolygonLines;
}

std::vector<Vertex> cornersOf(const Mesh& mesh) {
    std::vector<Vertex> corners;
    corners.reserve(mesh.indices.size() / 3 * 3);
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        for (size_t k = 0; k < 3; ++k) corners.push_back(mesh.vertices.at(mesh.indices[i + k]));
    return corners;
}

}  // namespace tp3
