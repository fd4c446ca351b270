// Ray intersections with the true shapes of the models, in the meshes' own coordinates (the
// sizes of makeModelMesh in scene/shapes.cpp, before modelPlacement).
#include <algorithm>
#include <cmath>
#include <limits>
#include "reference/exact.h"

namespace tp3 {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

glm::dvec3 at(const ExactRay& r, double t) { return r.origin + t * r.direction; }

// Keeps the nearer of two candidate hits (t >= 0 both, or an empty one).
// A zero normal (the cone's apex, a single point) has no direction: skip it.
void keepNearest(std::optional<ExactHit>& best, double t, const glm::dvec3& normal) {
    if (normal == glm::dvec3(0.0)) return;
    if (t >= 0.0 && (!best || t < best->t)) best = ExactHit{t, glm::normalize(normal)};
}

// Real roots of a t^2 + b t + c = 0 in increasing order; the form that avoids cancellation
// (the smaller root of a grazing ray would otherwise lose its digits). Returns the count.
int solveQuadratic(double a, double b, double c, double roots[2]) {
    if (std::abs(a) < 1e-300) {  // linear: the ray is parallel to a generating line
        if (std::abs(b) < 1e-300) return 0;
        roots[0] = -c / b;
        return 1;
    }
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return 0;
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    roots[0] = t0;
    roots[1] = t1;
    return 2;
}

// ---------------------------------------------------------------- cube

// Slabs: the entry is the latest of the three entries; its axis names the face.
std::optional<ExactHit> intersectCube(const ExactRay& r, double half) {
    double tNear = -kInf, tFar = kInf;
    int axis = -1;
    for (int k = 0; k < 3; ++k) {
        const double o = r.origin[k], d = r.direction[k];
        if (d == 0.0) {
            if (std::abs(o) > half) return std::nullopt;  // parallel and outside the slab
            continue;
        }
        double t0 = (-half - o) / d, t1 = (half - o) / d;
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > tNear) {
            tNear = t0;
            axis = k;
        }
        tFar = std::min(tFar, t1);
    }
    if (axis < 0 || tNear > tFar || tNear < 0.0) return std::nullopt;  // miss, or from inside
    glm::dvec3 n(0.0);
    n[axis] = r.direction[axis] > 0.0 ? -1.0 : 1.0;  // the face the ray enters
    return ExactHit{tNear, n};
}

// ---------------------------------------------------------------- sphere

std::optional<ExactHit> intersectSphere(const ExactRay& r, double radius) {
    double roots[2];
    const glm::dvec3& o = r.origin;
    const glm::dvec3& d = r.direction;
    const int n = solveQuadratic(glm::dot(d, d), 2.0 * glm::dot(o, d), glm::dot(o, o) - radius * radius, roots);
    std::optional<ExactHit> best;
    for (int i = 0; i < n; ++i) keepNearest(best, roots[i], at(r, roots[i]));
    return best;
}

// ---------------------------------------------------------------- cylinder and cone

// GLU's cylinder: radius r0 + (r1 - r0) z / h over z in [0, h], a flat cap where the radius
// is not 0. The side is the quadric x^2 + y^2 = (r0 + k z)^2 with k = (r1 - r0) / h.
struct Frustum {
    double r0, r1, h;
};

void sideHits(const ExactRay& r, const Frustum& f, std::optional<ExactHit>& best) {
    const double k = (f.r1 - f.r0) / f.h;
    const glm::dvec3& o = r.origin;
    const glm::dvec3& d = r.direction;
    const double ro = f.r0 + k * o.z;  // radius of the surface at the origin's height
    const double a = d.x * d.x + d.y * d.y - k * k * d.z * d.z;
    const double b = 2.0 * (o.x * d.x + o.y * d.y - k * ro * d.z);
    const double c = o.x * o.x + o.y * o.y - ro * ro;
    double roots[2];
    const int n = solveQuadratic(a, b, c, roots);
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 p = at(r, roots[i]);
        // The quadric's other half (z < 0 of a cone's double nappe) and beyond the caps miss.
        if (p.z < 0.0 || p.z > f.h) continue;
        // The gradient of x^2 + y^2 - (r0 + k z)^2, GLU's slanted normal.
        keepNearest(best, roots[i], {p.x, p.y, -k * (f.r0 + k * p.z)});
    }
}

void capHit(const ExactRay& r, double z, double radius, double facing, std::optional<ExactHit>& best) {
    if (radius <= 0.0 || r.direction.z == 0.0) return;
    const double t = (z - r.origin.z) / r.direction.z;
    const glm::dvec3 p = at(r, t);
    if (p.x * p.x + p.y * p.y <= radius * radius) keepNearest(best, t, {0.0, 0.0, facing});
}

std::optional<ExactHit> intersectFrustum(const ExactRay& r, const Frustum& f) {
    std::optional<ExactHit> best;
    sideHits(r, f, best);
    capHit(r, 0.0, f.r0, -1.0, best);
    capHit(r, f.h, f.r1, 1.0, best);
    return best;
}

// ---------------------------------------------------------------- torus

// Exact Euclidean distance to the torus about z (ring R, tube r): sphere tracing with it
// cannot step over the surface, so it finds the first hit, which a quartic solver in
// floating point does not guarantee near tangency.
double torusDistance(const glm::dvec3& p, double R, double r) {
    return std::hypot(std::hypot(p.x, p.y) - R, p.z) - r;
}

std::optional<ExactHit> intersectTorus(const ExactRay& ray, double r, double R) {
    // March in units of length, from where the ray enters the bounding sphere to where it
    // leaves it.
    const double len = glm::length(ray.direction);
    if (len == 0.0) return std::nullopt;
    const ExactRay unit{ray.origin, ray.direction / len};
    const glm::dvec3& o = unit.origin;
    const double outer = R + r;
    double roots[2];
    if (solveQuadratic(1.0, 2.0 * glm::dot(o, unit.direction), glm::dot(o, o) - outer * outer, roots) < 2 ||
        roots[1] < 0.0)
        return std::nullopt;
    const double exit = roots[1];
    constexpr double kEpsilon = 1e-12;  // shape units; a pixel is about 5e-3 at 900x600
    constexpr int kMaxSteps = 100000;   // grazing rays converge slowly; they are silhouette pixels
    double t = std::max(roots[0], 0.0);
    for (int i = 0; i < kMaxSteps && t <= exit; ++i) {
        const glm::dvec3 p = at(unit, t);
        const double d = torusDistance(p, R, r);
        if (d < kEpsilon) {
            const glm::dvec2 ring = R * glm::normalize(glm::dvec2(p.x, p.y));  // tube's centre
            return ExactHit{t / len, glm::normalize(p - glm::dvec3(ring, 0.0))};
        }
        t += d;
    }
    return std::nullopt;
}

}  // namespace

bool hasExactShape(int model) { return model >= 0 && model < ModelCount && model != Teapot; }

std::optional<ExactHit> intersectExact(int model, const ExactRay& ray) {
    switch (model) {
        case Cube:
        case SecondCube: return intersectCube(ray, 1.0);  // the second's 0.5 is its placement
        case Sphere: return intersectSphere(ray, 1.0);
        case Torus: return intersectTorus(ray, 0.4, 0.8);
        case Cylinder: return intersectFrustum(ray, {0.3, 0.3, 3.0});
        case Cone: return intersectFrustum(ray, {0.0, 0.5, 3.0});
        default: return std::nullopt;
    }
}

}  // namespace tp3
