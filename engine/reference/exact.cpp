// The exact reference image: camera rays, the visible surface per pixel, its lighting and its
// silhouette.
#include "reference/exact.h"
#include <algorithm>
#include "reference/oracle.h"
#include "reference/oracle_detail.h"
#include "scene/camera.h"
#include "scene/shapes.h"

namespace tp3 {
namespace {

// The frame's matrices in double, from the float ones the GPU receives (as the oracle does).
struct RayFrame {
    glm::dmat4 clipToShape;  // inverse of projection * view * model
    glm::dmat4 modelView;
    glm::dmat3 normal;       // inverse-transpose of the upper 3x3 of view * model
    int width = 0, height = 0;
};

RayFrame rayFrame(const State& s) {
    const FrameMatrices m = computeMatrices(s);
    RayFrame f;
    f.modelView = glm::dmat4(m.view) * glm::dmat4(m.model);
    f.clipToShape = glm::inverse(glm::dmat4(m.projection) * f.modelView);
    f.normal = glm::inverse(glm::transpose(glm::dmat3(f.modelView)));
    f.width = s.width;
    f.height = s.height;
    return f;
}

glm::dvec3 unproject(const RayFrame& f, double x, double y, double depth) {
    const glm::dvec4 p = f.clipToShape * glm::dvec4(x, y, depth, 1.0);
    return glm::dvec3(p) / p.w;
}

// The renderer's viewport has a negative height: NDC y = +1 is row 0.
ExactRay rayThrough(const RayFrame& f, int px, int py) {
    const double x = 2.0 * (px + 0.5) / f.width - 1.0;
    const double y = 1.0 - 2.0 * (py + 0.5) / f.height;
    const glm::dvec3 nearPoint = unproject(f, x, y, 0.0), farPoint = unproject(f, x, y, 1.0);
    return {nearPoint, farPoint - nearPoint};
}

ExactGeometry emptyGeometry(int width, int height) {
    ExactGeometry g;
    g.width = std::max(width, 0);
    g.height = std::max(height, 0);
    const size_t n = size_t(g.width) * size_t(g.height);
    g.covered.assign(n, 0);
    g.position.assign(n, glm::dvec3(0.0));
    g.normal.assign(n, glm::dvec3(0.0));
    return g;
}

// t in [0, 1] keeps the hits between the near and far planes, as depth clipping does.
ExactGeometry castAnalytic(const State& s) {
    ExactGeometry g = emptyGeometry(s.width, s.height);
    const RayFrame f = rayFrame(s);
    for (int py = 0; py < g.height; ++py) {
        for (int px = 0; px < g.width; ++px) {
            const ExactRay ray = rayThrough(f, px, py);
            const std::optional<ExactHit> hit = intersectExact(s.model, ray);
            if (!hit || hit->t > 1.0) continue;
            const size_t i = size_t(py) * g.width + px;
            g.covered[i] = 1;
            g.position[i] = glm::dvec3(f.modelView * glm::dvec4(ray.origin + hit->t * ray.direction, 1.0));
            g.normal[i] = glm::normalize(f.normal * hit->normal);
        }
    }
    return g;
}

// The teapot (the only model without an exact shape): the oracle's Phong on a fine mesh gives the interpolated point and normal of
// each pixel; the lighting is applied later like the analytic shapes'.
ExactGeometry castFineMesh(const State& s, int tessellation) {
    State fine = s;
    fine.tessellation = tessellation;
    fine.varsUnif.typeIllumination = Phong;
    fine.varsUnif.texnumero = TextureNone;
    fine.varsUnif.afficheNormales = false;
    // makeTeapot itself: makeModelMesh caps the teapot's tessellation for the renderer.
    const OracleImage o = renderOracle(fine, makeTeapot(tessellation + 1));
    ExactGeometry g = emptyGeometry(s.width, s.height);
    g.covered = o.covered;
    g.position = o.position;
    g.normal = o.normal;
    return g;
}

}  // namespace

ExactRay pixelRay(const State& s, int px, int py) { return rayThrough(rayFrame(s), px, py); }

ExactGeometry castExact(const State& s, int teapotTessellation) {
    if (s.width <= 0 || s.height <= 0) return emptyGeometry(s.width, s.height);
    return hasExactShape(s.model) ? castAnalytic(s) : castFineMesh(s, teapotTessellation);
}

std::vector<glm::dvec4> shadeExact(const State& s, const ExactGeometry& g) {
    const oracle_detail::LightFrame light =
        oracle_detail::lightFrame(s, glm::dmat4(computeMatrices(s).view));
    std::vector<glm::dvec4> colour(g.covered.size(), glm::clamp(glm::dvec4(s.background), 0.0, 1.0));
    for (size_t i = 0; i < colour.size(); ++i)
        if (g.covered[i]) colour[i] = oracle_detail::lightPoint(s, light, g.position[i], g.normal[i]);
    return colour;
}

std::vector<uint8_t> exactSilhouette(const ExactGeometry& g) {
    std::vector<uint8_t> mask(g.covered.size(), 0);
    for (int y = 0; y < g.height; ++y) {
        for (int x = 0; x < g.width; ++x) {
            const uint8_t here = g.covered[size_t(y) * g.width + x];
            bool differs = false;
            for (int dy = -1; dy <= 1 && !differs; ++dy)
                for (int dx = -1; dx <= 1 && !differs; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= g.width || ny >= g.height) continue;
                    differs = g.covered[size_t(ny) * g.width + nx] != here;
                }
            mask[size_t(y) * g.width + x] = differs ? 1 : 0;
        }
    }
    return mask;
}

}  // namespace tp3
