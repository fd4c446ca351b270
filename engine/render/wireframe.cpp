#include "render/wireframe.h"

namespace tp3 {

bool filledWireframe(const Context& ctx, WireframeStyle style) {
    if (!ctx.features.fillModeNonSolid || style == WireframeStyle::FilledEdges) return true;
    return style == WireframeStyle::Auto && ctx.driverId == VK_DRIVER_ID_MESA_LLVMPIPE;
}

std::vector<Vertex> cornersOf(const Mesh& mesh) {
    std::vector<Vertex> corners;
    corners.reserve(mesh.indices.size() / 3 * 3);
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        for (size_t k = 0; k < 3; ++k) corners.push_back(mesh.vertices.at(mesh.indices[i + k]));
    return corners;
}

}  // namespace tp3
