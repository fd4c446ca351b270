#include "bench/accuracy/counts.h"
#include <algorithm>
#include <cmath>
#include <vector>
#include "scene/camera.h"

namespace tp3::bench {
namespace {

// Window coordinates as the renderer's viewport gives them: x right, y down from row 0.
std::vector<glm::dvec2> toWindow(const State& s, const Mesh& mesh) {
    const FrameMatrices m = computeMatrices(s);
    const glm::mat4 modelView = m.view * m.model;  // as the push constant carries it
    std::vector<glm::dvec2> out;
    out.reserve(mesh.vertices.size());
    for (const Vertex& v : mesh.vertices) {
        const glm::dvec4 clip = glm::dmat4(m.projection) * (glm::dmat4(modelView) * glm::dvec4(glm::dvec3(v.position), 1.0));
        out.push_back({(clip.x / clip.w + 1.0) * 0.5 * s.width, (1.0 - clip.y / clip.w) * 0.5 * s.height});
    }
    return out;
}

double edge(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// A sample exactly on an edge belongs to one side only: the direction of the edge decides,
// and the neighbour sharing it runs it the other way, so it counts there or here, not both.
bool ownsTie(const glm::dvec2& a, const glm::dvec2& b) {
    return b.y > a.y || (b.y == a.y && b.x < a.x);
}

bool inside(double e, const glm::dvec2& a, const glm::dvec2& b) { return e > 0.0 || (e == 0.0 && ownsTie(a, b)); }

uint64_t countTriangle(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, int width, int height) {
    if (edge(a, b, c) < 0.0) std::swap(b, c);  // one orientation, so inside is e > 0
    if (edge(a, b, c) == 0.0) return 0;
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}) - 0.5)));
    const int x1 = std::min(width - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}) - 0.5)));
    const int y1 = std::min(height - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    uint64_t n = 0;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            n += inside(edge(b, c, p), b, c) && inside(edge(c, a, p), c, a) && inside(edge(a, b, p), a, b);
        }
    return n;
}

}  // namespace

uint64_t countFragments(const State& s, const Mesh& mesh) {
    const std::vector<glm::dvec2> w = toWindow(s, mesh);
    uint64_t n = 0;
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        n += countTriangle(w[mesh.indices[i]], w[mesh.indices[i + 1]], w[mesh.indices[i + 2]], s.width, s.height);
    return n;
}

}  // namespace tp3::bench
