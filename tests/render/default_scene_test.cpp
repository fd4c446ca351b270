// The default frame of the course program (REFERENCE.md "What the default frame looks like").
#include <cmath>
#include "gpu_fixture.h"
#include "gpu/context.h"

namespace tp3::test {
namespace {

const Rgb kBackground{0.4, 0.2, 0.0};

class DefaultScene : public GpuTest {
protected:
    static const FrameRGBA8& frame() {
        static FrameRGBA8 f = renderFrame(gpu8(), State{});
        return f;
    }
};

TEST_F(DefaultScene, RendersOnLavapipe) {
    EXPECT_NE(std::string(gpu8().ctx.properties.deviceName).find("llvmpipe"), std::string::npos)
        << "the tests must run on lavapipe; got " << gpu8().ctx.properties.deviceName;
    EXPECT_EQ(frame().width, 900);
    EXPECT_EQ(frame().height, 600);
}

TEST_F(DefaultScene, CornersCarryTheBackground) {
    const FrameRGBA8& f = frame();
    for (auto [x, y] : {std::pair{0, 0}, {899, 0}, {0, 599}, {899, 599}}) {
        Rgb p = pixel(f, x, y);
        EXPECT_TRUE(near(p, kBackground, 1.0 / 255)) << x << "," << y << ": " << p.r << " " << p.g << " " << p.b;
    }
}

// The cube (half-size 5 in an orthographic view 16 units tall) is about 375 px square, centred.
TEST_F(DefaultScene, CubeCoversTheCentre) {
    const FrameRGBA8& f = frame();
    int covered = 0, total = 0;
    for (int y = 120; y < 480; y += 3)
        for (int x = 270; x < 630; x += 3, ++total)
            covered += !near(pixel(f, x, y), kBackground, 1.0 / 255);
    EXPECT_EQ(covered, total);
    // Just outside the cube's left and right edges (clear of the axes): background.
    for (int y = 120; y < 480; y += 7) {
        EXPECT_TRUE(near(pixel(f, 250, y), kBackground, 1.0 / 255)) << "row " << y;
        EXPECT_TRUE(near(pixel(f, 650, y), kBackground, 1.0 / 255)) << "row " << y;
    }
}

// The OpenGL-style spot of 15 degrees lights an ellipse left of and a little below the centre
// of the front face; outside it even the ambient term is off, so the face is black.
TEST_F(DefaultScene, SpotLightsLeftCentreOfFrontFace) {
    const FrameRGBA8& f = frame();
    double sx = 0, sy = 0;
    int lit = 0, black = 0, other = 0;
    for (int y = 120; y < 480; ++y)
        for (int x = 270; x < 630; ++x) {
            Rgb p = pixel(f, x, y);
            const bool magenta = p.r > 0.3 && p.b > 0.3 && p.g < 0.5 * p.r;
            if (magenta) {
                ++lit;
                sx += x;
                sy += y;
            } else if (p.r < 2.0 / 255 && p.g < 2.0 / 255 && p.b < 2.0 / 255) {
                ++black;
            } else {
                ++other;  // the light marker, its line, the axes
            }
        }
    ASSERT_GT(lit, 20000);
    EXPECT_GT(black, 40000);
    EXPECT_LT(other, 4000);
    sx /= lit;
    sy /= lit;
    EXPECT_LT(sx, 440.0) << "the ellipse is left of the centre";
    EXPECT_GT(sx, 330.0);
    EXPECT_GT(sy, 305.0) << "the ellipse is a little below the centre (rows grow downward)";
    EXPECT_LT(sy, 400.0);
}

TEST_F(DefaultScene, LightMarkerRightOfCentre) {
    // The light at world (4,1,15) projects to x = 450 + 4*37.5, y = 300 - 1*37.5.
    Rgb p = pixel(frame(), 600, 262);
    EXPECT_GT(p.r, 0.9);
    EXPECT_GT(p.g, 0.9);
    EXPECT_GT(p.b, 0.4);
}

TEST_F(DefaultScene, FloatTargetIsFiniteAndInRange) {
    FrameRGBA32F f = renderFrameFloat(gpu32f(), State{});
    size_t bad = 0;
    for (float v : f.rgba) bad += !(std::isfinite(v) && v >= 0.0f && v <= 1.0f);
    EXPECT_EQ(bad, 0u);
}

}  // namespace
}  // namespace tp3::test
