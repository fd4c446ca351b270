// The course's keys through tp3-dump's path (controls table -> State -> renderer): each one
// visibly does what the course says.
#include <algorithm>
#include "compare.h"
#include "controls/controls.h"
#include "gpu_fixture.h"
#include "scene/shapes.h"

namespace tp3::test {
namespace {

const Rgb kBackground{0.4, 0.2, 0.0};

size_t differingPixels(const FrameRGBA8& a, const FrameRGBA8& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4)
        n += a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2];
    return n;
}

class Keys : public GpuTest {
protected:
    static const FrameRGBA8& defaultFrame() {
        static FrameRGBA8 f = renderFrame(gpu8(), State{});
        return f;
    }
};

// Every key that changes the picture changes it (q, ESC and v are the front end's business).
TEST_F(Keys, EachChangesTheFrame) {
    for (const char* keys : {"x", "p", "i i", "r", "s", "a", "z", "d d d", "e", "j j j j j j",
                             "u", "m", "g", "n", "LEFT", "RIGHT", "UP", "DOWN", "LMB:30,-10",
                             "MMB:10,5", "RMB:-20,10", "WHEEL:3"}) {
        FrameRGBA8 f = renderFrame(gpu8(), withKeys(State{}, keys));
        EXPECT_GT(differingPixels(f, defaultFrame()), 50u) << "keys '" << keys << "'";
    }
}

// On the cube's flat faces Lambert equals Phong; on the sphere it shows its facets.
TEST_F(Keys, IChangesTheSphere) {
    State sphere = withKeys(State{}, "m m");
    FrameRGBA8 phong = renderFrame(gpu8(), sphere);
    EXPECT_GT(differingPixels(renderFrame(gpu8(), withKeys(sphere, "i")), phong), 1000u);
    EXPECT_EQ(differingPixels(renderFrame(gpu8(), withKeys(sphere, "i i i")), phong), 0u);
}

TEST_F(Keys, ZeroResetsCameraAndLight) {
    FrameRGBA8 f = renderFrame(gpu8(), withKeys(State{}, "LMB:60,30 RMB:20,20 MMB:5,5 a a 0"));
    EXPECT_EQ(differingPixels(f, defaultFrame()), 0u);
}

TEST_F(Keys, XHidesTheAxes) {
    // The y axis runs up from the centre past the cube's top edge (row 112).
    EXPECT_FALSE(near(pixel(defaultFrame(), 449, 60), kBackground, 0.05));
    FrameRGBA8 f = renderFrame(gpu8(), withKeys(State{}, "x"));
    for (int y = 10; y < 110; y += 10) EXPECT_TRUE(near(pixel(f, 449, y), kBackground, 1.0 / 255));
}

TEST_F(Keys, GShowsTheWireframe) {
    FrameRGBA8 f = renderFrame(gpu8(), withKeys(State{}, "x g"));
    int background = 0, total = 0;
    for (int y = 130; y < 470; y += 2)
        for (int x = 280; x < 620; x += 2, ++total) background += near(pixel(f, x, y), kBackground, 1.0 / 255);
    EXPECT_GT(background, total * 9 / 10) << "a wireframe cube is mostly see-through";
    EXPECT_LT(background, total) << "but its edges are drawn";
}

// Normals as colour (n): 0.5 + 0.5 N, checked against the oracle for each model of lighting.
TEST_F(Keys, NShowsNormalsAsColour) {
    for (int illumination : {Lambert, Gouraud, Phong}) {
        State s = comparisonState(Sphere);
        s.theta = 25;
        s.varsUnif.typeIllumination = illumination;
        s = withKeys(s, "n");
        ASSERT_TRUE(s.varsUnif.afficheNormales);
        FrameRGBA8 f = renderFrame(gpu8(), s);
        Comparison c = compareToOracle(f, renderOracle(s, makeModelMesh(Sphere, 0, 0)));
        EXPECT_TRUE(oracleMatch(c, "illumination " + std::to_string(illumination)))
            << "illumination " << illumination;
        Rgb centre = pixel(f, 300, 200);  // the sphere faces the camera there: N = (0,0,1)
        EXPECT_TRUE(near(centre, {0.5, 0.5, 1.0}, 0.06)) << centre.r << " " << centre.g << " " << centre.b;
    }
}

TEST_F(Keys, MCyclesTheSevenModels) {
    State s;
    std::vector<FrameRGBA8> frames;
    for (int i = 0; i < 7; ++i) {
        EXPECT_EQ(s.model, i);
        frames.push_back(renderFrame(gpu8(), s));
        s = withKeys(s, "m");
    }
    EXPECT_EQ(s.model, 0) << "m wraps after the cone";
    for (int i = 1; i < 7; ++i) EXPECT_GT(differingPixels(frames[i], frames[i - 1]), 1000u) << i;
}

TEST_F(Keys, SpaceAnimatesOverFrames) {
    State s = withKeys(State{}, "SPACE");
    State later = s;
    for (int i = 0; i < 30; ++i) later = advanceAnimation(later);
    EXPECT_NEAR(later.theta, 9.0f, 1e-3);
    EXPECT_NEAR(later.phi, 15.0f, 1e-3);
    EXPECT_GT(differingPixels(renderFrame(gpu8(), later), renderFrame(gpu8(), s)), 1000u);
}

}  // namespace
}  // namespace tp3::test
