// Clipping and rasterization of the oracle, following Vulkan's rules: clipping to 0 <= z <= w,
// vertices snapped to 1/256 pixel, samples at pixel centres, top-left fill rule, depth LESS.
#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include "reference/oracle_detail.h"

namespace tp3::oracle_detail {
namespace {

// Clip planes as coefficients of a dot product with (x, y, z, w): inside where >= 0.
const std::array<glm::dvec4, 6> kClipPlanes = {
    glm::dvec4(0, 0, 1, 0),             // z >= 0 (near, Vulkan depth range)
    glm::dvec4(0, 0, -1, 1),            // z <= w (far)
    glm::dvec4(-1, 0, 0, kGuardBand),   // x <= G w
    glm::dvec4(1, 0, 0, kGuardBand),    // x >= -G w
    glm::dvec4(0, -1, 0, kGuardBand),   // y <= G w
    glm::dvec4(0, 1, 0, kGuardBand),    // y >= -G w
};

bool insideAll(const std::vector<ClipVertex>& polygon) {
    for (const ClipVertex& v : polygon)
        for (const glm::dvec4& plane : kClipPlanes)
            if (glm::dot(plane, v.clip) < 0.0) return false;
    return true;
}

std::vector<ClipVertex> clipAgainst(const std::vector<ClipVertex>& in, const glm::dvec4& plane) {
    std::vector<ClipVertex> out;
    for (size_t i = 0; i < in.size(); ++i) {
        const ClipVertex& a = in[i];
        const ClipVertex& b = in[(i + 1) % in.size()];
        const double da = glm::dot(plane, a.clip), db = glm::dot(plane, b.clip);
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) out.push_back(lerp(a, b, da / (da - db)));
    }
    return out;
}

constexpr double kTieDepth = 1e-6;

int64_t snap(double coordinate) { return std::llround(coordinate * double(kOne)); }

// Twice the signed area of (a, b, p) in y-down coordinates: > 0 when p is on the inner side
// of a -> b for a triangle whose vertices turn clockwise on screen.
double edgeFunction(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// The pixel range whose centres may lie in [lo, hi] (fixed point), clipped to [0, size).
std::pair<int, int> pixelRange(int64_t lo, int64_t hi, int size) {
    const double first = std::ceil(double(lo - kOne / 2) / double(kOne));
    const double last = std::floor(double(hi - kOne / 2) / double(kOne));
    return {int(std::max(first, 0.0)), int(std::min(last, double(size - 1)))};
}

int64_t sampleCoordinate(int pixel) { return int64_t(pixel) * kOne + kOne / 2; }

// The depth test with tie bookkeeping for the edge mask.
bool depthTest(RasterBuffers& b, size_t pixel, double z, int sourceOf, int currentSource,
               const Topology& topology) {
    const double current = b.depth[pixel];
    const bool near = std::abs(z - current) <= kTieDepth;
    const bool unconnected = currentSource >= 0 && !topology.connected(sourceOf, currentSource);
    if (z < current) {
        if (near && unconnected) b.tie[pixel] = 1;
        else if (!near) b.tie[pixel] = 0;
        return true;
    }
    if (near && unconnected) b.tie[pixel] = 1;
    return false;
}

}  // namespace

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t) {
    ClipVertex r;
    r.clip = glm::mix(a.clip, b.clip, t);
    r.eyePosition = glm::mix(a.eyePosition, b.eyePosition, t);
    r.eyeNormal = glm::mix(a.eyeNormal, b.eyeNormal, t);
    r.color = glm::mix(a.color, b.color, t);
    r.backColor = glm::mix(a.backColor, b.backColor, t);
    r.texCoord = glm::mix(a.texCoord, b.texCoord, t);
    r.corner = glm::mix(a.corner, b.corner, t);
    return r;
}

std::vector<ClipVertex> clipPolygon(std::vector<ClipVertex> polygon) {
    if (insideAll(polygon)) return polygon;  // the common case: nothing to cut
    for (const glm::dvec4& plane : kClipPlanes) {
        polygon = clipAgainst(polygon, plane);
        if (polygon.size() < 3) return {};
    }
    return polygon;
}

glm::dvec3 toWindow(const glm::dvec4& clip, int width, int height) {
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return glm::dvec3((ndc.x + 1.0) * 0.5 * width, (1.0 - ndc.y) * 0.5 * height, ndc.z);
}

double depthSlope(const RasterTriangle& t) {
    const glm::dvec3 e1 = t.window[1] - t.window[0], e2 = t.window[2] - t.window[0];
    const double det = e1.x * e2.y - e1.y * e2.x;
    if (det == 0.0) return 0.0;
    const double dzdx = (e1.z * e2.y - e2.z * e1.y) / det;
    const double dzdy = (e2.z * e1.x - e1.z * e2.x) / det;
    return std::abs(dzdx) + std::abs(dzdy);
}

Topology::Topology(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices) {
    // Weld on a 2^-20 grid: duplicated seam vertices are bit copies of each other.
    std::map<std::tuple<int64_t, int64_t, int64_t>, uint32_t> ids;
    std::vector<uint32_t> weldOf(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        const glm::dvec3 q = glm::dvec3(positions[i]) * double(1 << 20);
        const auto key = std::make_tuple(std::llround(q.x), std::llround(q.y), std::llround(q.z));
        weldOf[i] = ids.emplace(key, uint32_t(ids.size())).first->second;
    }
    for (size_t t = 0; t + 2 < indices.size(); t += 3)
        welded_.push_back({weldOf[indices[t]], weldOf[indices[t + 1]], weldOf[indices[t + 2]]});
}

bool Topology::connected(int a, int b) const {
    if (a == b) return true;
    for (uint32_t u : welded_[size_t(a)])
        for (uint32_t v : welded_[size_t(b)])
            if (u == v) return true;
    return false;
}

RasterBuffers::RasterBuffers(int w, int h)
    : width(w), height(h), triangle(size_t(w) * h, -1), depth(size_t(w) * h, 1.0),
      tie(size_t(w) * h, 0), fragments(size_t(w) * h, 0) {}

FixedEdge::FixedEdge(int64_t ax, int64_t ay, int64_t bx, int64_t by)
    : dx(bx - ax), dy(by - ay), x0(ax), y0(ay) {
    // y down, clockwise on screen: a top edge runs right, a left edge runs up.
    const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
    bias = topLeft ? 0 : -1;
    length = std::hypot(double(dx), double(dy));
}

double FixedEdge::distance(int64_t value) const {
    return std::abs(double(value)) / length / double(kOne);
}

void prepare(RasterTriangle& t, int width, int height) {
    std::array<int64_t, 3> x{}, y{};
    for (int i = 0; i < 3; ++i) x[i] = snap(t.window[i].x), y[i] = snap(t.window[i].y);
    const int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
    t.fixedArea = double(std::abs(area));
    if (area == 0) return;  // degenerate after snapping: the GPU draws nothing either
    // Culling is off: orient every triangle clockwise on screen so that inside is E >= 0.
    const std::array<int, 3> o = area > 0 ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{0, 2, 1};
    for (int k = 0; k < 3; ++k) {
        const int a = o[(k + 1) % 3], b = o[(k + 2) % 3];
        t.edges[k] = FixedEdge(x[a], y[a], x[b], y[b]);
        t.opposite[k] = o[k];
    }
    std::tie(t.x0, t.x1) = pixelRange(std::min({x[0], x[1], x[2]}), std::max({x[0], x[1], x[2]}), width);
    std::tie(t.y0, t.y1) = pixelRange(std::min({y[0], y[1], y[2]}), std::max({y[0], y[1], y[2]}), height);
}

bool covers(const RasterTriangle& t, int px, int py, std::array<int64_t, 3>& e) {
    const int64_t sx = sampleCoordinate(px), sy = sampleCoordinate(py);
    for (int k = 0; k < 3; ++k) {
        e[k] = t.edges[k].at(sx, sy);
        if (e[k] + t.edges[k].bias < 0) return false;
    }
    return true;
}

glm::dvec3 barycentrics(const RasterTriangle& t, int px, int py, const std::array<int64_t, 3>& e) {
    const glm::dvec2 w0(t.window[0]), w1(t.window[1]), w2(t.window[2]), p(px + 0.5, py + 0.5);
    const double area = edgeFunction(w0, w1, w2);
    glm::dvec3 lambda;
    if (std::abs(area) >= 1e-9) {
        lambda = glm::dvec3(edgeFunction(w1, w2, p), edgeFunction(w2, w0, p), edgeFunction(w0, w1, p)) / area;
    } else {  // a sliver only snapping keeps alive: use the snapped triangle's barycentrics
        for (int k = 0; k < 3; ++k) lambda[t.opposite[k]] = double(e[k]) / t.fixedArea;
    }
    return lambda;
}

glm::dvec3 barycentricsAt(const RasterTriangle& t, const glm::dvec2& p) {
    const glm::dvec2 w0(t.window[0]), w1(t.window[1]), w2(t.window[2]);
    const double area = edgeFunction(w0, w1, w2);
    if (std::abs(area) < 1e-12) return glm::dvec3(1.0 / 3.0);
    return glm::dvec3(edgeFunction(w1, w2, p), edgeFunction(w2, w0, p), edgeFunction(w0, w1, p)) / area;
}

double edgeDistance(const RasterTriangle& t, const std::array<int64_t, 3>& e) {
    return std::min({t.edges[0].distance(e[0]), t.edges[1].distance(e[1]), t.edges[2].distance(e[2])});
}

void rasterize(const std::vector<RasterTriangle>& triangles, int index, const Topology& topology,
               RasterBuffers& b) {
    const RasterTriangle& t = triangles[size_t(index)];
    if (t.fixedArea == 0.0) return;
    std::array<int64_t, 3> e{};
    for (int py = t.y0; py <= t.y1; ++py) {
        for (int px = t.x0; px <= t.x1; ++px) {
            if (!covers(t, px, py, e)) continue;
            const size_t pixel = size_t(py) * b.width + px;
            if (b.fragments[pixel] < UINT16_MAX) ++b.fragments[pixel];
            const glm::dvec3 lambda = barycentrics(t, px, py, e);
            const double z = std::clamp(
                lambda[0] * t.window[0].z + lambda[1] * t.window[1].z + lambda[2] * t.window[2].z,
                0.0, 1.0);
            const int current = b.triangle[pixel];
            const int currentSource = current >= 0 ? triangles[size_t(current)].source : -1;
            if (!depthTest(b, pixel, z, t.source, currentSource, topology)) continue;
            b.depth[pixel] = z;
            b.triangle[pixel] = index;
        }
    }
}

}  // namespace tp3::oracle_detail
