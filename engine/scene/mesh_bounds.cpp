#include "scene/mesh_bounds.h"
#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <vector>

namespace tp3 {
namespace {

using Point = std::array<float, 3>;
Point pointOf(const glm::vec3& p) { return {p.x, p.y, p.z}; }

// Each vertex's position as a number: equal for equal positions (the cube's faces have vertices
// of their own at each corner).
std::vector<uint32_t> positionIds(const Mesh& mesh) {
    std::vector<uint32_t> order(mesh.vertices.size());
    std::iota(order.begin(), order.end(), uint32_t(0));
    auto at = [&](uint32_t i) { return pointOf(mesh.vertices[i].position); };
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return at(a) < at(b); });
    std::vector<uint32_t> id(order.size());
    uint32_t next = 0;
    for (size_t i = 0; i < order.size(); ++i) {
        if (i > 0 && at(order[i - 1]) < at(order[i])) ++next;
        id[order[i]] = next;
    }
    return id;
}

// Sorted directed edges (packed position ids), not a map of them: every mesh the renderer
// uploads is checked, and the teapot at 64 segments has 786,432 edges (a map of them took
// 0.3 s of the key that reaches it).
bool isClosed(const Mesh& mesh) {
    if (mesh.indices.empty() || mesh.indices.size() % 3) return false;
    const std::vector<uint32_t> id = positionIds(mesh);
    std::vector<uint64_t> edges;
    edges.reserve(mesh.indices.size());
    for (size_t t = 0; t < mesh.indices.size(); t += 3)
        for (size_t k = 0; k < 3; ++k) {
            const uint64_t a = id[mesh.indices[t + k]], b = id[mesh.indices[t + (k + 1) % 3]];
            if (a == b) return false;  // a degenerate triangle: not a surface we can reason about
            edges.push_back(a << 32 | b);
        }
    std::sort(edges.begin(), edges.end());
    if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;  // an edge used twice one way
    for (const uint64_t e : edges)
        if (!std::binary_search(edges.begin(), edges.end(), e << 32 | e >> 32)) return false;
    return true;
}

// The triangles joined by their edges (by position): the number of pieces.
size_t pieces(const Mesh& mesh, const std::map<std::pair<Point, Point>, size_t>& triangleOf) {
    const size_t n = mesh.indices.size() / 3;
    std::vector<size_t> parent(n);
    std::iota(parent.begin(), parent.end(), size_t(0));
    auto root = [&](size_t t) {
        while (parent[t] != t) t = parent[t] = parent[parent[t]];
        return t;
    };
    for (const auto& [edge, t] : triangleOf) {
        auto other = triangleOf.find({edge.second, edge.first});
        if (other != triangleOf.end()) parent[root(t)] = root(other->second);
    }
    size_t count = 0;
    for (size_t t = 0; t < n; ++t) count += root(t) == t;
    return count;
}

}  // namespace

bool isConvex(const Mesh& mesh) {
    if (!isClosed(mesh)) return false;
    // Each directed edge's triangle and that triangle's third corner.
    std::map<std::pair<Point, Point>, size_t> triangleOf;
    std::map<std::pair<Point, Point>, glm::dvec3> thirdOf;
    auto corner = [&](size_t t, int k) { return glm::dvec3(mesh.vertices[mesh.indices[t * 3 + size_t(k)]].position); };
    for (size_t t = 0; t < mesh.indices.size() / 3; ++t)
        for (int k = 0; k < 3; ++k) {
            const std::pair<Point, Point> e{pointOf(glm::vec3(corner(t, k))), pointOf(glm::vec3(corner(t, (k + 1) % 3)))};
            triangleOf[e] = t;
            thirdOf[e] = corner(t, (k + 2) % 3);
        }
    if (pieces(mesh, triangleOf) != 1) return false;
    for (const auto& [edge, t] : triangleOf) {
        const glm::dvec3 a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
        const glm::dvec3 n = glm::cross(b - a, c - a);  // outward: counter-clockwise from outside
        const double area = glm::length(n);
        if (!(area > 0.0)) continue;
        const glm::dvec3 far = thirdOf.at({edge.second, edge.first});
        const glm::dvec3 toFar = far - glm::dvec3(edge.first[0], edge.first[1], edge.first[2]);
        if (glm::dot(n, toFar) > 1e-5 * area * glm::length(toFar)) return false;
    }
    return true;
}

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
