// Transparent texels composited in depth order on every model, against the
// oracle that composites every fragment of a pixel sorted by depth; the image does not depend
// on the triangle order; fully transparent fragments write no depth.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include "compare.h"
#include "gpu_fixture.h"
#include "reference/oracle.h"
#include "scene/shapes.h"

namespace tp3::test {
namespace {

// The checkerboard, transparent, lit by a point light in front so every side shows its
// squares; the die on the cube.
State transparentScene(int model, bool perspective, float theta, float phi, float zoom = 1.0f) {
    State s = comparisonState(model);
    s.varsUnif.texnumero = model == Cube ? TextureDice : TextureCheckerboard;
    s.varsUnif.afficheTexelNoir = BlackTexelTransparent;
    s.FrontMaterial.diffuse = {1, 1, 1, 1};
    s.LightSource.spotCutoff = 180;
    s.LightSource.position = {2, 3, 15, 1};
    s.LightModel.twoSide = true;  // the inside lit too, so what shows through is not black
    s.anisotropicFiltering = false;  // the oracle models trilinear filtering
    s.perspective = perspective;
    s.theta = theta;
    s.phi = phi;
    // Close, so that the board is magnified almost everywhere: where the GPU minifies, its
    // level of detail is per 2x2 quad and the oracle's per pixel, and the blackness ramp
    // (alpha from 1 to 0 over a tenth of the texel range) turns their 1/255 into 20/255.
    s.orthoHalfHeight = 3.0f / zoom;
    s.cameraDistance = 12.0f / zoom;
    return s;
}

struct View {
    const char* name;
    int model;
    float theta, phi;
    float zoom = 1.0f;  // the frame's half-height and the camera distance divided by it
};
// Views where surfaces of one object overlap: the teapot's spout and handle across its body,
// the torus from a low angle and obliquely (its far side through its near side and its hole).
const View kViews[] = {
    {"torus_low", Torus, 20, 75},      {"torus_oblique", Torus, 30, 45, 0.7f},
    {"teapot_spout_handle", Teapot, 5, 15}, {"teapot_above", Teapot, 40, 50},
    {"cylinder", Cylinder, 30, 60},    {"cone", Cone, 200, 40},
    {"cube", Cube, 25, -20},           {"sphere", Sphere, 30, 20},
};

using Params = std::tuple<int, bool, bool>;  // view, perspective, Lambert by derivatives (else Phong)
class TransparentLayers : public GpuTest, public ::testing::WithParamInterface<Params> {};

TEST_P(TransparentLayers, MatchTheCompositedOracle) {
    auto [view, perspective, lambert] = GetParam();
    const View& v = kViews[view];
    State s = transparentScene(v.model, perspective, v.theta, v.phi, v.zoom);
    if (lambert) {
        s.varsUnif.typeIllumination = Lambert;
        s.lambertByDerivatives = true;  // back faces through the holes take their normal from derivatives
    }
    const FrameRGBA8 gpu = renderFrame(gpu8(), s);
    const OracleImage oracle = compositedOracleOf(s, gpu8().ctx.properties.limits);
    const Comparison c = compareToOracle(gpu, oracle);
    EXPECT_TRUE(oracleMatch(c));
    // The torus and the teapot overlap themselves: three or more surfaces under many pixels.
    size_t deep = 0;
    for (uint16_t n : oracle.fragments) deep += n >= 3;
    if (v.model == Torus || v.model == Teapot) {
        EXPECT_GT(deep, 50u) << v.name;
    }
}

std::string viewName(const ::testing::TestParamInfo<Params>& info) {
    auto [view, perspective, lambert] = info.param;
    return std::string(kViews[view].name) + (perspective ? "_persp" : "_ortho") +
           (lambert ? "_LambertDerivatives" : "_Phong");
}

INSTANTIATE_TEST_SUITE_P(Views, TransparentLayers,
                         ::testing::Combine(::testing::Range(0, int(std::size(kViews))), ::testing::Bool(),
                                            ::testing::Bool()),
                         viewName);

// The wireframe with transparent texels, drawn filled (render/wireframe.h) through the same
// layers: exact against the oracle that keeps of each triangle the fragments within half a
// pixel of an edge, decided in double from the corner barycentrics' screen derivatives. The
// pixels where the GPU's float test and the oracle's may decide apart (a fragment within 1/128
// pixel of the threshold, or decided apart by the derivatives of either row or column of its
// quad: the GPU's positions are the oracle's to about 1e-4 pixel) are edges, skipped, as the
// triangles' silhouettes are: 4-25% of the pixels the lines cover here. The image comparison's own criterion lets a pixel
// next to a jump (every line pixel here) take any colour of its neighbourhood, so the lines'
// place is checked apart: no other pixel is out of the oracle's range by more than 3/255.
const View kWireframeViews[] = {
    {"teapot_spout_handle", Teapot, 5, 15}, {"torus_oblique", Torus, 30, 45, 0.7f},
    {"sphere", Sphere, 30, 20},             {"cube", Cube, 25, -20},
};

using WireframeParams = std::tuple<int, bool>;  // view, perspective
// A renderer drawing the wireframe filled whatever the model (Auto on llvmpipe draws only
// models of many triangles so), validated as gpu8 is.
class TransparentWireframe : public GpuTest, public ::testing::WithParamInterface<WireframeParams> {
protected:
    static void SetUpTestSuite() {
        ContextOptions o = contextOptionsFromEnvironment({});
        o.validate = true;
        RendererOptions ro;
        ro.wireframe = WireframeStyle::FilledEdges;
        filledRenderer = new Headless;
        createHeadless(*filledRenderer, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    }
    static void TearDownTestSuite() {
        destroyHeadless(*filledRenderer);
        delete filledRenderer;
        filledRenderer = nullptr;
    }
    static Headless& filled() { return *filledRenderer; }
    static inline Headless* filledRenderer = nullptr;
};

// The non-edge pixels (background included) more than tolerance units out of the oracle's range.
size_t outOfRange(const FrameRGBA8& gpu, const OracleImage& o, int tolerance) {
    size_t n = 0;
    for (size_t i = 0; i < o.color.size(); ++i) {
        if (o.edge[i]) continue;
        for (int k = 0; k < 3; ++k) {
            auto units = [](double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
            const int lo = units(o.low.empty() ? o.color[i][k] : o.low[i][k]);
            const int hi = units(o.high.empty() ? o.color[i][k] : o.high[i][k]);
            const int g = gpu.rgba[i * 4 + k];
            if (g < lo - tolerance || g > hi + tolerance) {
                ++n;
                break;
            }
        }
    }
    return n;
}

TEST_P(TransparentWireframe, MatchesTheCompositedOracle) {
    auto [view, perspective] = GetParam();
    const View& v = kWireframeViews[view];
    State s = transparentScene(v.model, perspective, v.theta, v.phi, v.zoom);
    s.wireframe = true;
    const FrameRGBA8 gpu = renderFrame(filled(), s);
    EXPECT_EQ(filled().ctx.log->errors.load() + filled().ctx.log->warnings.load(), 0);
    const OracleImage oracle = compositedOracleOf(s, filled().ctx.properties.limits);
    const Comparison c = compareToOracle(gpu, oracle);
    EXPECT_TRUE(oracleMatch(c));
    EXPECT_GT(c.compared, 2000u) << v.name << ": the lines are compared, not skipped as edges";
    const size_t stray = outOfRange(gpu, oracle, 3);
    std::printf("%s: %zu px compared, %zu edge px, %zu out of range\n", v.name, c.compared, c.edges, stray);
    EXPECT_EQ(stray, 0u) << v.name;
    // The teapot and the torus show lines through their transparent texels (and each other's
    // near the vertices): the lists composite them.
    size_t deep = 0;
    for (uint16_t n : oracle.fragments) deep += n >= 2;
    if (v.model == Torus || v.model == Teapot) {
        EXPECT_GT(deep, 20u) << v.name;
    }
}

std::string wireframeViewName(const ::testing::TestParamInfo<WireframeParams>& info) {
    auto [view, perspective] = info.param;
    return std::string(kWireframeViews[view].name) + (perspective ? "_persp" : "_ortho");
}

INSTANTIATE_TEST_SUITE_P(Views, TransparentWireframe,
                         ::testing::Combine(::testing::Range(0, int(std::size(kWireframeViews))), ::testing::Bool()),
                         wireframeViewName);

// The transparent wireframe in geometry-stage lines (render/wireframe.h) against polygon mode
// LINE's, both through the layers. LINE draws the opaque layer's front faces' edges, then its
// back faces' (two passes, culled); the lines of a geometry stage are never culled, so the
// opaque layer's edges are drawn in one pass: where a front and a back triangle share an edge
// at equal depth, the first in the mesh wins rather than the front one. The oracle does not
// rasterize lines; this is what checks the lines' transparent frame. Measured on llvmpipe:
// 0 pixels differ on the cube, 0.05-0.5% of the pixels drawn on the teapot and the sphere,
// 0.9-1.2% on the torus (its inner ring, where front and back faces meet edge to edge).
constexpr double kMostTransparentLinesDiffering = 0.02;
TEST_F(GpuTest, TransparentGeometryLinesMatchPolygonLines) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    Headless lines, geometry;
    RendererOptions ro;
    ro.wireframe = WireframeStyle::PolygonLines;
    createHeadless(lines, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    ro.wireframe = WireframeStyle::GeometryLines;
    createHeadless(geometry, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    for (const View& v : kWireframeViews)
        for (bool perspective : {false, true}) {
            State s = transparentScene(v.model, perspective, v.theta, v.phi, v.zoom);
            s.wireframe = true;
            const FrameRGBA8 a = renderFrame(lines, s), b = renderFrame(geometry, s);
            size_t drawn = 0, differing = 0;
            for (size_t i = 0; i < a.rgba.size() / 4; ++i) {
                differing += std::memcmp(&a.rgba[i * 4], &b.rgba[i * 4], 4) != 0;
                drawn += a.rgba[i * 4] != a.rgba[0] || a.rgba[i * 4 + 1] != a.rgba[1] || a.rgba[i * 4 + 2] != a.rgba[2];
            }
            std::printf("%s %s: %zu px not the corner's colour, %zu differ\n", v.name,
                        perspective ? "perspective" : "orthographic", drawn, differing);
            EXPECT_GT(drawn, 2000u) << v.name;
            EXPECT_LE(double(differing), kMostTransparentLinesDiffering * double(drawn)) << v.name;
        }
    EXPECT_EQ(lines.ctx.log->errors.load() + lines.ctx.log->warnings.load(), 0);
    EXPECT_EQ(geometry.ctx.log->errors.load() + geometry.ctx.log->warnings.load(), 0);
    destroyHeadless(lines);
    destroyHeadless(geometry);
}

// The same frame with the index buffer's triangles in the reverse order is identical: no
// fully transparent fragment hides what is behind it, and the lists sort their fragments.
TEST_F(GpuTest, TransparentLayersDoNotDependOnTriangleOrder) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.reverseTriangles = true;
    Headless reversed;
    createHeadless(reversed, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    int compared = 0;
    for (const View& v : kViews)
        for (bool perspective : {false, true}) {
            const State s = transparentScene(v.model, perspective, v.theta, v.phi, v.zoom);
            const FrameRGBA8 a = renderFrame(gpu8(), s), b = renderFrame(reversed, s);
            EXPECT_TRUE(sameFrame(a, b, 0, std::string(v.name) + (perspective ? " perspective" : " orthographic")));
            ++compared;
        }
    destroyHeadless(reversed);
    EXPECT_EQ(compared, int(std::size(kViews)) * 2);
    EXPECT_EQ(reversed.ctx.log->errors.load() + reversed.ctx.log->warnings.load(), 0);
}

// The scene of TransparentLayersGrowWhenFull at w x h: a material alpha of 0.5 makes every
// fragment partial, and the teapot fills the frame four and more surfaces deep.
State halfTransparentTeapot(int w, int h) {
    State s = transparentScene(Teapot, true, 5, 15);
    s.FrontMaterial.diffuse.a = 0.5f;
    s.width = w;
    s.height = h;
    s.orthoHalfHeight = 3;
    s.cameraDistance = 9;
    return s;
}

// More partly transparent fragments than the lists hold at first (a material alpha of 0.5
// makes every fragment partial): the headless renderer grows them and draws the frame again,
// so the image is still the oracle's.
TEST_F(GpuTest, TransparentLayersGrowWhenFull) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    Headless h;
    createHeadless(h, o);
    const State s = halfTransparentTeapot(1200, 600);  // 720,000 pixels: room for as many nodes at first
    const FrameRGBA8 gpu = renderFrame(h, s);
    const uint32_t capacity = h.renderer.layers.capacity;
    EXPECT_GT(capacity, uint32_t(s.width * s.height)) << "the lists did not grow";
    destroyHeadless(h);
    const Comparison c = compareToOracle(gpu, compositedOracleOf(s, gpu8().ctx.properties.limits));
    EXPECT_TRUE(oracleMatch(c));
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// Every band's count as the last frame on slot 0 left it.
std::vector<uint32_t> bandCounts(const Layers& l) {
    const auto* counts = static_cast<const uint32_t*>(l.asked.mapped);
    return std::vector<uint32_t>(counts, counts + l.bands.size() - 1);
}

// More nodes than one buffer may hold (the limit lowered to 40,000 where the frame asks for
// several hundred thousand): the partial layer and the resolve run in bands of rows that each
// fit, so no fragment is left out. The frame is the one drawn in a single band, whatever the
// triangle order, and the oracle's; bands far from full merge again when the model shrinks.
TEST_F(GpuTest, TransparentLayersSplitIntoBandsBeyondOneBuffer) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.maxLayerNodes = 40000;
    Headless banded, reversed;
    createHeadless(banded, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    ro.reverseTriangles = true;
    createHeadless(reversed, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    const State s = halfTransparentTeapot(600, 400);
    const FrameRGBA8 whole = renderFrame(gpu8(), s);
    EXPECT_EQ(gpu8().renderer.layers.bands.size(), 2u) << "the default limit needs no bands here";
    const FrameRGBA8 a = renderFrame(banded, s), b = renderFrame(reversed, s);
    const Layers& l = banded.renderer.layers;
    EXPECT_EQ(l.capacity, 40000u);
    EXPECT_GT(l.bands.size() - 1, 4u) << "the frame was not cut into bands";
    uint64_t total = 0;
    for (uint32_t c : bandCounts(l)) {
        EXPECT_LE(c, l.capacity);
        total += c;
    }
    EXPECT_GT(total, 5u * l.capacity) << "the frame needs more than five buffers' worth";
    EXPECT_TRUE(sameFrame(whole, a, 0, "banded vs one band"));
    EXPECT_TRUE(sameFrame(whole, b, 0, "banded, triangles reversed, vs one band"));
    EXPECT_TRUE(oracleMatch(compareToOracle(a, compositedOracleOf(s, banded.ctx.properties.limits))));
    // Far away, the teapot needs a few thousand nodes: the bands merge back (after one frame).
    State far = s;
    far.cameraDistance = 40;
    const size_t before = l.bands.size();
    renderFrame(banded, far);
    const FrameRGBA8 farBanded = renderFrame(banded, far);
    EXPECT_LT(l.bands.size(), before);
    EXPECT_TRUE(sameFrame(renderFrame(gpu8(), far), farBanded, 0, "far, after the bands merged"));
    destroyHeadless(banded);
    destroyHeadless(reversed);
    EXPECT_EQ(banded.ctx.log->errors.load() + banded.ctx.log->warnings.load(), 0);
    EXPECT_EQ(reversed.ctx.log->errors.load() + reversed.ctx.log->warnings.load(), 0);
}

// The filled wireframe draws its opaque and partial layers in one pass (render/layers.h,
// LayersPass::merged): the resolve then leaves out the nodes behind the final opaque depth,
// without which TransparentWireframe fails on the teapot, the torus and the sphere. Polygon-mode
// lines keep two passes. Cut into bands, the merged pass lists the first band's rows and the
// partial layer the others': the frame is the one drawn in a single band, and the oracle's. A
// device that cannot copy its depth out draws the layers apart, into the same frame.
TEST_F(GpuTest, TheFilledWireframeMergesItsLayersAlsoInBands) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.wireframe = WireframeStyle::FilledEdges;
    Headless filled, banded, lines;
    createHeadless(filled, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    ro.maxLayerNodes = 4000;
    createHeadless(banded, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    ro = RendererOptions{};
    ro.wireframe = WireframeStyle::PolygonLines;
    createHeadless(lines, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    State s = halfTransparentTeapot(600, 400);
    s.wireframe = true;

    const FrameRGBA8 whole = renderFrame(filled, s);
    const FramePlan plan = prepareFrame(filled.renderer, s);
    ASSERT_TRUE(plan.layers.has_value());
    EXPECT_TRUE(plan.layers->merged);
    EXPECT_EQ(plan.passCount, 2u);
    EXPECT_EQ(plan.passes[kPartialPass], VK_NULL_HANDLE) << "one band: no partial layer";
    const FramePlan linesPlan = prepareFrame(lines.renderer, s);
    ASSERT_TRUE(linesPlan.layers.has_value());
    EXPECT_FALSE(linesPlan.layers->merged);
    EXPECT_EQ(linesPlan.passCount, 3u);

    const FrameRGBA8 cut = renderFrame(banded, s);
    EXPECT_GT(banded.renderer.layers.bands.size() - 1, 2u) << "the frame was not cut into bands";
    const FramePlan bandedPlan = prepareFrame(banded.renderer, s);
    EXPECT_TRUE(bandedPlan.layers->merged);
    EXPECT_NE(bandedPlan.passes[kPartialPass], VK_NULL_HANDLE) << "the bands after the first";
    EXPECT_TRUE(sameFrame(whole, cut, 0, "filled wireframe, banded vs one band"));
    EXPECT_TRUE(oracleMatch(compareToOracle(whole, compositedOracleOf(s, filled.ctx.properties.limits))));
    // A device whose depth cannot be copied out (gpu/targets.h depthCopyable) draws the layers
    // apart, into the same frame.
    EXPECT_TRUE(filled.renderer.layers.depthCopy) << "lavapipe copies its depth";
    filled.renderer.layers.depthCopy = false;
    const FramePlan apart = prepareFrame(filled.renderer, s);
    EXPECT_FALSE(apart.layers->merged);
    EXPECT_EQ(apart.passCount, 3u);
    EXPECT_TRUE(sameFrame(whole, renderFrame(filled, s), 0, "filled wireframe, layers apart vs merged"));
    for (Headless* h : {&filled, &banded, &lines}) {
        destroyHeadless(*h);
        EXPECT_EQ(h->ctx.log->errors.load() + h->ctx.log->warnings.load(), 0);
    }
}

// A close near plane (state files accept any near > 0): at 1e-4 the window depth crowds
// towards 1, and 35 units away surfaces 0.37 apart had one float value, so the lists ordered
// them by colour. Their key is linear in the distance: the frame is the oracle's, whatever
// the triangle order.
TEST_F(GpuTest, TransparentLayersKeepTheirOrderAtACloseNearPlane) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.reverseTriangles = true;
    Headless reversed;
    createHeadless(reversed, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    for (bool perspective : {true, false}) {
        State s = halfTransparentTeapot(480, 320);
        s.perspective = perspective;
        s.nearPlane = 1e-4f;
        s.cameraDistance = 35;
        s.fovy = 12;  // the teapot fills the frame as at distance 9
        s.orthoHalfHeight = 3.5f;
        const std::string name = perspective ? "perspective" : "orthographic";
        const FrameRGBA8 gpu = renderFrame(gpu8(), s);
        EXPECT_TRUE(oracleMatch(compareToOracle(gpu, compositedOracleOf(s, gpu8().ctx.properties.limits)))) << name;
        EXPECT_TRUE(sameFrame(gpu, renderFrame(reversed, s), 0, name + ", triangles reversed"));
    }
    destroyHeadless(reversed);
    EXPECT_EQ(reversed.ctx.log->errors.load() + reversed.ctx.log->warnings.load(), 0);
}

// Normals as colours fetch no texel and have alpha 1: with transparent texels chosen the frame
// takes the opaque path (no layer pipeline is built, no list is kept) and is the frame of the
// same normals with black texels.
TEST_F(GpuTest, NormalsWithTransparentTexelsTakeTheOpaquePath) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    Headless h;
    createHeadless(h, o);
    State s = transparentScene(Teapot, true, 5, 15);
    s.varsUnif.afficheNormales = true;
    const FrameRGBA8 transparent = renderFrame(h, s);
    const std::vector<std::string> built = builtPipelines(h.renderer);
    const bool lists = h.renderer.layers.nodes.buffer != VK_NULL_HANDLE;
    s.varsUnif.afficheTexelNoir = BlackTexelBlack;
    const FrameRGBA8 black = renderFrame(h, s);
    destroyHeadless(h);
    EXPECT_FALSE(built.empty());
    for (const std::string& p : built) EXPECT_EQ(p.find("layer"), std::string::npos) << p;
    EXPECT_FALSE(lists) << "the per-pixel lists were made for an opaque frame";
    EXPECT_TRUE(sameFrame(black, transparent, 0, "normals, transparent vs black texels"));
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

}  // namespace
}  // namespace tp3::test

namespace tp3::test {
namespace {

// A convex model composites its transparent texels in two blended passes (back faces, then
// front faces), without lists: at most two fragments a pixel, the front one nearer, so the
// order is exact (TransparentLayers.MatchTheCompositedOracle holds it to the oracle on the cube,
// sphere, cylinder and cone). The torus and the teapot, whose surfaces overlap, keep the lists;
// so does a convex model in wireframe (its lines meet at the corners).
TEST_F(GpuTest, ConvexModelsBlendTheirTransparentTexelsWithoutLists) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    struct Case {
        int model;
        bool wireframe;
        bool lists;
    };
    for (const Case c : {Case{Cube, false, false}, Case{Sphere, false, false}, Case{Cylinder, false, false},
                         Case{Cone, false, false}, Case{SecondCube, false, false}, Case{Torus, false, true},
                         Case{Teapot, false, true}, Case{Cube, true, true}}) {
        Headless h;
        createHeadless(h, o);
        State s = transparentScene(c.model, true, 30, 20);
        s.wireframe = c.wireframe;
        (void)renderFrame(h, s);
        bool blended = false, partial = false;
        for (const std::string& p : builtPipelines(h.renderer)) {
            blended |= p.find("+blend") != std::string::npos;
            partial |= p.find("partial layer") != std::string::npos;
        }
        const bool lists = h.renderer.layers.nodes.buffer != VK_NULL_HANDLE;
        destroyHeadless(h);
        const std::string name = std::string(modelName(c.model)) + (c.wireframe ? ", wireframe" : "");
        EXPECT_EQ(lists, c.lists) << name;
        EXPECT_EQ(partial, c.lists) << name;
        EXPECT_EQ(blended, !c.lists) << name;
        EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0) << name;
    }
}

}  // namespace
}  // namespace tp3::test
