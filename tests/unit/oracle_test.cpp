// The CPU oracle: hand-computed lighting values (section 7 of the statement) and the Vulkan
// rasterization rules it must reproduce. Meshes are built here, independent of shapes.cpp.
#include <gtest/gtest.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/gtc/constants.hpp>
#include "reference/oracle.h"

namespace tp3 {
namespace {

constexpr double kPi = glm::pi<double>();
double rad(double degrees) { return degrees * kPi / 180.0; }

// ---------------------------------------------------------------- lighting fixtures ----

glm::dmat4 viewOf(const State& s) { return glm::dmat4(computeMatrices(s).view); }

// Places the light at an eye-space position (the State holds world coordinates).
void setLightEye(State& s, const glm::dvec3& eye) {
    s.LightSource.position = glm::vec4(glm::inverse(viewOf(s)) * glm::dvec4(eye, 1.0));
}

// A white point light and a material with only the terms a test switches on.
State lightingState() {
    State s;
    s.LightSource.spotCutoff = 180.0f;
    s.LightSource.ambient = s.LightSource.diffuse = s.LightSource.specular = glm::vec4(1);
    s.FrontMaterial.emission = glm::vec4(0, 0, 0, 1);
    s.FrontMaterial.ambient = glm::vec4(0, 0, 0, 1);
    s.FrontMaterial.diffuse = glm::vec4(0, 0, 0, 1);
    s.FrontMaterial.specular = glm::vec4(0, 0, 0, 1);
    s.LightModel.ambient = glm::vec4(0, 0, 0, 1);
    return s;
}

void expectColor(const glm::dvec4& got, const glm::dvec4& want, double tol = 1e-12) {
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], tol) << "channel " << i;
}

glm::dvec3 inPlaneXZ(double degreesFromZ) {
    return glm::dvec3(std::sin(rad(degreesFromZ)), 0.0, std::cos(rad(degreesFromZ)));
}

// ---------------------------------------------------------------- lighting ----

TEST(OracleLight, LightStraightAboveFacingNormal) {
    State s = lightingState();
    s.FrontMaterial.ambient = glm::vec4(0.1f, 0.1f, 0.1f, 1);
    s.FrontMaterial.diffuse = glm::vec4(0.5f, 0.2f, 0.1f, 0.8f);
    s.FrontMaterial.specular = glm::vec4(0.1f, 0.2f, 0.3f, 1);
    s.FrontMaterial.shininess = 100;
    setLightEye(s, {0, 0, -20});
    const glm::dvec3 p(0, 0, -25), n(0, 0, 1);
    // L = N = O: diffuse 1, R.O = 1 so the highlight is whole.
    const glm::dvec4 want(0.1 + 0.5 + 0.1, 0.1 + 0.2 + 0.2, 0.1 + 0.1 + 0.3, 0.8);
    expectColor(oracleLight(s, p, n), glm::dvec4(glm::vec4(want)), 1e-6);

    // Emission and the light model's ambient are added outside the light's contribution.
    s.FrontMaterial.emission = glm::vec4(0.05f, 0, 0, 1);
    s.LightModel.ambient = glm::vec4(0.5f, 0.5f, 0.5f, 1);
    expectColor(oracleLight(s, p, n), glm::dvec4(0.8, 0.55, 0.55, 0.8), 1e-6);
}

TEST(OracleLight, OpenGLSpotInsideAndOutsideTheCone) {
    State s = lightingState();
    s.LightSource.spotCutoff = 15;
    s.LightSource.spotExponent = 2;
    s.LightSource.spotDirection = glm::vec3(0, 0, -1);
    s.LightSource.ambient = glm::vec4(0.5f, 0.5f, 0.5f, 1);
    s.FrontMaterial.ambient = glm::vec4(0.2f, 0.2f, 0.2f, 1);
    s.FrontMaterial.diffuse = glm::vec4(0.5f, 0.5f, 0.5f, 1);
    setLightEye(s, {0, 0, -20});
    const glm::dvec3 n(0, 0, 1);

    // 10 degrees off the axis, 5 below the light: spot (cos 10)^2, N.L = cos 10.
    const double c10 = std::cos(rad(10));
    const glm::dvec3 inside(5 * std::tan(rad(10)), 0, -25);
    const double v = c10 * c10 * (0.5 * 0.2 + 0.5 * c10);
    expectColor(oracleLight(s, inside, n), {v, v, v, 1}, 1e-6);
    EXPECT_NEAR(oracleSpotFactor(s, c10), c10 * c10, 1e-12);

    // 20 degrees: outside, and the spot gates the light's ambient term too.
    const glm::dvec3 outside(5 * std::tan(rad(20)), 0, -25);
    expectColor(oracleLight(s, outside, n), {0, 0, 0, 1});
}

TEST(OracleLight, Direct3DSpotIsALinearRampBetweenTheCones) {
    State s = lightingState();
    s.varsUnif.utiliseDirect = true;
    s.LightSource.spotCutoff = 15;
    s.LightSource.spotExponent = 2;
    s.LightSource.spotDirection = glm::vec3(0, 0, -1);
    s.FrontMaterial.diffuse = glm::vec4(1, 1, 1, 1);
    setLightEye(s, {0, 0, -20});

    const double cosInner = std::cos(rad(15));
    const double cosOuter = std::pow(cosInner, 1.01 + 2.0 / 2.0);
    const double c17 = std::cos(rad(17));
    const double ramp = (c17 - cosOuter) / (cosInner - cosOuter);
    ASSERT_GT(ramp, 0.5);
    ASSERT_LT(ramp, 0.9);
    EXPECT_NEAR(oracleSpotFactor(s, c17), ramp, 1e-12);
    EXPECT_NEAR(oracleSpotFactor(s, std::cos(rad(10))), 1.0, 1e-15);  // inside delta: clamped
    EXPECT_EQ(oracleSpotFactor(s, std::cos(rad(25))), 0.0);            // beyond the outer cone

    const glm::dvec3 p(5 * std::tan(rad(17)), 0, -25), n(0, 0, 1);
    const double v = ramp * c17;  // diffuse N.L = cos 17
    expectColor(oracleLight(s, p, n), {v, v, v, 1}, 1e-6);
}

TEST(OracleLight, Direct3DSpotWithEqualEdgesIsAStep) {
    State s = lightingState();
    s.varsUnif.utiliseDirect = true;
    s.LightSource.spotCutoff = 0;  // cos inner = cos outer = 1: the quotient is 0/0
    EXPECT_EQ(oracleSpotFactor(s, 1.0), 0.0);  // a 0 degree cone is empty, even on its axis
    EXPECT_EQ(oracleSpotFactor(s, 0.999), 0.0);
    s.LightSource.spotCutoff = 90;  // both cosines are 0
    EXPECT_EQ(oracleSpotFactor(s, 0.2), 1.0);
    EXPECT_EQ(oracleSpotFactor(s, -0.2), 0.0);
}

TEST(OracleLight, PointLightIgnoresTheSpotDirection) {
    State s = lightingState();
    s.LightSource.spotDirection = glm::vec3(0, 0, 1);  // pointing away from the point
    s.FrontMaterial.diffuse = glm::vec4(0.4f, 0.4f, 0.4f, 1);
    setLightEye(s, {0, 0, -20});
    EXPECT_EQ(oracleSpotFactor(s, -1.0), 1.0);
    expectColor(oracleLight(s, {0, 0, -25}, {0, 0, 1}), glm::dvec4(glm::vec4(0.4f, 0.4f, 0.4f, 1)));
}

TEST(OracleLight, PhongAndBlinnSpecular) {
    State s = lightingState();
    s.FrontMaterial.specular = glm::vec4(1, 1, 1, 1);
    s.FrontMaterial.shininess = 10;
    const glm::dvec3 p(0, 0, -25), n(0, 0, 1);
    setLightEye(s, p + 5.0 * inPlaneXZ(30));  // L 30 degrees from N, O = +z
    // Phong: R is L mirrored, 30 degrees from O. Blinn: B halves L and O, 15 degrees from N.
    const double phong = std::pow(std::cos(rad(30)), 10);
    const double blinn = std::pow(std::cos(rad(15)), 10);
    // The light position is stored in float: 1e-6 covers its rounding.
    expectColor(oracleLight(s, p, n), {phong, phong, phong, 1}, 1e-6);
    s.varsUnif.utiliseBlinn = true;
    expectColor(oracleLight(s, p, n), {blinn, blinn, blinn, 1}, 1e-6);
}

TEST(OracleLight, NoSpecularWhereTheSurfaceFacesAwayFromTheLight) {
    State s = lightingState();
    s.FrontMaterial.specular = glm::vec4(1, 1, 1, 1);
    s.FrontMaterial.ambient = glm::vec4(0.1f, 0.1f, 0.1f, 1);
    s.FrontMaterial.shininess = 1;
    s.varsUnif.utiliseBlinn = true;  // B.N is still positive 5 degrees below the horizon
    const glm::dvec3 p(0, 0, -25), n(0, 0, 1);
    setLightEye(s, p + 5.0 * inPlaneXZ(95));
    const double a = double(0.1f);
    expectColor(oracleLight(s, p, n), {a, a, a, 1});
    s.varsUnif.utiliseBlinn = false;
    expectColor(oracleLight(s, p, n), {a, a, a, 1});
}

TEST(OracleLight, Attenuation) {
    State s = lightingState();
    s.FrontMaterial.diffuse = glm::vec4(0.9f, 0.6f, 0.3f, 1);
    s.LightSource.linearAttenuation = 0.5f;
    s.LightSource.quadraticAttenuation = 0.25f;
    setLightEye(s, {0, 0, -23});  // distance 2: 1 / (1 + 0.5*2 + 0.25*4) = 1/3
    const glm::dvec4 d(glm::vec4(0.9f, 0.6f, 0.3f, 1));
    expectColor(oracleLight(s, {0, 0, -25}, {0, 0, 1}), {d.r / 3, d.g / 3, d.b / 3, 1}, 1e-6);
}

TEST(OracleLight, LocalViewerUsesTheDirectionToTheEye) {
    State s = lightingState();
    s.FrontMaterial.specular = glm::vec4(1, 1, 1, 1);
    s.FrontMaterial.shininess = 50;
    const glm::dvec3 p(3, 0, -20), n(0, 0, 1);
    const glm::dvec3 toEye = glm::normalize(-p);
    // Light mirrored from the eye direction about N: R points exactly at the eye.
    setLightEye(s, p + 5.0 * glm::dvec3(-toEye.x, -toEye.y, toEye.z));
    s.LightModel.localViewer = true;
    expectColor(oracleLight(s, p, n), {1, 1, 1, 1}, 1e-9);
    s.LightModel.localViewer = false;  // O = +z: R.O = cos of R's angle to z
    const double v = std::pow(toEye.z, 50);
    expectColor(oracleLight(s, p, n), {v, v, v, 1}, 1e-9);
}

// Shininess 0 is the limit of shininess -> 0: the lobe is 1 wherever the specular dot product
// is positive and 0 where it clamps to 0 (0^0 := 0 there, so no white ring appears).
TEST(OracleLight, ShininessZeroIsTheLimit) {
    State s = lightingState();
    s.FrontMaterial.specular = glm::vec4(0.25, 0.25, 0.25, 1);
    // N 60 degrees from O, L 45 degrees on the other side of N: R is 105 degrees from O, so
    // R.O clamps to exactly 0 while N.L > 0.
    const glm::dvec3 p(0, 0, -25), n = inPlaneXZ(60);
    setLightEye(s, p + 5.0 * inPlaneXZ(15));
    State noSpecular = s;
    noSpecular.FrontMaterial.specular = glm::vec4(0, 0, 0, 1);
    s.FrontMaterial.shininess = 0;
    expectColor(oracleLight(s, p, n), oracleLight(noSpecular, p, n));
    // L along N: R = N, R.O = cos 60 > 0, so the lobe is 1 and adds the whole specular colour.
    setLightEye(s, p + 5.0 * n);
    setLightEye(noSpecular, p + 5.0 * n);
    const glm::dvec4 with = oracleLight(s, p, n), without = oracleLight(noSpecular, p, n);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(with[k] - without[k], 0.25, 1e-9) << k;
}

// ---------------------------------------------------------------- raster fixtures ----

// A small orthographic frame with an identity model rotation and scale 1, a point light.
State rasterState(int width = 90, int height = 60) {
    State s;
    s.width = width;
    s.height = height;
    s.modelScale = 1;
    s.theta = s.phi = 0;
    s.model = Cube;
    s.LightSource.spotCutoff = 180;
    return s;
}

// The eye-space point on the ray of window position (x, y) at eye depth z (both projections).
glm::dvec3 eyeFromWindow(const State& s, double x, double y, double eyeZ) {
    const glm::dmat4 inv = glm::inverse(glm::dmat4(computeMatrices(s).projection));
    const glm::dvec2 ndc(2 * x / s.width - 1, 1 - 2 * y / s.height);
    glm::dvec4 a = inv * glm::dvec4(ndc, 0, 1), b = inv * glm::dvec4(ndc, 1, 1);
    const glm::dvec3 near = glm::dvec3(a) / a.w, far = glm::dvec3(b) / b.w;
    return glm::mix(near, far, (eyeZ - near.z) / (far.z - near.z));
}

glm::dvec3 modelFromEye(const State& s, const glm::dvec3& eye) {
    const FrameMatrices f = computeMatrices(s);
    const glm::dmat4 mv = glm::dmat4(f.view) * glm::dmat4(f.model);
    return glm::dvec3(glm::inverse(mv) * glm::dvec4(eye, 1));
}

// Appends a vertex given by its window position and eye depth; its normal faces the camera.
uint32_t addWindowVertex(Mesh& m, const State& s, double x, double y, double eyeZ = -30,
                         const glm::vec3& normal = {0, 0, 1}) {
    m.vertices.push_back({glm::vec3(modelFromEye(s, eyeFromWindow(s, x, y, eyeZ))), normal, {0, 0}});
    return uint32_t(m.vertices.size() - 1);
}

void addTriangle(Mesh& m, uint32_t a, uint32_t b, uint32_t c) { m.indices.insert(m.indices.end(), {a, b, c}); }

// Two triangles over a window rectangle split along its (x0,y0)-(x1,y1) diagonal, both
// counter-clockwise seen from the camera (front faces); mixedWinding turns the first one
// clockwise (culling is off, so it must still be drawn).
Mesh windowQuad(const State& s, double x0, double y0, double x1, double y1, double eyeZ = -30,
                bool mixedWinding = false) {
    Mesh m;
    // Window y grows downwards: (x0,y0) is the top-left corner.
    const uint32_t a = addWindowVertex(m, s, x0, y0, eyeZ), b = addWindowVertex(m, s, x1, y0, eyeZ);
    const uint32_t c = addWindowVertex(m, s, x1, y1, eyeZ), d = addWindowVertex(m, s, x0, y1, eyeZ);
    if (mixedWinding) addTriangle(m, a, b, c);
    else addTriangle(m, a, c, b);
    addTriangle(m, a, d, c);
    return m;
}

size_t at(const OracleImage& img, int x, int y) { return size_t(y) * img.width + x; }

int count(const std::vector<uint8_t>& v) {
    int n = 0;
    for (uint8_t b : v) n += b;
    return n;
}

// A UV sphere of radius 1, slices around z... around y, stacks from pole to pole, CCW outward.
Mesh uvSphere(int slices, int stacks) {
    Mesh m;
    for (int j = 0; j <= stacks; ++j) {
        const double phi = kPi * j / stacks;
        for (int i = 0; i <= slices; ++i) {
            const double theta = 2 * kPi * i / slices;
            const glm::vec3 p(std::sin(phi) * std::cos(theta), std::cos(phi), -std::sin(phi) * std::sin(theta));
            m.vertices.push_back({p, p, {float(i) / slices, float(j) / stacks}});
        }
    }
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const uint32_t a = uint32_t(j * (slices + 1) + i), b = a + 1;
            const uint32_t c = a + uint32_t(slices + 1), d = c + 1;
            addTriangle(m, a, c, b);
            addTriangle(m, b, c, d);
        }
    }
    return m;
}

// ---------------------------------------------------------------- rasterization ----

TEST(OracleRaster, ScreenFillingQuadIsCoveredEverywhere) {
    const State s = rasterState();
    const OracleImage img = renderOracle(s, windowQuad(s, -10, -10, 100, 70));
    EXPECT_EQ(count(img.covered), s.width * s.height);
    const size_t c = at(img, 45, 30);
    const glm::dvec3 want = eyeFromWindow(s, 45.5, 30.5, -30);
    EXPECT_NEAR(glm::length(img.position[c] - want), 0.0, 1e-5);
    EXPECT_NEAR(glm::length(img.normal[c] - glm::dvec3(0, 0, 1)), 0.0, 1e-6);
    expectColor(img.color[c], oracleLight(s, img.position[c], img.normal[c]));
    // Default light at (4, 1, -15) in eye space, 15 degree spot off here: plainly lit magenta.
    EXPECT_GT(img.color[c].r, 0.3);
    EXPECT_LT(img.color[c].g, img.color[c].r);
}

TEST(OracleRaster, BackgroundWhereNothingIsDrawn) {
    const State s = rasterState();
    const OracleImage img = renderOracle(s, windowQuad(s, 10, 10, 20, 20));
    const size_t p = at(img, 70, 50);
    EXPECT_EQ(img.covered[p], 0);
    EXPECT_EQ(img.triangle[p], -1);
    expectColor(img.color[p], glm::dvec4(s.background));
}

TEST(OracleRaster, TriangleCoverageMatchesItsArea) {
    const State s = rasterState();
    Mesh m;
    const glm::dvec2 p0(10.3, 12.7), p1(60.1, 20.2), p2(25.4, 55.9);
    addTriangle(m, addWindowVertex(m, s, p0.x, p0.y), addWindowVertex(m, s, p1.x, p1.y),
                addWindowVertex(m, s, p2.x, p2.y));
    const OracleImage img = renderOracle(s, m);
    const double area = 0.5 * std::abs((p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x));
    EXPECT_NEAR(count(img.covered), area, 3.0);
}

TEST(OracleRaster, SharedEdgeThroughPixelCentresCoversEachPixelOnce) {
    const State s = rasterState();
    // Every edge of this quad, the diagonal included, runs through pixel centres.
    const OracleImage img = renderOracle(s, windowQuad(s, 10.5, 10.5, 40.5, 40.5, -30, true));
    int first = 0, second = 0;
    for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
            const size_t p = at(img, x, y);
            const bool inside = x >= 10 && x < 40 && y >= 10 && y < 40;  // top-left rule
            ASSERT_EQ(img.fragments[p], inside ? 1 : 0) << x << "," << y;
            first += img.triangle[p] == 0;
            second += img.triangle[p] == 1;
        }
    }
    EXPECT_EQ(first + second, 900);
    // The diagonal y = x belongs to one triangle only; the split is 435 + 465 either way.
    EXPECT_EQ(std::min(first, second), 435);
}

TEST(OracleRaster, TriangleFanWithAlternatingWindingHasNoGapsOrOverlaps) {
    State s = rasterState();
    s.perspective = true;
    Mesh m;
    const glm::dvec2 centre(45.3, 30.7);
    const uint32_t c = addWindowVertex(m, s, centre.x, centre.y, -30);
    std::vector<uint32_t> ring;
    for (int i = 0; i < 8; ++i) {
        const double a = 2 * kPi * i / 8 + 0.1;
        ring.push_back(addWindowVertex(m, s, centre.x + 20 * std::cos(a), centre.y + 20 * std::sin(a),
                                       -30 - 3 * std::cos(a)));
    }
    for (int i = 0; i < 8; ++i) {
        const uint32_t a = ring[size_t(i)], b = ring[size_t((i + 1) % 8)];
        if (i % 2) addTriangle(m, c, a, b);
        else addTriangle(m, c, b, a);
    }
    const OracleImage img = renderOracle(s, m);
    int covered = 0;
    for (size_t p = 0; p < img.fragments.size(); ++p) {
        ASSERT_LE(img.fragments[p], 1);
        covered += img.fragments[p];
    }
    EXPECT_EQ(covered, count(img.covered));
    EXPECT_NEAR(covered, 0.5 * 8 * 20 * 20 * std::sin(2 * kPi / 8), 5.0);
}

TEST(OracleRaster, NearerTriangleWinsWhateverTheOrder) {
    const State s = rasterState();
    for (int order = 0; order < 2; ++order) {
        Mesh m;
        const double zFar = -32, zNear = -28;
        const double zs[2] = {order ? zNear : zFar, order ? zFar : zNear};
        for (double z : zs)
            addTriangle(m, addWindowVertex(m, s, 5, 5, z), addWindowVertex(m, s, 80, 10, z),
                        addWindowVertex(m, s, 30, 55, z));
        const OracleImage img = renderOracle(s, m);
        const size_t p = at(img, 35, 25);
        EXPECT_EQ(img.triangle[p], order ? 0 : 1);
        EXPECT_EQ(img.fragments[p], 2);
        EXPECT_NEAR(img.position[p].z, zNear, 1e-5);
        EXPECT_LT(img.depth[p], 1.0);
    }
}

TEST(OracleRaster, PerspectiveInterpolationStaysOnTheReceedingPlane) {
    State s = rasterState(180, 120);
    s.perspective = true;
    Mesh m;
    // A floor y = -4 (eye space) from 5 to 55 units ahead: one quad, strongly foreshortened.
    const glm::dvec3 eye[4] = {{-20, -4, -5}, {20, -4, -5}, {20, -4, -55}, {-20, -4, -55}};
    for (const glm::dvec3& e : eye) m.vertices.push_back({glm::vec3(modelFromEye(s, e)), {0, 1, 0}, {0, 0}});
    addTriangle(m, 0, 1, 2);
    addTriangle(m, 0, 2, 3);
    const OracleImage img = renderOracle(s, m);
    ASSERT_GT(count(img.covered), 1000);
    double worstPlane = 0, worstRay = 0;
    for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
            const size_t p = at(img, x, y);
            if (!img.covered[p]) continue;
            const glm::dvec3 ray = glm::normalize(eyeFromWindow(s, x + 0.5, y + 0.5, -1));
            worstPlane = std::max(worstPlane, std::abs(img.position[p].y + 4));
            worstRay = std::max(worstRay, glm::length(glm::cross(glm::normalize(img.position[p]), ray)));
        }
    }
    // Float vertex storage (1e-7 relative) bounds the plane error; the ray error is the
    // sample's own position.
    EXPECT_LT(worstPlane, 1e-4);
    EXPECT_LT(worstRay, 1e-6);
}

TEST(OracleRaster, NearPlaneClippingKeepsThePartInFront) {
    State s = rasterState(90, 60);
    s.perspective = true;
    Mesh m;
    // The floor now runs behind the camera (eye z = +10): it must be clipped at z = -near.
    const glm::dvec3 eye[4] = {{-20, -4, 10}, {20, -4, 10}, {20, -4, -55}, {-20, -4, -55}};
    for (const glm::dvec3& e : eye) m.vertices.push_back({glm::vec3(modelFromEye(s, e)), {0, 1, 0}, {0, 0}});
    addTriangle(m, 0, 1, 2);
    addTriangle(m, 0, 2, 3);
    const OracleImage img = renderOracle(s, m);
    for (int x = 0; x < s.width; ++x) EXPECT_EQ(img.covered[at(img, x, s.height - 1)], 1) << x;
    EXPECT_EQ(img.covered[at(img, 45, 0)], 0);  // above the horizon
    for (size_t p = 0; p < img.covered.size(); ++p) {
        if (!img.covered[p]) continue;
        ASSERT_LE(img.position[p].z, -s.nearPlane * (1 - 1e-6));
        ASSERT_NEAR(img.position[p].y, -4, 1e-4);
    }
}

// ---------------------------------------------------------------- shading models ----

// A spot aimed at the middle of a two-triangle quad, its cone too narrow to reach a vertex.
State narrowSpotOnQuad() {
    State s = rasterState();
    s.LightSource.spotCutoff = 10;
    s.LightSource.spotDirection = glm::vec3(0, 0, -1);
    setLightEye(s, eyeFromWindow(s, 45, 30, -20));
    return s;
}

TEST(OracleShading, GouraudSmearsTheSpotWherePhongShowsIt) {
    State s = narrowSpotOnQuad();
    const Mesh quad = windowQuad(s, 5, 5, 85, 55);
    const size_t c = size_t(30) * s.width + 45;
    s.varsUnif.typeIllumination = Phong;
    const OracleImage phong = renderOracle(s, quad);
    s.varsUnif.typeIllumination = Gouraud;
    const OracleImage gouraud = renderOracle(s, quad);
    s.varsUnif.typeIllumination = Lambert;
    const OracleImage lambert = renderOracle(s, quad);
    EXPECT_GT(phong.color[c].r, 0.5);
    EXPECT_LT(gouraud.color[c].r, 1e-9);  // every vertex is outside the cone
    // A flat quad whose vertex normals are the face normal: Lambert and Phong agree.
    expectColor(lambert.color[c], phong.color[c], 1e-9);
}

TEST(OracleShading, GouraudClampsEachVertexBeforeInterpolating) {
    State s = rasterState();
    s.varsUnif.typeIllumination = Gouraud;
    s.LightSource.diffuse = glm::vec4(3, 3, 3, 1);
    s.LightSource.ambient = s.LightSource.specular = glm::vec4(0, 0, 0, 1);
    s.FrontMaterial.diffuse = glm::vec4(1, 1, 1, 1);
    s.LightSource.position = glm::vec4(0, 0, 1000, 1);  // far in front: L ~ +z everywhere
    Mesh m;
    const glm::vec3 lit(0, 0, 1), dark(0, 0, -1);
    const uint32_t a = addWindowVertex(m, s, 5, 5, -30, lit), b = addWindowVertex(m, s, 85, 5, -30, dark);
    const uint32_t c = addWindowVertex(m, s, 85, 55, -30, dark), d = addWindowVertex(m, s, 5, 55, -30, lit);
    addTriangle(m, a, b, c);
    addTriangle(m, a, c, d);
    const OracleImage img = renderOracle(s, m);
    // Half way across: (1 + 0) / 2, not min(1, (3 + 0) / 2).
    EXPECT_NEAR(img.color[at(img, 44, 20)].r, (85 - 44.5) / 80, 1e-6);
}

TEST(OracleShading, LambertNormalIsTheFaceNormalAndFollowsTheWinding) {
    State s = rasterState();
    s.varsUnif.typeIllumination = Lambert;
    s.varsUnif.afficheNormales = true;
    const glm::vec3 wrong(1, 0, 0);
    for (int flip = 0; flip < 2; ++flip) {
        Mesh m;
        const uint32_t a = addWindowVertex(m, s, 10, 10, -28, wrong);
        const uint32_t b = addWindowVertex(m, s, 80, 15, -31, wrong);
        const uint32_t c = addWindowVertex(m, s, 30, 50, -33, wrong);
        if (flip) addTriangle(m, a, c, b);
        else addTriangle(m, a, b, c);
        const OracleImage img = renderOracle(s, m);
        const glm::dvec3 pa = eyeFromWindow(s, 10, 10, -28), pb = eyeFromWindow(s, 80, 15, -31),
                         pc = eyeFromWindow(s, 30, 50, -33);
        glm::dvec3 want = glm::normalize(glm::cross(pb - pa, pc - pa));
        if (flip) want = -want;
        const size_t p = at(img, 40, 25);
        ASSERT_EQ(img.covered[p], 1);
        EXPECT_NEAR(glm::length(img.normal[p] - want), 0.0, 1e-5);
        expectColor(img.color[p], glm::dvec4(0.5 + 0.5 * want, 1), 1e-5);
    }
}

TEST(OracleShading, PhongRenormalisesTheInterpolatedNormal) {
    State s = rasterState();
    s.varsUnif.afficheNormales = true;
    Mesh m;
    // Normals 90 degrees apart: their average has length 0.707 before renormalisation.
    const glm::vec3 left(-1, 0, 0), right(1, 0, 0);
    const uint32_t a = addWindowVertex(m, s, 5, 5, -30, left), b = addWindowVertex(m, s, 85, 5, -30, right);
    const uint32_t c = addWindowVertex(m, s, 85, 55, -30, right), d = addWindowVertex(m, s, 5, 55, -30, left);
    addTriangle(m, a, b, c);
    addTriangle(m, a, c, d);
    for (auto& v : m.vertices) v.normal = glm::normalize(v.normal + glm::vec3(0, 0, 1));
    const OracleImage img = renderOracle(s, m);
    const size_t p = at(img, 44, 20);  // x centre 44.5: 0.4375 of the way
    EXPECT_NEAR(glm::length(img.normal[p]), 1.0, 1e-12);
    const double t = (44.5 - 5) / 80;
    const glm::dvec3 n0 = glm::normalize(glm::dvec3(-1, 0, 1)), n1 = glm::normalize(glm::dvec3(1, 0, 1));
    const glm::dvec3 want = glm::normalize(glm::mix(n0, n1, t));
    expectColor(img.color[p], glm::dvec4(0.5 + 0.5 * want, 1), 1e-5);
}

// ---------------------------------------------------------------- edge mask ----

TEST(OracleEdge, MarksTheSilhouetteNotTheInterior) {
    const State s = rasterState();
    const OracleImage img = renderOracle(s, windowQuad(s, 20.25, 15.25, 70.75, 45.75));
    for (int y = 1; y < s.height - 1; ++y) {
        for (int x = 1; x < s.width - 1; ++x) {
            const size_t p = at(img, x, y);
            bool mixed = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) mixed |= img.covered[at(img, x + dx, y + dy)] != img.covered[p];
            // The diagonal from (20.25, 15.25) to (70.75, 45.75): rule 3 may mark samples on it.
            const double d = std::abs((x + 0.5 - 20.25) * 30.5 - (y + 0.5 - 15.25) * 50.5) / std::hypot(30.5, 50.5);
            if (mixed) {
                EXPECT_EQ(img.edge[p], 1) << x << "," << y;
            } else if (d > 0.01) {
                EXPECT_EQ(img.edge[p], 0) << x << "," << y;
            }
        }
    }
    EXPECT_EQ(img.edge[at(img, 45, 5)], 0);  // background away from the quad
}

TEST(OracleEdge, MarksAnOcclusionBoundaryInsideTheCoverage) {
    const State s = rasterState();
    Mesh m = windowQuad(s, -5, -5, 95, 65, -32);  // a wall behind
    const Mesh front = windowQuad(s, 30.3, 20.3, 60.7, 40.7, -28);
    const uint32_t base = uint32_t(m.vertices.size());
    m.vertices.insert(m.vertices.end(), front.vertices.begin(), front.vertices.end());
    for (uint32_t i : front.indices) m.indices.push_back(base + i);
    const OracleImage img = renderOracle(s, m);
    EXPECT_EQ(count(img.covered), s.width * s.height);
    EXPECT_EQ(img.edge[at(img, 30, 30)], 1);  // the front quad's left boundary
    EXPECT_EQ(img.edge[at(img, 29, 30)], 1);
    EXPECT_EQ(img.edge[at(img, 45, 20)], 1);  // its top boundary
    EXPECT_EQ(img.edge[at(img, 10, 50)], 0);  // the wall alone
    EXPECT_EQ(img.edge[at(img, 36, 36)], 0);  // the front quad alone, off its diagonal
}

TEST(OracleEdge, MarksDepthTiesBetweenUnconnectedSurfaces) {
    const State s = rasterState();
    Mesh m = windowQuad(s, 10, 10, 80, 50);
    const Mesh twin = windowQuad(s, 10, 10, 80, 50);
    const uint32_t base = uint32_t(m.vertices.size());
    m.vertices.insert(m.vertices.end(), twin.vertices.begin(), twin.vertices.end());
    for (uint32_t i : twin.indices) m.indices.push_back(base + i);
    // Bit copies would weld into one connected surface: shift the twin by 1/270 pixel
    // sideways, which leaves the (orthographic) depths equal.
    for (size_t i = base; i < m.vertices.size(); ++i) m.vertices[i].position.x += 1e-3f;
    const OracleImage img = renderOracle(s, m);
    EXPECT_EQ(img.edge[at(img, 40, 30)], 1);
}

// ---------------------------------------------------------------- speed ----

TEST(OraclePerf, SphereAt900x600) {
    State s;  // the default frame: orthographic, scale 5, Phong, 15 degree spot
    s.model = Sphere;
    const Mesh sphere = uvSphere(32, 32);
    const auto t0 = std::chrono::steady_clock::now();
    const OracleImage img = renderOracle(s, sphere);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[ oracle ] 900x600, 32x32 sphere (%zu triangles): %.1f ms, %d covered, %d edge\n",
                sphere.indices.size() / 3, ms, count(img.covered), count(img.edge));
    // Radius 5 at 37.5 px per unit: a disc of about 187.5 px radius.
    EXPECT_NEAR(count(img.covered), kPi * 187.5 * 187.5, 0.02 * kPi * 187.5 * 187.5);
    EXPECT_LT(ms, 3000.0);
}

}  // namespace
}  // namespace tp3
