// The accuracy lens's exact surface (shaders/exact.frag, float, on the GPU) against the CPU's
// double-precision exact image (castExact + shadeExact): every model with an exact shape, both
// projections, Phong and Blinn, OpenGL and Direct3D spots, grazing views, a near plane through
// the shape and the eye inside it. Coverage must agree off the silhouette; colours within 1/255
// off the silhouette and off the reference's own discontinuities (see kJump).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include "compare.h"
#include "gpu_fixture.h"
#include "reference/exact.h"
#include "scene/shapes.h"

namespace tp3::test {
namespace {

constexpr int kWidth = 128, kHeight = 96;
// A pixel more than 1/255 off is excused only where the reference itself jumps by more than
// this to a neighbour: on a discontinuity of the image (the OpenGL spot's hard edge, a cube's
// edge, where a ray grazing the torus's near side reaches its far side) one sample decides the
// side, in float as in double, as on the silhouette. The test keeps them very few.
constexpr int kJump = 24;

enum View { Plain, Perspective, Grazing, NearPlaneCuts, EyeInside, ViewCount };
const char* const kViewNames[] = {"plain", "perspective", "grazing", "near_plane_cuts", "eye_inside"};

State viewState(int model, int view, bool blinn, bool direct) {
    State s = comparisonState(model, kWidth, kHeight);
    s.theta = 25;
    s.phi = 15;
    s.LightSource.spotCutoff = 40;
    s.LightSource.spotExponent = 2;
    s.FrontMaterial.shininess = 20;
    s.varsUnif.utiliseBlinn = blinn;
    s.varsUnif.utiliseDirect = direct;
    s.varsUnif.typeIllumination = Lambert;  // plays no part in the exact image
    // Alpha tells coverage apart: the background's 0, the surface's 1.
    s.background = {0.4f, 0.2f, 0.0f, 0.0f};
    s.FrontMaterial.diffuse.a = 1.0f;
    switch (view) {
        case Perspective: s.perspective = true; break;
        case Grazing:  // nearly edge-on: the torus's inner contour, the cylinder's rim, the cube's faces at a slant
            s.phi = 84;
            s.theta = 5;
            break;
        case NearPlaneCuts:  // the near plane at z = 3 world, its window wider than the cut
            s.perspective = true;
            s.fovy = 90.0f;
            s.cameraDistance = 8.0f;
            s.nearPlane = 5.0f;
            break;
        case EyeInside:  // at z = 1.5 world: inside the sphere, the cube, the cylinder; in the torus's hole
            s.perspective = true;
            s.theta = 0;
            s.phi = 0;
            s.cameraDistance = 1.5f;
            s.nearPlane = 0.05f;
            s.fovy = 90.0f;
            s.LightSource.position = {0.5f, 0.3f, 1.0f, 1.0f};
            s.LightSource.spotCutoff = 180.0f;
            break;
        default: break;
    }
    s.lens = LensExact;
    return s;
}

int to8(double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

using Params = std::tuple<int, int, bool>;  // model, view, Blinn and Direct3D (else Phong and OpenGL)

class ExactSurface : public GpuTest, public ::testing::WithParamInterface<Params> {};

TEST_P(ExactSurface, MatchesTheDoublePrecisionReference) {
    auto [model, view, blinnAndDirect3D] = GetParam();
    const State s = viewState(model, view, blinnAndDirect3D, blinnAndDirect3D);
    const FrameRGBA8 gpu = renderFrame(gpu8(), s);
    const ExactGeometry g = castExact(s);
    const std::vector<glm::dvec4> colour = shadeExact(s, g);
    const std::vector<uint8_t> silhouette = exactSilhouette(g);
    ASSERT_EQ(gpu.width, kWidth);
    ASSERT_EQ(gpu.height, kHeight);

    ImageRGBA8 expected{kWidth, kHeight, std::vector<uint8_t>(size_t(kWidth) * kHeight * 4)};
    for (size_t i = 0; i < colour.size(); ++i)
        for (int k = 0; k < 4; ++k) expected.rgba[i * 4 + size_t(k)] = uint8_t(to8(k < 3 ? colour[i][k] : g.covered[i]));
    auto jumps = [&](int x, int y) {
        const uint8_t* c = &expected.rgba[(size_t(y) * kWidth + x) * 4];
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= kWidth || ny >= kHeight) continue;
                const uint8_t* n = &expected.rgba[(size_t(ny) * kWidth + nx) * 4];
                for (int k = 0; k < 3; ++k)
                    if (std::abs(int(c[k]) - int(n[k])) > kJump) return true;
            }
        return false;
    };

    size_t covered = 0, compared = 0, excused = 0, coverageMismatch = 0, colourMismatch = 0;
    int worst = 0, worstX = -1, worstY = -1;
    std::string firstMismatch;
    std::vector<bool> ignored(colour.size(), false);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const size_t i = size_t(y) * kWidth + x;
            const uint8_t* p = &gpu.rgba[i * 4];
            const bool gpuCovered = p[3] > 127;
            covered += g.covered[i];
            if (silhouette[i]) {
                ignored[i] = true;
                continue;
            }
            if (gpuCovered != bool(g.covered[i])) {
                if (firstMismatch.empty())
                    firstMismatch = " (first at " + std::to_string(x) + "," + std::to_string(y) + ")";
                ++coverageMismatch;
                continue;
            }
            if (!g.covered[i]) continue;
            ++compared;
            int d = 0;
            for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(p[k]) - int(expected.rgba[i * 4 + size_t(k)])));
            if (d > 1 && jumps(x, y)) {
                ignored[i] = true;
                ++excused;
                continue;
            }
            if (d > 1) ++colourMismatch;
            if (d > worst) worst = d, worstX = x, worstY = y;
        }
    const std::string where = "worst " + std::to_string(worst) + "/255 at (" + std::to_string(worstX) + "," +
                              std::to_string(worstY) + "), " + std::to_string(compared) + " compared, " +
                              std::to_string(excused) + " excused at discontinuities";
    std::printf("[exact] %s: %s\n", ::testing::UnitTest::GetInstance()->current_test_info()->name(), where.c_str());
    const bool ok = coverageMismatch == 0 && colourMismatch == 0;
    EXPECT_TRUE(ok) << coverageMismatch << " pixels covered by one image only off the silhouette" << firstMismatch
                    << ", " << colourMismatch << " pixels more than 1/255 apart; " << where << "\n"
                    << (ok ? "" : saveFailedComparison(expected, toImage(gpu), "exact", &ignored));
    EXPECT_LE(excused, 3u) << "discontinuities must stay few";
    // The eye inside the cube sees nothing (a cube from inside shows nothing, as in castExact):
    // then the check is that the GPU draws nothing either.
    if (!(model == Cube || model == SecondCube) || view != EyeInside) {
        EXPECT_GT(compared, covered / 2) << "most of the surface must be compared";
        EXPECT_GT(compared, 200u) << "the shape must fill a good part of the frame";
    } else {
        EXPECT_EQ(covered, 0u) << "castExact shows a cube from inside";
    }
}

std::string paramName(const ::testing::TestParamInfo<Params>& info) {
    auto [model, view, blinnAndDirect3D] = info.param;
    std::string name = std::string(modelName(model)) + "_" + kViewNames[view] +
                       (blinnAndDirect3D ? "_Blinn_Direct3D" : "_Phong_OpenGL");
    for (char& ch : name)
        if (ch == ' ') ch = '_';
    return name;
}

// Phong with the OpenGL spot and Blinn with the Direct3D one on every view of every shape: each
// model appears on each view with each, without the full product.
INSTANTIATE_TEST_SUITE_P(EveryShape, ExactSurface,
                         ::testing::Combine(::testing::Values(int(Cube), int(Torus), int(Sphere), int(SecondCube),
                                                              int(Cylinder), int(Cone)),
                                            ::testing::Range(0, int(ViewCount)), ::testing::Bool()),
                         paramName);

}  // namespace
}  // namespace tp3::test
