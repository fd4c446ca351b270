// Statement part 3 (E8-E12): the die and the checkerboard, lit, with black texels black,
// half-coloured or transparent; checked against the oracle and by reading the image.
#include <algorithm>
#include <array>
#include <cmath>
#include "compare.h"
#include "controls/controls.h"
#include "gpu/driver_quirks.h"
#include "gpu_fixture.h"
#include "io/texture_io.h"
#include "scene/shapes.h"

namespace tp3::test {
namespace {

// A white die lit by a point light (no cone), so whole faces show.
State dieScene(float theta, float phi) {
    State s = comparisonState(Cube, 900, 600);
    s.varsUnif.texnumero = TextureDice;
    s.FrontMaterial.diffuse = {1, 1, 1, 1};
    s.LightSource.spotCutoff = 180;
    s.LightSource.position = {2, 3, 15, 1};
    s.theta = theta;
    s.phi = phi;
    return s;
}

double luminance(const FrameRGBA8& f, int x, int y) {
    const uint8_t* p = &f.rgba[(size_t(y) * f.width + x) * 4];
    return (p[0] + p[1] + p[2]) / (3.0 * 255.0);
}

struct Blob {
    int pixels = 0;
    double x = 0, y = 0;  // centroid
};

// Dark connected regions (the pips) inside the face-on cube's square.
std::vector<Blob> darkBlobs(const FrameRGBA8& f, int x0, int y0, int x1, int y1) {
    std::vector<int> label(size_t(f.width) * f.height, 0);
    std::vector<Blob> blobs;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            if (label[size_t(y) * f.width + x] || luminance(f, x, y) > 0.1) continue;
            Blob b;
            std::vector<std::pair<int, int>> stack{{x, y}};
            label[size_t(y) * f.width + x] = 1;
            while (!stack.empty()) {
                auto [cx, cy] = stack.back();
                stack.pop_back();
                ++b.pixels;
                b.x += cx;
                b.y += cy;
                for (auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                    const int nx = cx + dx, ny = cy + dy;
                    if (nx < x0 || ny < y0 || nx >= x1 || ny >= y1) continue;
                    int& l = label[size_t(ny) * f.width + nx];
                    if (l || luminance(f, nx, ny) > 0.1) continue;
                    l = 1;
                    stack.push_back({nx, ny});
                }
            }
            b.x /= b.pixels;
            b.y /= b.pixels;
            if (b.pixels > 100) blobs.push_back(b);
        }
    return blobs;
}

struct Orientation {
    float theta, phi;
    int face;  // the die face that comes to the front
};
// theta turns +z toward +x (so -x comes to the front at 90); phi turns the top away.
const std::array<Orientation, 6> kOrientations{{{0, 0, 1}, {90, 0, 2}, {180, 0, 6},
                                               {270, 0, 5}, {0, 90, 3}, {0, -90, 4}}};

class Die : public GpuTest {};

TEST_F(Die, E10_EachOrientationShowsItsFaceUpright) {
    std::array<int, 7> countOfFace{};
    for (const Orientation& o : kOrientations) {
        const State s = dieScene(o.theta, o.phi);
        FrameRGBA8 f = renderFrame(gpu8(), s);
        const Comparison c = compareToOracle(f, oracleOf(s));
        EXPECT_TRUE(oracleMatch(c, "face " + std::to_string(o.face))) << "face " << o.face;
        // The front face covers x 263..637, y 113..487; keep off its border line.
        std::vector<Blob> pips = darkBlobs(f, 275, 125, 625, 475);
        EXPECT_EQ(int(pips.size()), o.face) << "theta " << o.theta << " phi " << o.phi;
        countOfFace[size_t(o.face)] = int(pips.size());
        if (o.face == 2 || o.face == 3) {
            // Upright: the diagonal runs from the top-left to the bottom-right, as on the atlas.
            auto [first, last] = std::minmax_element(pips.begin(), pips.end(),
                                                     [](const Blob& a, const Blob& b) { return a.x < b.x; });
            EXPECT_LT(first->y, last->y) << "face " << o.face << " is not upright";
        }
        if (o.face == 6) {
            // Two columns of three: three distinct rows, two distinct columns.
            std::vector<double> xs;
            for (const Blob& b : pips) xs.push_back(b.x);
            std::sort(xs.begin(), xs.end());
            EXPECT_LT(xs[2] - xs[0], 5.0);
            EXPECT_GT(xs[3] - xs[2], 100.0) << "face 6 shows rows instead of columns";
        }
    }
    EXPECT_EQ(countOfFace[1] + countOfFace[6], 7);
    EXPECT_EQ(countOfFace[2] + countOfFace[5], 7);
    EXPECT_EQ(countOfFace[3] + countOfFace[4], 7);
}

// E8: the texel modulates the lit colour for every illumination and spot model.
TEST_F(Die, E8_TexturedLightingMatchesOracle) {
    for (int illumination : {Lambert, Gouraud, Phong})
        for (bool blinn : {false, true})
            for (bool direct : {false, true}) {
                State s = comparisonState(Cube, 900, 600);
                s.varsUnif.texnumero = TextureDice;
                s.varsUnif.typeIllumination = illumination;
                s.varsUnif.utiliseBlinn = blinn;
                s.varsUnif.utiliseDirect = direct;
                s.LightSource.spotCutoff = 40;
                s.FrontMaterial.shininess = 10;
                s.theta = 20;
                s.phi = -15;
                const Comparison c = compareToOracle(renderFrame(gpu8(), s), oracleOf(s));
                const std::string models =
                    std::to_string(illumination) + std::to_string(blinn) + std::to_string(direct);
                EXPECT_TRUE(oracleMatch(c, models)) << models;
            }
}

// Exercise 6 (key c): without the material colour the texel is lit white; with it, magenta.
TEST_F(Die, E8_KeyCDropsTheMaterialColour) {
    State s = comparisonState(Cube, 900, 600);
    s.varsUnif.texnumero = TextureDice;
    s.LightSource.spotCutoff = 40;
    State white = applyInput(s, "c").state;
    FrameRGBA8 a = renderFrame(gpu8(), s), b = renderFrame(gpu8(), white);
    EXPECT_TRUE(oracleMatch(compareToOracle(b, oracleOf(white))));
    Rgb coloured = pixel(a, 420, 330), plain = pixel(b, 420, 330);
    EXPECT_LT(coloured.g, 0.3 * coloured.r) << "with the material colour: magenta";
    EXPECT_GT(plain.g, 0.8 * plain.r) << "without it: the white texel, lit white";
}

// E9: t cycles none, dice, checkerboard; each shows its own texture.
TEST_F(Die, E9_KeyTCyclesTheTextures) {
    State s = dieScene(20, -15);
    s.varsUnif.texnumero = TextureNone;
    std::vector<FrameRGBA8> frames;
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(s.varsUnif.texnumero, i);
        frames.push_back(renderFrame(gpu8(), s));
        EXPECT_TRUE(oracleMatch(compareToOracle(frames.back(), oracleOf(s)), std::to_string(i))) << i;
        s = applyInput(s, "t").state;
    }
    EXPECT_EQ(s.varsUnif.texnumero, TextureNone);
    auto differing = [](const FrameRGBA8& a, const FrameRGBA8& b) {
        size_t n = 0;
        for (size_t i = 0; i < a.rgba.size(); ++i) n += a.rgba[i] != b.rgba[i];
        return n;
    };
    EXPECT_GT(differing(frames[0], frames[1]), 10000u);
    EXPECT_GT(differing(frames[1], frames[2]), 10000u);
}

// A face-on cube large enough that the checkerboard is magnified (mip 0 sampled).
State checkerScene() {
    State s = comparisonState(Cube, 1200, 1200);
    s.orthoHalfHeight = 6;
    s.varsUnif.texnumero = TextureCheckerboard;
    s.FrontMaterial.diffuse = {1, 1, 1, 1};
    s.LightSource.spotCutoff = 180;
    return s;
}

// E11: 3 x 8 squares across the face, along a row and along a column.
TEST_F(Die, E11_CheckerboardRepeatsThreeTimes) {
    const State s = checkerScene();
    FrameRGBA8 f = renderFrame(gpu8(), s);
    EXPECT_TRUE(oracleMatch(compareToOracle(f, oracleOf(s))));
    // The face spans 1000 px centred: x, y in 100..1100. Count light/dark runs.
    auto runs = [&](bool horizontal, int line) {
        int count = 0;
        bool previous = false;
        for (int i = 105; i < 1095; ++i) {
            const bool dark = horizontal ? luminance(f, i, line) < 0.2 : luminance(f, line, i) < 0.2;
            if (i == 105 || dark != previous) ++count;
            previous = dark;
        }
        return count;
    };
    EXPECT_EQ(runs(true, 621), 24);
    EXPECT_EQ(runs(false, 579), 24);
}

TEST_F(Die, E11_CheckerboardOnTheTorus) {
    State s = comparisonState(Torus, 900, 600);
    s.varsUnif.texnumero = TextureCheckerboard;
    s.LightSource.spotCutoff = 60;
    s.orthoHalfHeight = 5;
    const Comparison c = compareToOracle(renderFrame(gpu8(), s), oracleOf(s));
    EXPECT_TRUE(oracleMatch(c));
}

// E12, black: black texels show black.
TEST_F(Die, E12_BlackTexelsAreBlack) {
    const State s = dieScene(0, 0);
    FrameRGBA8 f = renderFrame(gpu8(), s);
    for (const Blob& b : darkBlobs(f, 275, 125, 625, 475))
        EXPECT_LE(luminance(f, int(b.x), int(b.y)), 1.0 / 255) << "pip at " << b.x << "," << b.y;
}

// E12, half-coloured: a black texel shows half the lit colour (within 2/255).
TEST_F(Die, E12_HalfColouredIsHalfTheLitColour) {
    State s = dieScene(0, 0);
    s.FrontMaterial.diffuse = {1.0f, 0.1f, 1.0f, 1};
    State half = s, plain = s;
    half.varsUnif.afficheTexelNoir = BlackTexelHalf;
    plain.varsUnif.texnumero = TextureNone;
    FrameRGBA8 black = renderFrame(gpu8(), s), h = renderFrame(gpu8(), half), p = renderFrame(gpu8(), plain);
    EXPECT_TRUE(oracleMatch(compareToOracle(h, oracleOf(half))));
    int checked = 0;
    for (const Blob& b : darkBlobs(black, 275, 125, 625, 475))
        for (int dy = -4; dy <= 4; ++dy)
            for (int dx = -4; dx <= 4; ++dx) {  // the pip's interior, well inside its 15 px radius
                const int x = int(b.x) + dx, y = int(b.y) + dy;
                const size_t i = (size_t(y) * h.width + x) * 4;
                for (int k = 0; k < 3; ++k)
                    EXPECT_NEAR(h.rgba[i + k], p.rgba[i + k] / 2.0, 2.0) << x << "," << y;
                ++checked;
            }
    EXPECT_EQ(checked, 81);
}

// E12, transparent: the inside and the background show through, with no trace of the texel.
TEST_F(Die, E12_TransparentTexelsShowWhatIsBehind) {
    for (int texnumero : {TextureDice, TextureCheckerboard}) {
        State s = texnumero == TextureDice ? dieScene(25, -20) : checkerScene();
        if (texnumero == TextureCheckerboard) {
            // Zoomed in so even the oblique faces magnify the board (the GPU samples mip 0).
            s.theta = 25;
            s.phi = -20;
            s.orthoHalfHeight = 2.5f;
        }
        s.varsUnif.afficheTexelNoir = BlackTexelTransparent;
        FrameRGBA8 f = renderFrame(gpu8(), s);
        const Comparison c = compareToOracle(f, compositedOracleOf(s, gpu8().ctx.properties.limits));
        EXPECT_TRUE(oracleMatch(c, std::to_string(texnumero))) << texnumero;
        // Where the front texel is fully transparent, the pixel equals the layer behind it.
        OracleImage front = oracleOf(s, OracleCull::Back), back = oracleOf(s, OracleCull::Front);
        int holes = 0, throughToBackground = 0;
        for (size_t i = 0; i < front.color.size(); ++i) {
            // Holes in the front layer over a back layer that is itself opaque or a hole.
            if (!front.covered[i] || front.edge[i] || back.edge[i] || front.color[i].a > 0.0) continue;
            if (back.covered[i] && back.color[i].a > 0.0 && back.color[i].a < 1.0) continue;
            glm::dvec4 behind = back.covered[i] ? glm::mix(glm::dvec4(s.background), back.color[i], back.color[i].a)
                                                : glm::dvec4(s.background);
            for (int k = 0; k < 3; ++k)
                EXPECT_NEAR(f.rgba[i * 4 + k], behind[k] * 255.0, 3.0)
                    << "pixel " << i % s.width << "," << i / s.width << " channel " << k
                    << " back covered " << int(back.covered[i]) << " alpha " << back.color[i].a;
            ++holes;
            throughToBackground += !back.covered[i] || back.color[i].a == 0.0;
        }
        EXPECT_GT(holes, 1000) << texnumero;
        if (texnumero == TextureCheckerboard) {
            EXPECT_GT(throughToBackground, 100);
        }
    }
}

// The program filters anisotropically by default, where the driver can bound the filter's
// footprint. lavapipe offers samplerAnisotropy but its llvmpipe never clamps the footprint
// (gpu/driver_quirks.h): tests/data/uber_aniso_slow_frame.json took 7.9 s a frame with it. So
// on lavapipe the feature stays off, the start-up line says so, and the state's anisotropic
// filtering draws the trilinear frame.
TEST_F(Die, AnisotropicFilteringIsOffWhereTheDriverCannotBoundIt) {
    EXPECT_TRUE(State{}.anisotropicFiltering);
    const Context& ctx = gpu8().ctx;
    ASSERT_EQ(ctx.driverId, VK_DRIVER_ID_MESA_LLVMPIPE) << "the suite runs on lavapipe";
    VkPhysicalDeviceFeatures offered{};
    vkGetPhysicalDeviceFeatures(ctx.physical, &offered);
    EXPECT_TRUE(offered.samplerAnisotropy) << "lavapipe offers it";
    EXPECT_FALSE(ctx.features.samplerAnisotropy) << "and it is not enabled";
    EXPECT_NE(anisotropyChoice(ctx).find("off"), std::string::npos) << anisotropyChoice(ctx);
    EXPECT_NE(anisotropyChoice(ctx).find("llvmpipe"), std::string::npos) << anisotropyChoice(ctx);
    EXPECT_FALSE(boundsAnisotropy(VK_DRIVER_ID_MESA_LLVMPIPE));
    EXPECT_TRUE(boundsAnisotropy(VK_DRIVER_ID_MESA_RADV)) << "on elsewhere";
    EXPECT_TRUE(boundsAnisotropy(VK_DRIVER_ID_NVIDIA_PROPRIETARY));
    State plain = dieScene(30, -30), aniso = plain;
    plain.anisotropicFiltering = false;
    aniso.anisotropicFiltering = true;
    EXPECT_TRUE(renderFrame(gpu8(), plain).rgba == renderFrame(gpu8(), aniso).rgba)
        << "the anisotropic sampler filters trilinearly here";
}

// Report question 2, demonstrated: with k the board slides with the frame clock, seamlessly.
TEST_F(Die, KeyKSlidesTheCheckerboard) {
    State still = checkerScene();
    State sliding = applyInput(still, "k").state;
    ASSERT_TRUE(sliding.textureSliding);
    State later = sliding, stillLater = still;
    for (int i = 0; i < 40; ++i) {
        later = advanceAnimation(later);
        stillLater = advanceAnimation(stillLater);
    }
    FrameRGBA8 a = renderFrame(gpu8(), still), b = renderFrame(gpu8(), later);
    EXPECT_TRUE(sameFrame(a, renderFrame(gpu8(), stillLater), 0)) << "without k nothing moves";
    EXPECT_NE(a.rgba, b.rgba) << "with k the board moved";
    const Comparison c = compareToOracle(b, oracleOf(later));
    EXPECT_TRUE(oracleMatch(c));
}

TEST_F(Die, TransparentKeepsDepthForTheRestOfTheScene) {
    // The axes (drawn before the model) still show through the holes, and the light marker in
    // front of the cube still covers it.
    State s = dieScene(0, 0);
    s.showAxes = true;
    s.showLightMarker = true;
    s.varsUnif.afficheTexelNoir = BlackTexelTransparent;
    FrameRGBA8 f = renderFrame(gpu8(), s);
    Rgb marker = pixel(f, 450 + int(2 * 37.5), 300 - int(3 * 37.5));
    EXPECT_GT(marker.r, 0.9);
    EXPECT_GT(marker.g, 0.9);
    // The x axis (red) runs from the centre, inside the cube: it shows through the hole of the
    // "1" pip (radius about 33 px) because it is drawn before the model.
    auto redAxisAt = [](const FrameRGBA8& frame, int x) {  // the line covers one of these rows
        for (int y = 298; y <= 301; ++y) {
            Rgb p = pixel(frame, x, y);
            if (p.r > 0.9 && p.g < 0.1 && p.b < 0.1) return true;
        }
        return false;
    };
    for (int x = 455; x < 475; x += 4) EXPECT_TRUE(redAxisAt(f, x)) << x;
    // With opaque texels the pip hides it.
    State opaque = s;
    opaque.varsUnif.afficheTexelNoir = BlackTexelBlack;
    EXPECT_FALSE(redAxisAt(renderFrame(gpu8(), opaque), 463));
}

}  // namespace
}  // namespace tp3::test
