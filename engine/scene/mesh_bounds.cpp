#include "scene/mesh_bounds.h"
#include <algorithm>
#include <array>
#include <map>

namespace tp3 {
namespace {

using Point = std::array<float, 3>;
Point pointOf(const glm::vec3& p) { return {p.x, p.y, p.z}; }

bool isClosed(const Mesh& mesh) {
    if (mesh.indices.empty() || mesh.indices.size() % 3) return false;
    // Directed edges by position (the cube's faces have vertices of their own at each corner).
    std::map<std::pair<Point, Point>, int> edges;
    for (size_t t = 0; t < mesh.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const Point a = pointOf(mesh.vertices[mesh.indices[t + k]].position);
            const Point b = pointOf(mesh.vertices[mesh.indices[t + (k + 1) % 3]].position);
            if (a == b) return false;  // a degenerate triangle: not a surface we can reason about
            if (++edges[{a, b}] > 1) return false;
        }
    for (const auto& [edge, count] : edges)
        if (!edges.count({edge.second, edge.first})) return false;
    return true;
}

}  // namespace

MeshBounds boundsOf(const Mesh& mesh) {
    MeshBounds b;
    if (mesh.vertices.empty()) return b;
    glm::vec3 lo = mesh.vertices[0].position, hi = lo;
    for (const Vertex& v : mesh.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    b.centre = 0.5f * (lo + hi);
    b.lo = lo;
    b.hi = hi;
    for (const Vertex& v : mesh.vertices) b.radius = std::max(b.radius, glm::length(v.position - b.centre));
    b.radius *= 1.0f + 1e-5f;  // the float distance may round below the true one
    b.closed = isClosed(mesh);
    return b;
}

}  // namespace tp3
