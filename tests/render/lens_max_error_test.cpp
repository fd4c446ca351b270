// Where the lens's largest error comes from, at the default torus (docs/lens.md): its numbers
// are those of the covered pixels off the exact silhouette, as counted again here from the
// frame and the exact image; the silhouette's large errors are where only one of the two covers
// (left out), those of its ring where both cover are small; and the maximum left is on the OpenGL spot's hard edge, where the frame's flat triangles and the true
// surface put the cone's boundary a pixel apart (the Direct3D spot, smooth, has no such edge).
#include <cstdlib>
#include "controls/controls.h"
#include "gpu_fixture.h"

namespace tp3::test {
namespace {

struct Counted {
    uint64_t pixels = 0;
    int max = 0, maxX = -1, maxY = -1;
    int ringMax = 0;       // on the exact silhouette, frame and exact both covering
    int uncoveredMax = 0;  // covered by one of the two only
    int exactJumpAtMax = 0;  // the exact image's largest step from the maximum to a neighbour
};

// As lens.frag counts: both images covering, no neighbour's exact coverage different.
Counted count(const FrameRGBA8& frame, const FrameRGBA8& exact, const State& s) {
    const int w = frame.width, h = frame.height;
    auto at = [&](const FrameRGBA8& f, int x, int y, int c) { return int(f.rgba[(size_t(y) * w + x) * 4 + c]); };
    auto covered = [&](int x, int y) { return at(exact, x, y, 3) > 127; };  // the background's alpha is 0
    const int bg[3] = {int(std::lround(s.background.r * 255)), int(std::lround(s.background.g * 255)),
                       int(std::lround(s.background.b * 255))};
    Counted c;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool drawn = false, ring = false;
            int worst = 0;
            for (int k = 0; k < 3; ++k) {
                drawn = drawn || at(frame, x, y, k) != bg[k];
                worst = std::max(worst, std::abs(at(frame, x, y, k) - at(exact, x, y, k)));
            }
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (x + dx >= 0 && y + dy >= 0 && x + dx < w && y + dy < h)
                        ring = ring || covered(x + dx, y + dy) != covered(x, y);
            if (drawn != covered(x, y)) c.uncoveredMax = std::max(c.uncoveredMax, worst);
            if (!drawn || !covered(x, y)) continue;
            if (ring) {
                c.ringMax = std::max(c.ringMax, worst);
                continue;
            }
            ++c.pixels;
            if (worst > c.max) c.max = worst, c.maxX = x, c.maxY = y;
        }
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            for (int k = 0; k < 3; ++k)
                c.exactJumpAtMax = std::max(c.exactJumpAtMax, std::abs(at(exact, c.maxX + dx, c.maxY + dy, k) -
                                                                       at(exact, c.maxX, c.maxY, k)));
    return c;
}

class LensMaxError : public GpuTest {};

TEST_F(LensMaxError, IsOnTheSpotEdgeNotOnTheSilhouette) {
    for (bool direct : {false, true}) {
        State s = withKeys(State{}, direct ? "m s" : "m");  // the default torus, OpenGL or Direct3D spot
        s.width = 300;
        s.height = 200;
        s.background.a = 0.0f;  // coverage in the exact image's alpha
        s.showAxes = s.showLightMarker = false;  // the lens's frame has neither
        const FrameRGBA8 frame = renderFrame(gpu8(), s);
        State lens = s;
        lens.lens = LensExact;
        const FrameRGBA8 exact = renderFrame(gpu8(), lens);
        const std::optional<LensStats> stats = lensStats(gpu8().renderer, 0);
        ASSERT_TRUE(stats);
        const Counted c = count(frame, exact, s);
        const char* spot = direct ? "Direct3D" : "OpenGL";
        EXPECT_EQ(stats->pixels, c.pixels) << spot;
        EXPECT_EQ(stats->maxError, c.max) << spot << ": the lens's maximum is not the covered pixels' off the ring";
        // The silhouette's errors are where one image covers and the other does not (left out as
        // uncovered); on its ring, where both cover, they are small.
        EXPECT_GT(c.uncoveredMax, 64) << spot;
        EXPECT_LT(c.ringMax, 32) << spot;
        if (direct) {
            EXPECT_LT(stats->maxError, 64) << "with no hard spot edge the maximum is the tessellation's";
        } else {
            EXPECT_GT(stats->maxError, 128);
            EXPECT_GT(c.exactJumpAtMax, 100) << "the maximum (" << c.maxX << ", " << c.maxY
                                             << ") is not on a jump of the exact image (the spot's edge)";
        }
    }
}

}  // namespace
}  // namespace tp3::test
