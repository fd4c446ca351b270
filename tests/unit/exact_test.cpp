// The exact reference: ray intersections with the true shapes at hand-computed points, and the
// whole image against the oracle's rendering of very fine meshes (two independent ways to
// the same picture, so the reference is right where both agree).
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include "reference/exact.h"
#include "reference/oracle.h"
#include "scene/shapes.h"

namespace tp3 {
namespace {

constexpr double kTol = 1e-9;

void expectVec(const glm::dvec3& got, const glm::dvec3& want, double tol = kTol) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tol) << "component " << i;
}

ExactHit expectHit(int model, const glm::dvec3& origin, const glm::dvec3& direction) {
    const std::optional<ExactHit> hit = intersectExact(model, {origin, direction});
    EXPECT_TRUE(hit.has_value()) << modelName(model);
    return hit.value_or(ExactHit{});
}

void expectMiss(int model, const glm::dvec3& origin, const glm::dvec3& direction) {
    EXPECT_FALSE(intersectExact(model, {origin, direction}).has_value()) << modelName(model);
}

// ---------------------------------------------------------------- sphere ----

TEST(ExactSphere, RayThroughCentreHitsFrontAtRadius) {
    const ExactHit h = expectHit(Sphere, {0, 0, 5}, {0, 0, -1});
    EXPECT_NEAR(h.t, 4.0, kTol);
    expectVec(h.normal, {0, 0, 1});
    // The parametrisation follows the direction's length.
    EXPECT_NEAR(expectHit(Sphere, {0, 0, 5}, {0, 0, -2}).t, 2.0, kTol);
}

TEST(ExactSphere, CentrePixelSeesTheNearPointFacingTheCamera) {
    State s;
    s.model = Sphere;
    s.width = 301;  // odd sizes put a pixel centre on the axis
    s.height = 201;
    for (bool perspective : {false, true}) {
        s.perspective = perspective;
        const ExactGeometry g = castExact(s);
        const size_t centre = size_t(100) * 301 + 150;
        ASSERT_EQ(g.covered[centre], 1);
        // Radius 1 scaled by 5, camera at z = 30: the front point is 25 in front of the eye.
        expectVec(g.position[centre], {0, 0, -25}, 1e-5);
        expectVec(g.normal[centre], {0, 0, 1}, 1e-6);
        EXPECT_EQ(g.covered[0], 0);
    }
}

TEST(ExactSphere, GrazingRayMisses) { expectMiss(Sphere, {1.0 + 1e-9, 0, 5}, {0, 0, -1}); }

// ---------------------------------------------------------------- torus ----

TEST(ExactTorus, TopOfTheTubeFromAbove) {
    const ExactHit h = expectHit(Torus, {0.8, 0, 5}, {0, 0, -1});
    EXPECT_NEAR(h.t, 5.0 - 0.4, 1e-9);
    expectVec(h.normal, {0, 0, 1});
}

TEST(ExactTorus, OuterEquatorFromTheSide) {
    const ExactHit h = expectHit(Torus, {5, 0, 0}, {-1, 0, 0});
    EXPECT_NEAR(h.t, 5.0 - 1.2, 1e-9);
    expectVec(h.normal, {1, 0, 0});
}

TEST(ExactTorus, OffEquatorHitHasTheTubeNormal) {
    // At height 0.3 the outer wall is at x = 0.8 + sqrt(0.4^2 - 0.3^2).
    const double x = 0.8 + std::sqrt(0.07);
    const ExactHit h = expectHit(Torus, {0, 5, 0.3}, {0, -1, 0});  // along y this time
    EXPECT_NEAR(h.t, 5.0 - x, 1e-9);
    expectVec(h.normal, glm::dvec3(0, x - 0.8, 0.3) / 0.4);
}

TEST(ExactTorus, HoleAndAboveMiss) {
    expectMiss(Torus, {0, 0, 5}, {0, 0, -1});     // down the axis, through the hole
    expectMiss(Torus, {0.3, 0.1, 5}, {0, 0, -1});  // inside the hole's radius 0.4
    expectMiss(Torus, {5, 0, 0.41}, {-1, 0, 0});   // just above the tube
    expectMiss(Torus, {5, 0, 0}, {1, 0, 0});       // pointing away
}

TEST(ExactTorus, InnerWallSeenThroughTheHole) {
    // Along the x axis from inside the hole: the inner equator at x = -0.4 faces +x.
    const ExactHit h = expectHit(Torus, {0, 0, 0}, {-1, 0, 0});
    EXPECT_NEAR(h.t, 0.4, 1e-9);
    expectVec(h.normal, {1, 0, 0});
}

// ---------------------------------------------------------------- cube ----

TEST(ExactCube, EachFaceHasItsAxisNormal) {
    for (int axis = 0; axis < 3; ++axis) {
        for (double side : {-1.0, 1.0}) {
            glm::dvec3 origin(0.2, -0.3, 0.1), n(0.0);
            origin[axis] = 4.0 * side;
            n[axis] = side;
            const ExactHit h = expectHit(Cube, origin, -n);
            EXPECT_NEAR(h.t, 3.0, kTol) << "axis " << axis << " side " << side;
            expectVec(h.normal, n);
        }
    }
}

TEST(ExactCube, SlantedRayEntersTheFaceItCrossesFirst) {
    // From (3, 0.5, 0) toward (-1, -0.25, 0): reaches x = 1 at y = 0 before y = -1.
    const ExactHit h = expectHit(Cube, {3, 0.5, 0}, {-1, -0.25, 0});
    EXPECT_NEAR(h.t, 2.0, kTol);
    expectVec(h.normal, {1, 0, 0});
    expectMiss(Cube, {3, 1.5, 0}, {-1, 0, 0});
    expectMiss(SecondCube, {3, 0, 1.0001}, {-1, 0, 0});  // same shape: its 0.5 is its placement
}

// ---------------------------------------------------------------- cylinder and cone ----

TEST(ExactCylinder, CapsFaceAlongTheAxis) {
    ExactHit h = expectHit(Cylinder, {0.1, 0.2, 5}, {0, 0, -1});
    EXPECT_NEAR(h.t, 2.0, kTol);
    expectVec(h.normal, {0, 0, 1});
    h = expectHit(Cylinder, {0.1, 0.2, -5}, {0, 0, 1});
    EXPECT_NEAR(h.t, 5.0, kTol);
    expectVec(h.normal, {0, 0, -1});
    expectMiss(Cylinder, {0.31, 0, 5}, {0, 0, -1});
}

TEST(ExactCylinder, SideIsRadial) {
    const ExactHit h = expectHit(Cylinder, {5, 0, 1.5}, {-1, 0, 0});
    EXPECT_NEAR(h.t, 5.0 - 0.3, kTol);
    expectVec(h.normal, {1, 0, 0});
    expectMiss(Cylinder, {5, 0, 3.01}, {-1, 0, 0});  // above the top cap
}

TEST(ExactCone, CapOnlyAtTheWideEnd) {
    ExactHit h = expectHit(Cone, {0.4, 0, 5}, {0, 0, -1});
    EXPECT_NEAR(h.t, 2.0, kTol);
    expectVec(h.normal, {0, 0, 1});
    // From below there is no cap: the ray meets the side where the radius z/6 reaches 0.1.
    h = expectHit(Cone, {0.1, 0, -5}, {0, 0, 1});
    EXPECT_NEAR(h.t, 5.0 + 0.6, kTol);
    expectVec(h.normal, glm::normalize(glm::dvec3(1, 0, -1.0 / 6.0)));
    expectMiss(Cone, {0.51, 0, 5}, {0, 0, -1});
}

TEST(ExactCone, NoSecondNappeBelowTheApex) {
    expectMiss(Cone, {5, 0, -0.5}, {-1, 0, 0});
    const ExactHit h = expectHit(Cone, {5, 0, 1.5}, {-1, 0, 0});
    EXPECT_NEAR(h.t, 5.0 - 0.25, kTol);
    expectVec(h.normal, glm::normalize(glm::dvec3(1, 0, -1.0 / 6.0)));
}

TEST(Exact, TeapotHasNoAnalyticShape) {
    EXPECT_FALSE(hasExactShape(Teapot));
    EXPECT_FALSE(intersectExact(Teapot, {{0, 0, 5}, {0, 0, -1}}).has_value());
    for (int m : {Cube, Torus, Sphere, SecondCube, Cylinder, Cone}) EXPECT_TRUE(hasExactShape(m));
}

// ---------------------------------------------------------------- against the oracle ----

int to8(double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// The exact image against the oracle's Phong on a mesh so fine that its facets are far below
// a pixel: within 3/255 on 99% of the pixels that are not on a silhouette of either.
void expectMatchesFineMesh(State s, int tessellation) {
    s.showAxes = false;
    s.showLightMarker = false;
    s.varsUnif.typeIllumination = Phong;
    s.tessellation = tessellation;
    const ExactGeometry g = castExact(s);
    const std::vector<glm::dvec4> exact = shadeExact(s, g);
    const std::vector<uint8_t> silhouette = exactSilhouette(g);
    const OracleImage o = renderOracle(s, makeModelMesh(s.model, tessellation));
    size_t compared = 0, within = 0, covered = 0;
    int worst = 0;
    for (size_t i = 0; i < exact.size(); ++i) {
        // Not the oracle's edge mask: on sub-pixel triangles nearly every pixel is an edge.
        if (silhouette[i] || o.covered[i] != g.covered[i]) continue;
        ++compared;
        covered += g.covered[i];
        int diff = 0;
        for (int k = 0; k < 3; ++k) diff = std::max(diff, std::abs(to8(exact[i][k]) - to8(o.color[i][k])));
        within += diff <= 3;
        worst = std::max(worst, diff);
    }
    ASSERT_GT(covered, exact.size() / 20) << "the model must fill part of the frame";
    const double share = double(within) / double(compared);
    EXPECT_GE(share, 0.99) << modelName(s.model) << ": " << 100.0 * share << "% of " << compared
                           << " pixels within 3/255, worst " << worst << "/255";
}

State viewOf(int model, float theta, float phi) {
    State s;
    s.model = model;
    s.width = 300;
    s.height = 200;
    s.theta = theta;
    s.phi = phi;
    // A wide soft spot so that most of the surface is lit and compared, highlights included.
    s.LightSource.spotCutoff = 40.0f;
    s.varsUnif.utiliseDirect = true;
    return s;
}

TEST(ExactVsOracle, SphereDefaultView) {
    State s;
    s.model = Sphere;
    s.width = 300;
    s.height = 200;
    expectMatchesFineMesh(s, 256);
    expectMatchesFineMesh(viewOf(Sphere, 0, 0), 256);
}

TEST(ExactVsOracle, TorusObliqueView) { expectMatchesFineMesh(viewOf(Torus, 35, 40), 256); }
TEST(ExactVsOracle, CylinderObliqueView) { expectMatchesFineMesh(viewOf(Cylinder, 35, 40), 256); }
TEST(ExactVsOracle, ConeObliqueView) { expectMatchesFineMesh(viewOf(Cone, 35, 40), 256); }
TEST(ExactVsOracle, CubePerspective) {
    State s = viewOf(Cube, 35, 40);
    s.perspective = true;
    expectMatchesFineMesh(s, 0);
}

}  // namespace
}  // namespace tp3
