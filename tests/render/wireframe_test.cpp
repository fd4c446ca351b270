// Wireframe with the geometry-shader Lambert (found by the soak: a frame that took seconds). On Mesa 22.3's
// llvmpipe, a pipeline with a geometry stage, polygon mode LINE and a fragment shader that reads
// gl_FrontFacing draws its lines from wrong vertices (lines across the whole frame, converging
// on one point) with wrong attributes; with the anisotropic sampler those attributes made one
// frame take seconds. The über shader reads gl_FrontFacing whatever the uniforms say, and so
// does a two-sided variant, so the geometry stage now hands the facing to the fragment stage
// (shaders/model.geom). These tests count the pixels the lines cover: the same edges must show
// whichever way Lambert's face normal is made.
#include <algorithm>
#include <vector>
#include "gpu_fixture.h"
#include "scene/state.h"

namespace tp3::test {
namespace {

const uint8_t kBackground[3] = {102, 51, 0};  // State's background, (0.4, 0.2, 0) in RGBA8

// The pixels that are not the background: where the lines are.
std::vector<bool> covered(const FrameRGBA8& f) {
    std::vector<bool> c(size_t(f.width) * f.height);
    for (size_t i = 0; i < c.size(); ++i) {
        const uint8_t* p = &f.rgba[i * 4];
        c[i] = p[0] != kBackground[0] || p[1] != kBackground[1] || p[2] != kBackground[2];
    }
    return c;
}

size_t count(const std::vector<bool>& c) { return size_t(std::count(c.begin(), c.end(), true)); }

size_t differing(const std::vector<bool>& a, const std::vector<bool>& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
    return n;
}

// A model in wireframe, turned so that front and back faces both show, lit by Lambert through
// the geometry stage (or, derivatives true, through the fragment stage's derivatives: no
// geometry stage, the path that draws right).
State wireframeLambert(int model, bool twoSide, bool derivatives = false) {
    State s;
    s.width = 320;
    s.height = 240;
    s.showAxes = false;
    s.showLightMarker = false;
    s.model = model;
    s.theta = 30;
    s.phi = 20;
    s.wireframe = true;
    s.varsUnif.typeIllumination = Lambert;
    s.LightModel.twoSide = twoSide;
    s.lambertByDerivatives = derivatives;
    return s;
}

class Wireframe : public GpuTest {};

// Über and specialized, one-sided and two-sided: the edges are the same as without the geometry
// stage. Before the fix the über frames and the two-sided ones differed by hundreds of pixels
// on every model (1065 on the default cube at 320x240).
TEST_F(Wireframe, GeometryStageDrawsTheSameEdges) {
    for (int model = 0; model < ModelCount; ++model) {
        const std::vector<bool> expected = covered(renderFrame(gpu8(), wireframeLambert(model, false, true)));
        ASSERT_GT(count(expected), 500u) << "model " << model << ": the edges show";
        for (bool twoSide : {false, true})
            for (Headless* h : {&gpu8(), &gpu8Uber()}) {
                const std::vector<bool> c = covered(renderFrame(*h, wireframeLambert(model, twoSide)));
                EXPECT_EQ(differing(c, expected), 0u)
                    << "model " << model << (twoSide ? ", two-sided" : ", one-sided")
                    << (h == &gpu8Uber() ? ", uber" : ", specialized");
            }
    }
}

// The soak's slow frame (seed 1, frame 1,270): the sphere in wireframe, Lambert, the sliding
// checkerboard, anisotropic filtering. Über drew lines across the frame and took 2-3 s for it
// (specialized: 0.08 s); now both draw the same frame.
TEST_F(Wireframe, SoakStateDrawsTheSameFrameInUber) {
    State s = wireframeLambert(Sphere, false);
    s.width = 366;
    s.height = 196;
    s.theta = 2.8f;
    s.phi = -14.333333f;
    s.varsUnif.texnumero = TextureCheckerboard;
    s.varsUnif.afficheTexelNoir = BlackTexelHalf;
    s.varsUnif.utiliseBlinn = true;
    s.varsUnif.utiliseDirect = true;
    s.textureSliding = true;
    s.frame = 1269;
    const FrameRGBA8 specialized = renderFrame(gpu8(), s), uber = renderFrame(gpu8Uber(), s);
    EXPECT_EQ(differing(covered(uber), covered(specialized)), 0u);
    EXPECT_TRUE(uber.rgba == specialized.rgba) << "the über frame is the specialized one";
}

}  // namespace
}  // namespace tp3::test
