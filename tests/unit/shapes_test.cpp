// The seven models: geometry (normals, winding, areas), texture coordinates and placement.
#include <gtest/gtest.h>
#include <cmath>
#include <map>
#include <tuple>
#include <glm/gtc/matrix_transform.hpp>
#include "scene/shapes.h"
#include "scene/teapot_data.h"

namespace tp3 {
namespace {

glm::dvec3 pos(const Mesh& m, uint32_t i) { return glm::dvec3(m.vertices[i].position); }

// Twice the area, along the counter-clockwise face normal.
glm::dvec3 geometricNormal(const Mesh& m, size_t firstIndex) {
    const glm::dvec3 a = pos(m, m.indices[firstIndex]), b = pos(m, m.indices[firstIndex + 1]),
                     c = pos(m, m.indices[firstIndex + 2]);
    return glm::cross(b - a, c - a);
}

// Fraction of the triangles whose counter-clockwise normal agrees with all three vertex normals.
double windingAgreement(const Mesh& m) {
    size_t good = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::dvec3 g = geometricNormal(m, t);
        bool ok = true;
        for (int k = 0; k < 3; ++k) ok = ok && glm::dot(g, glm::dvec3(m.vertices[m.indices[t + k]].normal)) > 0;
        good += ok;
    }
    return double(good) / double(m.indices.size() / 3);
}

// ------------------------------------------------------------ every model, a few tessellations

class ShapesModels : public ::testing::TestWithParam<std::tuple<int, int>> {
protected:
    int model() const { return std::get<0>(GetParam()); }
    Mesh mesh() const { return makeModelMesh(std::get<0>(GetParam()), std::get<1>(GetParam())); }
};

TEST_P(ShapesModels, IndicesInRangeAndNoFlatTriangles) {
    const Mesh m = mesh();
    ASSERT_FALSE(m.indices.empty());
    ASSERT_EQ(m.indices.size() % 3, 0u);
    for (uint32_t i : m.indices) ASSERT_LT(i, m.vertices.size());
    for (size_t t = 0; t < m.indices.size(); t += 3)
        ASSERT_GT(0.5 * glm::length(geometricNormal(m, t)), 1e-12) << "triangle " << t / 3;
}

TEST_P(ShapesModels, NormalsAreFiniteUnitVectors) {
    for (const Vertex& v : mesh().vertices) {
        ASSERT_TRUE(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) && std::isfinite(v.normal.z));
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
        ASSERT_TRUE(std::isfinite(v.texCoord.x) && std::isfinite(v.texCoord.y));
    }
}

TEST_P(ShapesModels, CounterClockwiseSeenFromWhereTheNormalsPoint) {
    const double agreement = windingAgreement(mesh());
    // A coarse teapot's triangles can cut across a curved patch (a few of 1560 at 6 points per
    // side, none from 8 up); the analytic shapes agree everywhere.
    if (model() == Teapot) {
        EXPECT_GE(agreement, 0.99);
    } else {
        EXPECT_EQ(agreement, 1.0);
    }
}

INSTANTIATE_TEST_SUITE_P(ShapesAll, ShapesModels,
                         ::testing::Combine(::testing::Range(0, int(ModelCount)), ::testing::Values(0, 5, 13)),
                         [](const auto& info) {
                             std::string name = modelName(std::get<0>(info.param));
                             for (char& c : name) if (c == ' ') c = '_';
                             return name + "_tess" + std::to_string(std::get<1>(info.param));
                         });

// A vector an outward normal at p has a positive dot product with (the teapot: ShapesTeapot).
glm::dvec3 outwardReference(int model, const glm::dvec3& p) {
    switch (model) {
        case Cylinder:
        case Cone: return p - glm::dvec3(0, 0, 1.5);  // centre of the height-3 solid
        case Torus: return p - glm::dvec3(0.8 * glm::normalize(glm::dvec2(p)), 0);  // from the tube's centre circle
        default: return p;  // cubes and sphere, centred on the origin
    }
}

using ShapesAnalytic = ShapesModels;

TEST_P(ShapesAnalytic, NormalsPointOutward) {
    for (const Vertex& v : mesh().vertices) {
        ASSERT_GT(glm::dot(glm::dvec3(v.normal), outwardReference(model(), glm::dvec3(v.position))), 0.0)
            << "at " << v.position.x << " " << v.position.y << " " << v.position.z;
    }
}

INSTANTIATE_TEST_SUITE_P(ShapesAll, ShapesAnalytic,
                         ::testing::Combine(::testing::Values(int(Cube), int(Torus), int(Sphere), int(SecondCube),
                                                              int(Cylinder), int(Cone)),
                                            ::testing::Values(0, 5, 13)),
                         [](const auto& info) {
                             std::string name = modelName(std::get<0>(info.param));
                             for (char& c : name) if (c == ' ') c = '_';
                             return name + "_tess" + std::to_string(std::get<1>(info.param));
                         });

// ------------------------------------------------------------ default sizes

TEST(ShapesModelMesh, DefaultSizes) {
    auto triangles = [](const Mesh& m) { return m.indices.size() / 3; };
    const Mesh cube = makeModelMesh(Cube, 0), torus = makeModelMesh(Torus, 0),
               sphere = makeModelMesh(Sphere, 0), teapot = makeModelMesh(Teapot, 0),
               cylinder = makeModelMesh(Cylinder, 0), cone = makeModelMesh(Cone, 0);
    EXPECT_EQ(triangles(cube), 12u);
    EXPECT_EQ(torus.vertices.size(), 33u * 33u);  // seam duplicated in both directions
    EXPECT_EQ(triangles(torus), 2u * 32u * 32u);
    EXPECT_EQ(sphere.vertices.size(), 33u * 31u + 2u * 32u);  // 31 rings, 32 vertices per pole
    EXPECT_EQ(triangles(sphere), 2u * 32u * 30u + 2u * 32u);  // one triangle per slice at a pole
    EXPECT_EQ(teapot.vertices.size(), 32u * 14u * 14u);
    EXPECT_EQ(triangles(teapot), 32u * 13u * 13u * 2u - 8u * 13u);  // 8 patches have a collapsed edge
    EXPECT_EQ(cylinder.vertices.size(), 33u * 33u + 2u * 33u);  // side + two caps (centre + 32)
    EXPECT_EQ(triangles(cylinder), 2u * 32u * 32u + 2u * 32u);
    EXPECT_EQ(cone.vertices.size(), 32u + 32u * 33u + 33u);  // apex row, side rows, one cap
    EXPECT_EQ(triangles(cone), 2u * 32u * 32u - 32u + 32u);
    EXPECT_EQ(makeModelMesh(Teapot, 6).vertices.size(), 32u * 7u * 7u);  // tessellation + 1 points
    EXPECT_EQ(makeModelMesh(Cube, 9).vertices.size(), 24u);               // the cube ignores it
}

// What the wireframe's choice of style asks each idle step, for states one key away too: the
// count without the mesh, equal to the mesh's at the keys' tessellations, the clamps' edges
// (below 3 segments, the teapot past 64) and the default, and every teapot's.
TEST(ShapesModelMesh, TriangleCountWithoutMakingTheMesh) {
    auto expectSame = [](int model, int tessellation) {
        EXPECT_EQ(modelTriangleCount(model, tessellation), makeModelMesh(model, tessellation).indices.size() / 3)
            << modelName(model) << ", tessellation " << tessellation;
    };
    for (int model = 0; model < ModelCount; ++model)
        for (int tessellation : {0, 1, 2, 3, 7, 8, 13, 16, 32, 63, 64, 65, 128, 256}) expectSame(model, tessellation);
    // Every one the teapot has (past 64 it stays at 64): its flat halves are left out.
    for (int tessellation = 0; tessellation <= 65; ++tessellation) expectSame(Teapot, tessellation);
    EXPECT_EQ(modelTriangleCount(ModelCount, 0), 0u);
}

// ------------------------------------------------------------ cube

struct Face {
    glm::vec3 normal;
    std::vector<Vertex> corners;
};

std::vector<Face> cubeFaces(const Mesh& m) {
    std::vector<Face> faces;
    for (size_t f = 0; f < 6; ++f) {
        Face face{m.vertices[4 * f].normal, {}};
        for (size_t k = 0; k < 4; ++k) face.corners.push_back(m.vertices[4 * f + k]);
        faces.push_back(face);
    }
    return faces;
}

// The direction "up" in the face's picture, seen from outside.
glm::vec3 faceUp(const glm::vec3& normal) {
    if (normal.y > 0.5f) return {0, 0, -1};
    if (normal.y < -0.5f) return {0, 0, 1};
    return {0, 1, 0};
}

// s grows to the viewer's right and t grows upward on every face seen from outside.
void expectUprightAndNotMirrored(const Face& face) {
    const glm::vec3 up = faceUp(face.normal), right = glm::cross(up, face.normal);
    for (const Vertex& a : face.corners) {
        for (const Vertex& b : face.corners) {
            const float dr = glm::dot(b.position - a.position, right), du = glm::dot(b.position - a.position, up);
            if (std::abs(dr) > 1e-6f) { EXPECT_EQ(dr > 0, b.texCoord.x > a.texCoord.x); }
            if (std::abs(du) > 1e-6f) { EXPECT_EQ(du > 0, b.texCoord.y > a.texCoord.y); }
        }
    }
}

TEST(ShapesCube, SixFlatFacesOfFourVertices) {
    const Mesh m = makeCube(1.0f);
    ASSERT_EQ(m.vertices.size(), 24u);
    ASSERT_EQ(m.indices.size(), 36u);
    std::map<std::tuple<int, int, int>, int> normals;
    for (const Face& f : cubeFaces(m)) {
        ++normals[{int(f.normal.x), int(f.normal.y), int(f.normal.z)}];
        for (const Vertex& v : f.corners) {
            EXPECT_EQ(v.normal, f.normal);
            EXPECT_FLOAT_EQ(glm::dot(v.position, f.normal), 1.0f);  // on the face's plane
            for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(std::abs(v.position[k]), 1.0f);
        }
    }
    EXPECT_EQ(normals.size(), 6u);
    // The six faces' triangles use their own four vertices only.
    for (size_t t = 0; t < 36; ++t) EXPECT_EQ(m.indices[t] / 4, t / 6);
    EXPECT_FLOAT_EQ(makeCube(0.5f).vertices[0].position.z, 0.5f);
}

// The number shown by the atlas cell that holds (s, t).
int dieNumber(glm::vec2 st) {
    const std::map<std::pair<int, int>, int> cells = {{{1, 1}, 1}, {{0, 1}, 2}, {{2, 1}, 5},
                                                      {{1, 0}, 3}, {{2, 0}, 6}, {{1, 2}, 4}};
    const auto it = cells.find({int(std::floor(st.x * 3)), int(std::floor(st.y * 3))});
    return it == cells.end() ? 0 : it->second;
}

TEST(ShapesCube, DiceFacesShowTheirNumberUpright) {
    const Mesh m = makeModelMesh(Cube, 0, TextureDice);
    const std::map<std::tuple<int, int, int>, int> expected = {
        {{0, 0, 1}, 1}, {{0, 0, -1}, 6}, {{-1, 0, 0}, 2}, {{1, 0, 0}, 5}, {{0, 1, 0}, 4}, {{0, -1, 0}, 3}};
    std::map<std::tuple<int, int, int>, int> shown;
    for (const Face& f : cubeFaces(m)) {
        glm::vec2 centre(0);
        for (const Vertex& v : f.corners) centre += 0.25f * v.texCoord;
        const int number = dieNumber(centre);
        // The whole face stays inside its cell, which it fills.
        const glm::vec2 cell = glm::floor(centre * 3.0f) / 3.0f;
        for (const Vertex& v : f.corners) {
            EXPECT_GE(v.texCoord.x, cell.x - 1e-6f);
            EXPECT_LE(v.texCoord.x, cell.x + 1.0f / 3 + 1e-6f);
            EXPECT_GE(v.texCoord.y, cell.y - 1e-6f);
            EXPECT_LE(v.texCoord.y, cell.y + 1.0f / 3 + 1e-6f);
        }
        shown[{int(f.normal.x), int(f.normal.y), int(f.normal.z)}] = number;
        expectUprightAndNotMirrored(f);
    }
    EXPECT_EQ(shown, expected);
    for (const auto& [n, number] : shown) {
        const auto opposite = shown.at({-std::get<0>(n), -std::get<1>(n), -std::get<2>(n)});
        EXPECT_EQ(number + opposite, 7);
    }
    // The second cube is the same die.
    EXPECT_EQ(makeModelMesh(SecondCube, 0, TextureDice).vertices[0].texCoord, m.vertices[0].texCoord);
}

TEST(ShapesCube, FrontFaceOfTheDieIsUpright) {
    const Mesh m = makeModelMesh(Cube, 0, TextureDice);
    for (const Vertex& a : m.vertices) {
        for (const Vertex& b : m.vertices) {
            if (a.normal != glm::vec3(0, 0, 1) || b.normal != a.normal) continue;
            if (b.position.y > a.position.y) { EXPECT_GT(b.texCoord.y, a.texCoord.y); }
            if (b.position.x > a.position.x) { EXPECT_GT(b.texCoord.x, a.texCoord.x); }
        }
    }
}

TEST(ShapesCube, CheckerboardRunsThreeTimesAcrossEachFace) {
    for (int tex : {int(TextureNone), int(TextureCheckerboard)}) {
        for (const Face& f : cubeFaces(makeModelMesh(Cube, 0, tex))) {
            glm::vec2 lo(1e9f), hi(-1e9f);
            for (const Vertex& v : f.corners) {
                lo = glm::min(lo, v.texCoord);
                hi = glm::max(hi, v.texCoord);
            }
            EXPECT_EQ(lo, glm::vec2(0));
            EXPECT_EQ(hi, glm::vec2(3));
            expectUprightAndNotMirrored(f);
        }
    }
}

// ------------------------------------------------------------ sphere, cylinder, cone, torus

TEST(ShapesSphere, PolesAreExactAndTexCoordsSpanTheUnitSquare) {
    const Mesh m = makeSphere(2.0f, 8, 6);
    int poles = 0;
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::length(v.position), 2.0f, 1e-5f);
        EXPECT_GE(v.texCoord.x, 0.0f);
        EXPECT_LE(v.texCoord.x, 1.0f);
        if (std::abs(v.position.z) == 2.0f) {
            ++poles;
            EXPECT_EQ(v.normal, glm::vec3(0, 0, v.position.z / 2));
            EXPECT_EQ(v.texCoord.y, v.position.z > 0 ? 1.0f : 0.0f);
        }
        // v is the latitude.
        EXPECT_NEAR(v.texCoord.y, std::asin(std::clamp(v.position.z / 2.0f, -1.0f, 1.0f)) / 3.14159265f + 0.5f, 1e-5f);
    }
    EXPECT_EQ(poles, 2 * 8);  // one pole vertex per slice at each end
}

TEST(ShapesCylinder, SideAndCapsFollowGlu) {
    const Mesh m = makeCylinder(0.3f, 0.3f, 3.0f, 16, 4);
    int caps = 0;
    for (const Vertex& v : m.vertices) {
        EXPECT_GE(v.position.z, -1e-6f);
        EXPECT_LE(v.position.z, 3.0f + 1e-6f);
        if (std::abs(v.normal.z) > 0.5f) {  // a cap: axial normal, planar texture coordinates
            ++caps;
            EXPECT_EQ(v.normal, glm::vec3(0, 0, v.position.z > 1.5f ? 1 : -1));
            EXPECT_NEAR(v.texCoord.x, 0.5f + 0.5f * v.position.x / 0.3f, 1e-5f);
            EXPECT_NEAR(v.texCoord.y, 0.5f + 0.5f * v.position.y / 0.3f, 1e-5f);
        } else {  // the side: radial normal, u = angle / 2 pi, v = z / height
            EXPECT_NEAR(v.normal.z, 0.0f, 1e-6f);
            EXPECT_NEAR(v.texCoord.y, v.position.z / 3.0f, 1e-5f);
            const float angle = std::atan2(v.position.y, v.position.x);
            const float u = angle < -1e-6f ? angle / 6.2831853f + 1 : angle / 6.2831853f;
            if (v.texCoord.x < 1.0f) { EXPECT_NEAR(v.texCoord.x, u, 1e-5f); }
        }
    }
    EXPECT_EQ(caps, 2 * 17);
}

TEST(ShapesCone, ApexNormalsAreSlanted) {
    const Mesh m = makeModelMesh(Cone, 0);
    const glm::vec2 slope = glm::normalize(glm::vec2(3.0f, -0.5f));  // (radial, z) of the side normal
    int apex = 0;
    for (const Vertex& v : m.vertices) {
        if (v.normal.z > 0.5f) continue;  // the cap at z = 3
        EXPECT_NEAR(v.normal.z, slope.y, 1e-5f);
        EXPECT_NEAR(glm::length(glm::vec2(v.normal)), slope.x, 1e-5f);
        if (glm::length(v.position) == 0.0f) ++apex;
    }
    EXPECT_EQ(apex, 32);
    bool hasBottomCap = false;
    for (const Vertex& v : m.vertices) hasBottomCap = hasBottomCap || v.normal.z < -0.9f;
    EXPECT_FALSE(hasBottomCap);  // radius 0 there
}

TEST(ShapesTorus, SeamsCoincideAndTexCoordsAreTheAngles) {
    const Mesh m = makeTorus(0.4f, 0.8f, 8, 12);
    ASSERT_EQ(m.vertices.size(), 13u * 9u);
    for (size_t i = 0; i < m.vertices.size(); ++i) {
        const Vertex& v = m.vertices[i];
        EXPECT_NEAR(v.position.z, 0.4f * std::sin(6.2831853f * v.texCoord.y), 1e-5f);
        if (v.texCoord.x == 1.0f) { EXPECT_EQ(v.position, m.vertices[i - 12].position); }  // the row's first
        if (v.texCoord.y == 1.0f) { EXPECT_EQ(v.position, m.vertices[i - 8 * 13].position); }  // column's first
    }
    float zmax = 0;
    for (const Vertex& v : m.vertices) zmax = std::max(zmax, std::abs(v.position.z));
    EXPECT_FLOAT_EQ(zmax, 0.4f);  // lies in the xy plane, axis z
}

// ------------------------------------------------------------ teapot

TEST(ShapesTeapot, DataHasThe306PointsAnd32Patches) {
    int maxIndex = 0;
    for (const auto& patch : teapot::kPatches)
        for (uint16_t i : patch) {
            EXPECT_GE(i, 1);
            maxIndex = std::max<int>(maxIndex, i);
        }
    EXPECT_EQ(maxIndex, teapot::kPointCount);
    EXPECT_EQ(teapot::kPatchCount, 32);
}

TEST(ShapesTeapot, BoundingBoxIsTheClassicOne) {
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const Vertex& v : makeTeapot(14).vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    EXPECT_NEAR(lo.z, 0.0f, 1e-6f);
    EXPECT_NEAR(hi.z, 3.15f, 1e-5f);
    EXPECT_NEAR(lo.y, -2.0f, 1e-5f);
    EXPECT_NEAR(hi.y, 2.0f, 1e-5f);
    EXPECT_NEAR(hi.x, 3.434f, 2e-3f);  // the spout's tip
    EXPECT_NEAR(lo.x, -3.0f, 1e-5f);   // the handle's outer edge is a patch edge
}

// The normal at the vertex of patch p, grid point (r, c), for n points per side.
const Vertex& patchVertex(const Mesh& m, int patch, int n, int r, int c) {
    return m.vertices[size_t(patch) * n * n + size_t(r) * n + c];
}

TEST(ShapesTeapot, NormalsPointOutward) {
    const int n = 15;  // odd, so each patch has a centre vertex
    const Mesh m = makeTeapot(n);
    for (int patch = 0; patch < teapot::kPatchCount; ++patch) {
        for (int r = 0; r < n; ++r) {
            for (int c = 0; c < n; ++c) {
                const Vertex& v = patchVertex(m, patch, n, r, c);
                const glm::vec3 radial(v.position.x, v.position.y, 0);
                switch (teapot::partOf(patch)) {
                    case teapot::Part::Body: EXPECT_GT(glm::dot(v.normal, radial), 0) << patch; break;
                    case teapot::Part::Bottom: EXPECT_LT(v.normal.z, 1e-4f) << patch; break;
                    default: break;
                }
            }
        }
        // At the patch's centre: the lip's top faces up, the lid and knob away from the axis,
        // each half of the handle and spout tubes away from the plane y = 0.
        const Vertex& v = patchVertex(m, patch, n, n / 2, n / 2);
        switch (teapot::partOf(patch)) {
            case teapot::Part::Rim: EXPECT_GT(v.normal.z, 0.9f) << patch; break;
            case teapot::Part::Lid: EXPECT_GT(v.normal.x * v.position.x + v.normal.y * v.position.y, 0) << patch; break;
            case teapot::Part::Handle:
            case teapot::Part::Spout: EXPECT_GT(v.normal.y * v.position.y, 0) << patch; break;
            default: break;
        }
    }
}

TEST(ShapesTeapot, CollapsedCornersHaveAxialNormals) {
    int top = 0, bottom = 0;
    for (const Vertex& v : makeTeapot(14).vertices) {
        if (v.position == glm::vec3(0, 0, 3.15f)) {
            ++top;
            EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
        }
        if (v.position == glm::vec3(0, 0, 0)) {
            ++bottom;
            EXPECT_NEAR(v.normal.z, -1.0f, 1e-6f);
        }
    }
    EXPECT_EQ(top, 4 * 14);  // the first row of each of the four knob patches
    EXPECT_EQ(bottom, 4 * 14);
}

TEST(ShapesTeapot, TexCoordsAreThePatchParameters) {
    const int n = 5;
    const Mesh m = makeTeapot(n);
    for (int patch = 0; patch < 32; ++patch)
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c)
                EXPECT_EQ(patchVertex(m, patch, n, r, c).texCoord, glm::vec2(c / 4.0f, r / 4.0f));
}

// ------------------------------------------------------------ placement and names

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1)); }

TEST(ShapesPlacement, TeapotStandsUpAndIsRoughlyCentred) {
    const glm::mat4 m = modelPlacement(Teapot);
    const glm::vec3 lidTop = apply(m, {0, 0, 3.15f}), bottom = apply(m, {0, 0, 0});
    EXPECT_NEAR(lidTop.y, 1.075f, 1e-5f);
    EXPECT_NEAR(bottom.y, -0.5f, 1e-5f);
    EXPECT_NEAR(glm::length(glm::vec2(lidTop.x, lidTop.z)), 0.0f, 1e-6f);
    EXPECT_NEAR(apply(m, {3.434f, 0, 0}).x, 1.717f, 1e-5f);  // spout to +x, scaled 0.5
    const glm::vec3 dataUp = glm::mat3(m) * glm::vec3(0, 0, 1);
    EXPECT_NEAR(dataUp.y, 0.5f, 1e-6f);
    EXPECT_GT(glm::determinant(glm::mat3(m)), 0.0f);  // no mirror, winding kept
}

TEST(ShapesPlacement, OtherModels) {
    EXPECT_EQ(modelPlacement(SecondCube), glm::scale(glm::mat4(1), glm::vec3(0.5f)));
    for (int model : {int(Cylinder), int(Cone)}) {
        EXPECT_EQ(apply(modelPlacement(model), {0, 0, 0}), glm::vec3(0, 0, -1.5f));
        EXPECT_EQ(apply(modelPlacement(model), {0, 0, 3}), glm::vec3(0, 0, 1.5f));
    }
    for (int model : {int(Cube), int(Torus), int(Sphere)}) EXPECT_EQ(modelPlacement(model), glm::mat4(1));
}

TEST(ShapesNames, InKeyMOrder) {
    const char* expected[] = {"cube", "torus", "sphere", "teapot", "second cube", "cylinder", "cone"};
    for (int model = 0; model < ModelCount; ++model) EXPECT_STREQ(modelName(model), expected[model]);
}

}  // namespace
}  // namespace tp3
