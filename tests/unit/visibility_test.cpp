// What the renderer assumes before drawing: which meshes are closed, where their bounds lie,
// when their back faces cannot show, and that every model-view is a similarity (the vertex
// shader's normal matrix relies on it).
#include <limits>
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include "render/visibility.h"
#include "scene/camera.h"
#include "scene/mesh_bounds.h"
#include "scene/shapes.h"

namespace tp3 {
namespace {

TEST(MeshBounds, ClosedModelsAreTheWatertightOnes) {
    for (int model = 0; model < ModelCount; ++model)
        for (int texture : {TextureNone, TextureDice, TextureCheckerboard})
            for (int tessellation : {0, 5, 64}) {
                const MeshBounds b = boundsOf(makeModelMesh(model, tessellation, texture));
                // The teapot's spout and lid are open (Newell's patches); every other model
                // encloses a volume.
                EXPECT_EQ(b.closed, model != Teapot) << modelName(model) << " tessellation " << tessellation;
            }
}

// modelIsConvex, which picks the transparent texels' two blended passes, said of the meshes
// themselves, at every tessellation the keys reach.
TEST(MeshBounds, ConvexModelsAreTheOnesSaidConvex) {
    for (int model = 0; model < ModelCount; ++model)
        for (int tessellation : {0, 8, 16, 64, 256}) {
            if (model == Teapot && tessellation > 16) continue;  // open anyway, and large
            EXPECT_EQ(isConvex(makeModelMesh(model, tessellation)), modelIsConvex(model))
                << modelName(model) << " tessellation " << tessellation;
        }
}

TEST(MeshBounds, ADentOrASecondPieceIsNotConvex) {
    Mesh cube = makeCube(1.0f);
    ASSERT_TRUE(isConvex(cube));
    // Two cubes apart: each convex, together not.
    Mesh two = cube;
    const uint32_t offset = uint32_t(two.vertices.size());
    for (Vertex v : cube.vertices) {
        v.position.x += 5.0f;
        two.vertices.push_back(v);
    }
    for (uint32_t i : cube.indices) two.indices.push_back(i + offset);
    ASSERT_TRUE(boundsOf(two).closed);
    EXPECT_FALSE(isConvex(two));
    // The torus is closed but folds inwards round its hole.
    EXPECT_TRUE(boundsOf(makeTorus(0.4f, 0.8f, 16, 16)).closed);
    EXPECT_FALSE(isConvex(makeTorus(0.4f, 0.8f, 16, 16)));
    // A cube wound inside out folds inwards at every edge.
    Mesh inside = cube;
    for (size_t t = 0; t < inside.indices.size(); t += 3) std::swap(inside.indices[t + 1], inside.indices[t + 2]);
    EXPECT_FALSE(isConvex(inside));
}

TEST(MeshBounds, OpenOrInconsistentMeshesAreNotClosed) {
    Mesh cube = makeCube(1.0f);
    ASSERT_TRUE(boundsOf(cube).closed);
    Mesh open = cube;
    open.indices.resize(open.indices.size() - 3);  // one triangle missing: a hole
    EXPECT_FALSE(boundsOf(open).closed);
    Mesh flipped = cube;
    std::swap(flipped.indices[1], flipped.indices[2]);  // one triangle wound the other way
    EXPECT_FALSE(boundsOf(flipped).closed);
    Mesh doubled = cube;
    doubled.indices.insert(doubled.indices.end(), cube.indices.begin(), cube.indices.begin() + 3);
    EXPECT_FALSE(boundsOf(doubled).closed);
    EXPECT_FALSE(boundsOf(Mesh{}).closed);
}

TEST(MeshBounds, SphereEnclosesEveryVertex) {
    for (int model = 0; model < ModelCount; ++model) {
        const Mesh mesh = makeModelMesh(model, 0);
        const MeshBounds b = boundsOf(mesh);
        for (const Vertex& v : mesh.vertices) ASSERT_LE(glm::length(v.position - b.centre), b.radius);
    }
}

glm::mat4 modelViewOf(const State& s) {
    const FrameMatrices m = computeMatrices(s);
    return m.view * m.model;
}

TEST(Visibility, BackFacesHiddenOnlyFromOutsideAClosedMesh) {
    State s;  // the course's view: the cube 25 units in front of the eye
    const MeshBounds cube = boundsOf(makeModelMesh(Cube, 0));
    EXPECT_TRUE(viewOf(cube, modelViewOf(s), s.nearPlane).backFacesHidden);
    EXPECT_FALSE(viewOf(boundsOf(makeModelMesh(Teapot, 0)), modelViewOf(s), s.nearPlane).backFacesHidden);
    State cut = s;
    cut.nearPlane = 26.0f;  // the near plane through the cube: its inside shows
    EXPECT_FALSE(viewOf(cube, modelViewOf(cut), cut.nearPlane).backFacesHidden);
    State inside = s;
    inside.cameraDistance = 2.0f;  // the eye inside the cube
    EXPECT_FALSE(viewOf(cube, modelViewOf(inside), inside.nearPlane).backFacesHidden);
    // A mirror (negative determinant) turns front faces into back faces.
    const glm::mat4 mirror = glm::scale(modelViewOf(s), glm::vec3(-1, 1, 1));
    EXPECT_FALSE(viewOf(cube, mirror, s.nearPlane).backFacesHidden);
}

TEST(Visibility, EyeExtentBoundsEveryPoint) {
    State s;
    s.model = Torus;
    s.theta = 33;
    s.phi = -20;
    const Mesh mesh = makeModelMesh(s.model, 0);
    const glm::mat4 mv = modelViewOf(s);
    const ViewOfBounds v = viewOf(boundsOf(mesh), mv, s.nearPlane);
    for (const Vertex& vert : mesh.vertices) {
        const glm::vec3 p = glm::abs(glm::vec3(mv * glm::vec4(vert.position, 1.0f)));
        ASSERT_LE(std::max({p.x, p.y, p.z}), v.eyeExtent);
    }
    State huge = s;
    huge.modelScale = 3e38f;  // beyond float once transformed: the bound saturates, never inf
    EXPECT_TRUE(std::isfinite(viewOf(boundsOf(mesh), modelViewOf(huge), huge.nearPlane).eyeExtent));
}

// The resolve of the transparency lists runs only within screenRectOf: every vertex the frame
// draws (beyond the near plane) falls inside it, with the renderer's negative-height viewport;
// and it is smaller than the target where the model is, so that the bound does some work.
TEST(Visibility, ScreenRectHoldsEveryDrawnVertex) {
    const VkExtent2D extent{900, 600};
    int smaller = 0, cases = 0;
    for (int model = 0; model < ModelCount; ++model)
        for (bool perspective : {false, true})
            for (float theta : {0.0f, 47.0f, 300.0f})
                for (float distance : {25.0f, 8.0f, 2.0f}) {
                    State s;
                    s.model = model;
                    s.perspective = perspective;
                    s.theta = theta;
                    s.phi = 13.0f;
                    s.cameraDistance = distance;
                    s.width = int(extent.width);
                    s.height = int(extent.height);
                    const Mesh mesh = makeModelMesh(model, 0);
                    const FrameMatrices m = computeMatrices(s);
                    const glm::mat4 mv = m.view * m.model;
                    const VkRect2D r = screenRectOf(boundsOf(mesh), mv, m.projection, s.nearPlane, extent);
                    ASSERT_LE(r.offset.x + r.extent.width, extent.width);
                    ASSERT_LE(r.offset.y + r.extent.height, extent.height);
                    for (const Vertex& v : mesh.vertices) {
                        const glm::vec4 eye = mv * glm::vec4(v.position, 1.0f);
                        if (eye.z > -s.nearPlane) continue;  // clipped: not drawn
                        const glm::vec4 clip = m.projection * eye;
                        const float x = (clip.x / clip.w + 1.0f) * 0.5f * float(extent.width);
                        const float y = (1.0f - clip.y / clip.w) * 0.5f * float(extent.height);
                        if (x < 0 || y < 0 || x > float(extent.width) || y > float(extent.height)) continue;
                        ASSERT_GE(x, float(r.offset.x)) << modelName(model) << " distance " << distance;
                        ASSERT_LE(x, float(r.offset.x + r.extent.width)) << modelName(model);
                        ASSERT_GE(y, float(r.offset.y)) << modelName(model);
                        ASSERT_LE(y, float(r.offset.y + r.extent.height)) << modelName(model);
                    }
                    ++cases;
                    smaller += uint64_t(r.extent.width) * r.extent.height < uint64_t(extent.width) * extent.height;
                }
    // From 25 units (the course's view) every model leaves most of the target out.
    EXPECT_GE(smaller, 2 * ModelCount * 3) << "of " << cases;
    State s;
    const FrameMatrices m = computeMatrices(s);
    const VkRect2D r = screenRectOf(boundsOf(makeModelMesh(Cube, 0)), m.view * m.model, m.projection, s.nearPlane,
                                    {900, 600});
    EXPECT_LT(uint64_t(r.extent.width) * r.extent.height, 900u * 600u / 2) << "the default cube's rectangle";
    // Not finite: the whole target.
    const glm::mat4 broken(std::numeric_limits<float>::quiet_NaN());
    const VkRect2D all = screenRectOf(boundsOf(makeModelMesh(Cube, 0)), broken, m.projection, s.nearPlane, {900, 600});
    EXPECT_EQ(all.extent.width, 900u);
    EXPECT_EQ(all.extent.height, 600u);
}

// model.vert takes mat3(matrVisuModel) for the normal matrix: right only for a rotation times
// a uniform scale (then the inverse-transpose is the same matrix up to a positive factor).
TEST(Visibility, EveryModelViewIsASimilarity) {
    for (int model = 0; model < ModelCount; ++model)
        for (float theta : {0.0f, 47.0f, 300.0f})
            for (float phi : {-90.0f, 13.0f, 90.0f}) {
                State s;
                s.model = model;
                s.theta = theta;
                s.phi = phi;
                s.modelScale = 2.5f;
                const glm::mat3 m(modelViewOf(s));
                const float scale = glm::length(m[0]);
                for (int i = 0; i < 3; ++i) {
                    EXPECT_NEAR(glm::length(m[i]), scale, 1e-5f * scale) << modelName(model);
                    for (int j = i + 1; j < 3; ++j) EXPECT_NEAR(glm::dot(m[i], m[j]), 0.0f, 1e-5f * scale * scale);
                }
                EXPECT_GT(glm::determinant(m), 0.0f);
            }
}

}  // namespace
}  // namespace tp3
