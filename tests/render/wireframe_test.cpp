// The wireframe (key g). On llvmpipe a model of many triangles is drawn as filled triangles
// whose fragments away from the edges are discarded, or on request as lines from a geometry
// stage (render/wireframe.h): these tests compare their lines with polygon mode LINE's, the
// course's way, which a RendererOptions field still forces.
//
// Wireframe with the geometry-shader Lambert (found by the soak: a frame that took seconds). On Mesa 22.3's
// llvmpipe, a pipeline with a geometry stage, polygon mode LINE and a fragment shader that reads
// gl_FrontFacing draws its lines from wrong vertices (lines across the whole frame, converging
// on one point) with wrong attributes; with the anisotropic sampler those attributes made one
// frame take seconds. The über shader reads gl_FrontFacing whatever the uniforms say, and so
// does a two-sided variant, so the geometry stage now hands the facing to the fragment stage
// (shaders/model.geom). These tests count the pixels the lines cover: the same edges must show
// whichever way Lambert's face normal is made, in either wireframe style.
#include <algorithm>
#include <cstring>
#include <set>
#include <vector>
#include "compare.h"
#include "gpu_fixture.h"
#include "render/first_draws.h"
#include "render/pass_shape.h"
#include "scene/shapes.h"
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

// A headless renderer of the given shading and wireframe style, validated as gpu8 is.
struct StyledRenderer {
    Headless h;
    StyledRenderer(Shading shading, WireframeStyle style) {
        ContextOptions o = contextOptionsFromEnvironment({});
        o.validate = true;
        RendererOptions ro;
        ro.shading = shading;
        ro.wireframe = style;
        createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    }
    ~StyledRenderer() { destroyHeadless(h); }
    int messages() const { return h.ctx.log->errors.load() + h.ctx.log->warnings.load(); }
};

class Wireframe : public GpuTest {};

// Über and specialized, one-sided and two-sided: the edges are the same as without the geometry
// stage, filled, in polygon mode LINE and in lines from a geometry stage. Before the fix the LINE über frames
// and the two-sided ones differed by hundreds of pixels on every model (1065 on the default
// cube at 320x240).
TEST_F(Wireframe, GeometryStageDrawsTheSameEdges) {
    for (WireframeStyle style : {WireframeStyle::FilledEdges, WireframeStyle::PolygonLines, WireframeStyle::GeometryLines}) {
        const char* name = wireframeStyleName(style);
        StyledRenderer specialized(Shading::Specialized, style), uber(Shading::Uber, style);
        for (int model = 0; model < ModelCount; ++model) {
            const std::vector<bool> expected =
                covered(renderFrame(specialized.h, wireframeLambert(model, false, true)));
            ASSERT_GT(count(expected), 500u) << "model " << model << ": the edges show (" << name << ")";
            for (bool twoSide : {false, true})
                for (Headless* h : {&specialized.h, &uber.h}) {
                    const std::vector<bool> c = covered(renderFrame(*h, wireframeLambert(model, twoSide)));
                    EXPECT_EQ(differing(c, expected), 0u)
                        << "model " << model << (twoSide ? ", two-sided" : ", one-sided")
                        << (h == &uber.h ? ", uber" : ", specialized") << ", " << name;
                }
        }
        EXPECT_EQ(specialized.messages() + uber.messages(), 0);
    }
}

// Whether some pixel of c lies within one pixel (its 3x3 neighbourhood) of (x, y).
bool nearby(const std::vector<bool>& c, int w, int h, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx >= 0 && ny >= 0 && nx < w && ny < h && c[size_t(ny) * w + nx]) return true;
        }
    return false;
}

// The pixels of a that have none of b within one pixel.
size_t farFrom(const std::vector<bool>& a, const std::vector<bool>& b, int w, int h) {
    size_t n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) n += a[size_t(y) * w + x] && !nearby(b, w, h, x, y);
    return n;
}

// Every model, Phong and Lambert, at 640x480, drawn by a and by b: check(state, its name, a's
// frame, b's frame); a failed check saves both frames.
template <typename Check>
void forEachModelFrame(StyledRenderer& a, StyledRenderer& b, Check check) {
    for (int model = 0; model < ModelCount; ++model)
        for (bool lambert : {false, true}) {
            State s = wireframeLambert(model, false);
            s.width = 640;
            s.height = 480;
            if (!lambert) s.varsUnif.typeIllumination = Phong;
            const std::string what = std::string(modelName(model)) + (lambert ? ", Lambert" : ", Phong");
            const FrameRGBA8 fa = renderFrame(a.h, s), fb = renderFrame(b.h, s);
            check(s, what, fa, fb);
            if (::testing::Test::HasFailure()) ADD_FAILURE() << saveFailedComparison(toImage(fa), toImage(fb), what);
        }
}

// The filled wireframe's lines against polygon mode LINE's, every model, turned so that front
// and back faces show, Phong and the geometry stage's Lambert, at 640x480. Between two
// triangles a filled edge covers the samples within half a pixel of it along its minor axis,
// as a line does, so the filled wireframe adds nothing: no pixel LINE leaves out but a
// handful at the lines' ends (a line stops at its vertex, the band where the next edge's
// begins; measured: at most 3 pixels, 0.01%), none farther than one pixel from a LINE one.
// What it loses are the silhouette edges' outer halves: a silhouette has triangles on one side
// only, so it keeps about half its pixels, dotted, and none at all where the edge runs along a
// pixel row or column and the samples inside lie more than half a pixel from it. Measured:
// 5.1% of LINE's pixels on the teapot, 8-10% on the torus, sphere, cylinder and cone, 16.9%
// on the cube, 28.8% on the second cube (small, its outline most of its lines); the bounds
// leave a few points above the worst. (Drawing silhouettes whole needs each edge's neighbour
// triangle in the fragment stage: not done.)
constexpr double kMostLost = 0.32, kMostAdded = 0.001;
// LINE pixels with no filled one within one pixel (whole silhouette edges lost): 12.1% on the
// second cube, at most 1.1% on the others.
constexpr double kMostFar = 0.15;
TEST_F(Wireframe, FilledEdgesCoverWhatPolygonLinesCover) {
    StyledRenderer lines(Shading::Specialized, WireframeStyle::PolygonLines);
    StyledRenderer filled(Shading::Specialized, WireframeStyle::FilledEdges);
    forEachModelFrame(lines, filled, [](const State& s, const std::string& what, const FrameRGBA8& lineFrame,
                                    const FrameRGBA8& filledFrame) {
        const std::vector<bool> l = covered(lineFrame), f = covered(filledFrame);
        const size_t inLines = count(l);
        size_t onlyLines = 0, onlyFilled = 0;
        for (size_t i = 0; i < l.size(); ++i) {
            onlyLines += l[i] && !f[i];
            onlyFilled += f[i] && !l[i];
        }
        const double lost = double(onlyLines) / double(inLines), added = double(onlyFilled) / double(inLines);
        std::printf("%s: LINE %zu px, filled %zu px; only LINE %zu (%.1f%%), only filled %zu (%.1f%%); "
                    "farther than 1 px: %zu, %zu\n",
                    what.c_str(), inLines, count(f), onlyLines, 100 * lost, onlyFilled, 100 * added,
                    farFrom(l, f, s.width, s.height), farFrom(f, l, s.width, s.height));
        ASSERT_GT(inLines, 1000u) << what;
        EXPECT_LE(lost, kMostLost) << what;
        EXPECT_LE(added, kMostAdded) << what;
        EXPECT_LE(double(farFrom(l, f, s.width, s.height)) / double(inLines), kMostFar)
            << what << ": LINE pixels with no filled one near";
        EXPECT_EQ(farFrom(f, l, s.width, s.height), 0u) << what << ": a filled pixel with no LINE one near";
    });
    EXPECT_EQ(lines.messages() + filled.messages(), 0);
}

// The geometry stage's lines (model_lines.geom) against polygon mode LINE's, as above: the
// same edges of the same triangles through the same line rasterizer, so the same pixels but
// where the two ways hand llvmpipe different lines. Measured on llvmpipe at 640x480, every
// model, Phong and Lambert: identical pixels and colours but one pixel of the second cube's
// Phong frame (LINE's own Phong and Lambert frames differ by that pixel); the bound, 0.1% of
// LINE's pixels each way and of the shared ones' colours, leaves room for a line's end pixel
// decided differently, not for an edge missing (a few hundred pixels on the smallest model).
constexpr double kMostLinesDiffering = 0.001;
TEST_F(Wireframe, GeometryLinesCoverWhatPolygonLinesCover) {
    StyledRenderer lines(Shading::Specialized, WireframeStyle::PolygonLines);
    StyledRenderer geometry(Shading::Specialized, WireframeStyle::GeometryLines);
    forEachModelFrame(lines, geometry, [](const State& s, const std::string& what, const FrameRGBA8& lineFrame,
                                      const FrameRGBA8& geometryFrame) {
        const std::vector<bool> l = covered(lineFrame), g = covered(geometryFrame);
        const size_t inLines = count(l);
        size_t onlyLines = 0, onlyGeometry = 0, colour = 0;
        for (size_t i = 0; i < l.size(); ++i) {
            onlyLines += l[i] && !g[i];
            onlyGeometry += g[i] && !l[i];
            colour += l[i] && g[i] && std::memcmp(&lineFrame.rgba[i * 4], &geometryFrame.rgba[i * 4], 4) != 0;
        }
        std::printf("%s: LINE %zu px, geometry %zu px; only LINE %zu, only geometry %zu; "
                    "both but another colour %zu; farther than 1 px: %zu, %zu\n",
                    what.c_str(), inLines, count(g), onlyLines, onlyGeometry, colour,
                    farFrom(l, g, s.width, s.height), farFrom(g, l, s.width, s.height));
        ASSERT_GT(inLines, 1000u) << what;
        EXPECT_LE(double(onlyLines) / double(inLines), kMostLinesDiffering) << what;
        EXPECT_LE(double(onlyGeometry) / double(inLines), kMostLinesDiffering) << what;
        EXPECT_LE(double(colour) / double(inLines), kMostLinesDiffering) << what << ": colours";
        EXPECT_EQ(farFrom(l, g, s.width, s.height), 0u) << what << ": a LINE pixel with no geometry one near";
        EXPECT_EQ(farFrom(g, l, s.width, s.height), 0u) << what << ": a geometry pixel with no LINE one near";
    });
    EXPECT_EQ(lines.messages() + geometry.messages(), 0);
}

// Auto on llvmpipe (PerModel): the teapot, 12,544 triangles, filled; the models of 2,048
// triangles and fewer, whose silhouettes filled would lose 8-29% of LINE's pixels, in polygon
// mode LINE; at 64 segments a side each model but the cubes is past the bound. Frame for frame
// the Auto renderer's is that style's renderer's.
TEST_F(Wireframe, AutoDrawsFilledOnlyModelsOfManyTriangles) {
    ASSERT_EQ(gpu8().ctx.driverId, VK_DRIVER_ID_MESA_LLVMPIPE) << "the suite runs on lavapipe (elsewhere Auto is polygon-mode lines)";
    StyledRenderer automatic(Shading::Specialized, WireframeStyle::Auto);
    StyledRenderer lines(Shading::Specialized, WireframeStyle::PolygonLines);
    StyledRenderer filled(Shading::Specialized, WireframeStyle::FilledEdges);
    EXPECT_EQ(automatic.h.renderer.wireframe, WireframeStyle::PerModel);
    for (int model = 0; model < ModelCount; ++model)
        for (int tessellation : {0, 32, 64}) {
            State s = wireframeLambert(model, false);
            s.tessellation = tessellation;
            const size_t triangles = makeModelMesh(model, tessellation).indices.size() / 3;
            const bool many = triangles >= kFilledWireframeTriangles && triangles <= kFilledWireframeMaxTriangles;
            if (tessellation == 0) {
                EXPECT_EQ(many, model == Teapot) << modelName(model) << ", " << triangles << " triangles";
            }
            EXPECT_EQ(wireframeOf(automatic.h.renderer, s), many ? WireframeStyle::FilledEdges : WireframeStyle::PolygonLines);
            const FrameRGBA8 a = renderFrame(automatic.h, s), expected = renderFrame(many ? filled.h : lines.h, s),
                             other = renderFrame(many ? lines.h : filled.h, s);
            EXPECT_TRUE(a.rgba == expected.rgba) << modelName(model) << ", tessellation " << tessellation;
            EXPECT_FALSE(a.rgba == other.rgba) << modelName(model) << ": the two styles draw apart";
        }
    EXPECT_EQ(automatic.messages() + lines.messages() + filled.messages(), 0);
}

// The window's warm-up first draws the wireframe in polygon mode LINE whatever the model it
// starts on: Auto on llvmpipe draws the teapot's in filled edges and the others' in LINE, and
// LINE left out compiled on the frame that first showed it (the key table's `m` from the
// teapot's wireframe to the second cube's: 157 ms). Filled edges only from a model drawn so
// (another's de-indexed copy would be made for the warm draw alone).
TEST_F(Wireframe, TheWarmUpFirstDrawsTheLinesWhateverTheModel) {
    StyledRenderer automatic(Shading::Hybrid, WireframeStyle::Auto), lines(Shading::Hybrid, WireframeStyle::PolygonLines);
    auto stylesWarmed = [](const Renderer& r, int model) {
        State like;
        like.model = model;
        std::set<WireframeStyle> styles;
        for (const State& w : warmUpStates(r, like))
            if (w.wireframe) styles.insert(wireframeOf(r, w));
        return styles;
    };
    const std::set<WireframeStyle> both{WireframeStyle::PolygonLines, WireframeStyle::FilledEdges};
    EXPECT_EQ(stylesWarmed(automatic.h.renderer, Teapot), both);
    for (int model : {int(Cube), int(Teapot), int(Cone)})
        EXPECT_EQ(stylesWarmed(lines.h.renderer, model), std::set{WireframeStyle::PolygonLines}) << modelName(model);
    for (int model : {int(Cube), int(Cone)})
        EXPECT_EQ(stylesWarmed(automatic.h.renderer, model), std::set{WireframeStyle::PolygonLines}) << modelName(model);
    State like;
    like.model = Teapot;
    for (const State& w : warmUpStates(automatic.h.renderer, like))
        if (!w.wireframe) EXPECT_EQ(w.model, Teapot) << "the filled states are like's model's";
    EXPECT_EQ(automatic.messages() + lines.messages(), 0);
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
