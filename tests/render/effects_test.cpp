// Issue "effects": the specialized pipelines draw exactly what the über shader draws, and a
// run builds only the variants its frames need.
#include <algorithm>
#include <chrono>
#include <future>
#include <cstdlib>
#include <cstring>
#include <set>
#include "compare.h"
#include "controls/controls.h"
#include "gpu/check.h"
#include "gpu/pipeline_cache.h"
#include "gpu/shaders.h"
#include "gpu_fixture.h"
#include "hybrid_fixture.h"
#include "reference/oracle.h"
#include "render/anticipation.h"
#include "render/effects.h"
#include "render/first_draws.h"
#include "render/pass_shape.h"
#include "render/shader_sets.h"
#include "scene/shapes.h"

namespace tp3::test {
namespace {

// A sphere cut by the near plane, so that both its outside and its inside show (back faces
// and two-sided lighting draw), small so that the sweep stays quick.
State sweepScene(int illumination) {
    State s;
    s.model = Sphere;
    s.width = 160;
    s.height = 120;
    s.theta = 20;
    s.perspective = true;
    s.cameraDistance = 6.0f;
    s.nearPlane = 2.0f;
    s.LightSource.spotCutoff = 40;
    s.LightSource.position = {2, 1, 4, 1};
    s.varsUnif.typeIllumination = illumination;
    return s;
}

// Every effect set a State can reach with one illumination model: the keys' switches (r, s, n,
// t, c, o) and the scene constants that make a term trivial (a point light, distance
// attenuation, no specular, a local viewer, two-sided lighting, a scene colour) and, for
// Lambert, where its face normal comes from; one State each.
std::vector<State> everyEffectSet(int illumination) {
    std::set<Effects> seen;
    std::vector<State> states;
    for (int bits = 0; bits < (1 << 10); ++bits)
        for (int texture = 0; texture < 3; ++texture)
            for (int black = 0; black < 3; ++black)
                for (bool colour : {true, false}) {
                    State s = sweepScene(illumination);
                    s.varsUnif.utiliseBlinn = bits & 1;
                    s.varsUnif.utiliseDirect = bits & 2;
                    s.varsUnif.afficheNormales = bits & 4;
                    if (bits & 8) s.LightSource.spotCutoff = 180;
                    if (bits & 16) s.LightSource.quadraticAttenuation = 0.01f;
                    if (bits & 32) s.FrontMaterial.specular = {0, 0, 0, 1};
                    s.LightModel.localViewer = bits & 64;
                    s.LightModel.twoSide = bits & 128;
                    if (bits & 256) s.FrontMaterial.emission = {0.05f, 0.1f, 0.0f, 1};
                    s.lambertByDerivatives = bits & 512;
                    s.varsUnif.texnumero = texture;
                    s.varsUnif.afficheTexelNoir = black;
                    s.varsUnif.utiliseCouleur = colour;
                    if (seen.insert(effectsOf(s)).second) states.push_back(s);
                }
    return states;
}

TEST(Effects, CanonicalSetsAreFewerThanStates) {
    // Lit: spot (none, OpenGL, Direct3D) x specular (none, or Phong/Blinn x local viewer) x
    // attenuation x two-sided x scene colour x (no texture + a texture x 3 black modes);
    // normals shown: two-sided or not (back faces show -N), nothing else. Lambert: each twice,
    // its face normal by a geometry stage or by derivatives. 1928 in all.
    const size_t lit = 3 * 5 * 2 * 2 * 2 * 4, normals = 2;
    EXPECT_EQ(everyEffectSet(Lambert).size(), 2 * (lit + normals));
    EXPECT_EQ(everyEffectSet(Gouraud).size(), lit + normals);
    EXPECT_EQ(everyEffectSet(Phong).size(), lit + normals);
}

TEST(Effects, UnusedSwitchesDoNotMakeVariants) {
    State a, b;
    b.varsUnif.afficheTexelNoir = BlackTexelTransparent;  // no texture: irrelevant
    b.varsUnif.utiliseCouleur = false;                    // folded into the products
    EXPECT_EQ(effectsOf(a), effectsOf(b));
    b.FrontMaterial.specular = {0, 0, 0, 1};              // no highlight: neither its model...
    a.FrontMaterial.specular = b.FrontMaterial.specular;
    b.varsUnif.utiliseBlinn = true;
    b.LightModel.localViewer = true;                      // ...nor the viewer's position
    EXPECT_EQ(effectsOf(a), effectsOf(b));
    a.LightSource.spotCutoff = b.LightSource.spotCutoff = 180;  // a point light: no spot style
    b.varsUnif.utiliseDirect = true;
    EXPECT_EQ(effectsOf(a), effectsOf(b));
    a.varsUnif.afficheNormales = b.varsUnif.afficheNormales = true;
    b.varsUnif.texnumero = TextureDice;  // normals shown: no lighting, no texture
    b.LightSource.linearAttenuation = 1;
    EXPECT_EQ(effectsOf(a), effectsOf(b));
}

TEST(Effects, SceneConstantsSelectTheirSwitches) {
    const State base;
    EXPECT_TRUE(effectsOf(base).spot);
    EXPECT_FALSE(effectsOf(base).distanceAttenuation);
    EXPECT_TRUE(effectsOf(base).specular);
    EXPECT_FALSE(effectsOf(base).sceneColour);  // the course's scene: black emission and ambient
    State s = base;
    s.LightModel.ambient = {0.2f, 0.2f, 0.2f, 1};
    EXPECT_TRUE(effectsOf(s).sceneColour);
    s = base;
    s.LightSource.linearAttenuation = 0.1f;
    EXPECT_TRUE(effectsOf(s).distanceAttenuation);
    s = base;
    s.LightSource.specular = {0, 0, 0, 1};  // a zero product either way
    EXPECT_FALSE(effectsOf(s).specular);
}

// A headless renderer in hybrid mode with validation on; returns its context options.
// Exact equality: llvmpipe folds the constants without reordering the remaining float
// operations (if a driver did reorder, 1/255 would be the bound to allow). One test per
// illumination model, so that ctest runs them side by side.
class EveryEffectSet : public GpuTest, public ::testing::WithParamInterface<int> {};

TEST_P(EveryEffectSet, DrawsTheSameImageSpecializedAndUber) {
    int different = 0;
    const std::vector<State> states = everyEffectSet(GetParam());
    for (const State& s : states) {
        // The über shader is the statement's reference: expected.png, if they differ.
        const FrameRGBA8 specialized = renderFrame(gpu8(), s), uber = renderFrame(gpu8Uber(), s);
        const ::testing::AssertionResult same = sameFrame(uber, specialized, 0, describe(effectsOf(s)));
        if (!same) {
            ++different;
            ADD_FAILURE() << describe(effectsOf(s)) << ": " << same.message();
        }
    }
    std::printf("%zu effect sets compared\n", states.size());
    EXPECT_EQ(different, 0);
}

INSTANTIATE_TEST_SUITE_P(Illumination, EveryEffectSet, ::testing::Values(Lambert, Gouraud, Phong),
                         [](const ::testing::TestParamInfo<int>& p) {
                             return std::string(p.param == Lambert ? "Lambert" : p.param == Gouraud ? "Gouraud" : "Phong");
                         });

TEST_F(SpecializedVsUber, UberNeverSpecializes) {
    Headless& h = gpu8Uber();
    renderFrame(h, State{});
    for (const std::string& line : builtPipelines(h.renderer)) EXPECT_EQ(line.rfind("uber[", 0), 0u) << line;
}

// Only the variants a key script needs are built, in the order the frames need them.
TEST_F(SpecializedVsUber, OnlyTheNeededPipelinesAreBuilt) {
    Headless h;
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    createHeadless(h, o);
    State s;
    s.width = 64;
    s.height = 48;
    renderFrame(h, s);                             // Phong, no texture
    s = withKeys(s, "i i");  // Lambert, then Gouraud
    renderFrame(h, s);
    s = withKeys(s, "i x");  // back to Phong: already built
    renderFrame(h, s);
    // Transparent dice on the torus (the cube, convex, would blend them in two passes).
    s = withKeys(s, "m t o o");
    renderFrame(h, s);
    const std::vector<std::string> built = builtPipelines(h.renderer);
    destroyHeadless(h);
    // Constants: illumination, Blinn, Direct3D, normals, texture, black texels, spot,
    // attenuation, specular, local viewer, two-sided, scene colour, Lambert by derivatives,
    // guards.
    const std::vector<std::string> expected = {
        "specialized[2,0,0,0,0,0,1,0,1,0,0,0,0,-1]",        // Phong
        "specialized[1,0,0,0,0,0,1,0,1,0,0,0,0,-1]",        // Gouraud (after i i)
        // Transparent texels: the opaque layer (alpha-1 texels, depth-tested) and the partial
        // layer (the other texels, appended to per-pixel lists); the resolve is not a model
        // pipeline.
        "specialized[2,0,0,0,1,2,1,0,1,0,0,0,0,-1]+opaque layer",
        "specialized[2,0,0,0,1,2,1,0,1,0,0,0,0,-1]+partial layer",
    };
    EXPECT_EQ(built, expected);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// Hybrid: the first frame of a new effect set draws with the über pipeline while the worker
// builds the variant; later frames use the variant (no off-screen first draw asked for).
TEST_F(SpecializedVsUber, HybridFallsBackThenSwitches) {
    Headless h;
    createHybrid(h);
    const State s = smallGouraud();
    const FrameRGBA8 first = renderFrame(h, s);
    EXPECT_EQ(h.renderer.modelPipelines.fallbackDraws, 1);
    finishBuilding(h.ctx, h.renderer.modelPipelines);
    const FrameRGBA8 second = renderFrame(h, s);
    EXPECT_EQ(h.renderer.modelPipelines.fallbackDraws, 1) << "the variant is used once ready";
    const std::vector<std::string> built = builtPipelines(h.renderer);
    destroyHeadless(h);
    EXPECT_TRUE(sameFrame(first, second, 0)) << "über and specialized draw the same image";
    EXPECT_NE(std::find(built.begin(), built.end(), "specialized[1,0,0,0,0,0,1,0,1,0,0,0,0,-1]"), built.end());
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// llvmpipe compiles a pipeline's code at its first draw: with warm draws on (a CPU device), a
// variant a worker has made is not used by a frame until the main device has drawn the frame
// that asked for it once off-screen (warmNextVariant); each variant is so drawn once, before
// the switch, and über draws until then.
TEST_F(SpecializedVsUber, HybridWarmsEachVariantOnceBeforeTheSwitch) {
    Headless h;
    RendererOptions ro;
    ro.shading = Shading::Hybrid;
    ro.warmDraws = true;
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    ASSERT_EQ(h.ctx.properties.deviceType, VK_PHYSICAL_DEVICE_TYPE_CPU) << "these tests run on lavapipe";
    ModelPipelines& m = h.renderer.modelPipelines;
    const State s = smallGouraud();
    const FrameRGBA8 first = renderFrame(h, s);
    finishBuilding(h.ctx, m);
    EXPECT_EQ(m.created.size(), 1u) << "the worker's variant waits for its first draw";
    renderFrame(h, s);
    EXPECT_EQ(m.fallbackDraws, 2) << "a variant not yet drawn off-screen was used by a frame";
    EXPECT_EQ(h.renderer.warmFrames, 0);
    EXPECT_TRUE(warmNextVariant(h.renderer));
    EXPECT_EQ(h.renderer.warmFrames, 1);
    ASSERT_EQ(m.warmed.size(), 1u);
    EXPECT_EQ(describe(m.warmed[0]), "specialized[1,0,0,0,0,0,1,0,1,0,0,0,0,-1]");
    const FrameRGBA8 switched = renderFrame(h, s);
    EXPECT_EQ(m.fallbackDraws, 2) << "the variant is used once first drawn";
    EXPECT_FALSE(warmNextVariant(h.renderer)) << "nothing else waits";
    renderFrame(h, s);
    EXPECT_EQ(h.renderer.warmFrames, 1) << "a variant was first drawn twice";
    destroyHeadless(h);
    EXPECT_TRUE(sameFrame(first, switched, 0)) << "über and the warmed variant draw the same image";
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// After warmUp (before the window's first frame), no key that changes only uniforms or
// switches between pipelines already made creates a pipeline on the main thread: the über
// pipelines of every pass and stage (geometry stage, wireframe, transparency layers) exist, both
// textures are uploaded, and hybrid's variants come from the workers. Each key's frame is
// drawn in the state after every key of the sequence so far.
TEST_F(SpecializedVsUber, AfterWarmUpNoKeyBuildsOnTheMainThread) {
    for (Shading shading : {Shading::Hybrid, Shading::Uber}) {
        Headless h;
        RendererOptions ro;
        ro.shading = shading;
        ro.warmDraws = true;
        ContextOptions o = contextOptionsFromEnvironment({});
        o.validate = true;
        createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
        State s;
        s.width = 96;
        s.height = 64;
        const WarmUpReport w = warmUp(h.renderer, s);
        EXPECT_GT(w.frames, 0) << "no off-screen first draw on a CPU device";
        EXPECT_EQ(h.renderer.textures.size(), 2u) << "both textures are uploaded before the first key";
        const int builds = h.renderer.modelPipelines.mainThreadBuilds;
        const size_t textures = h.renderer.textures.size(), meshes = h.renderer.meshes.size();
        for (const char* key : {"x", "i", "g", "g", "i", "t", "o", "o", "g", "i", "i", "r", "s", "n", "t", "c",
                                "p", "m", "m", "i", "o", "t", "g", "x"}) {
            s = withKeys(s, key);
            renderFrame(h, s);
            warmNextVariant(h.renderer);
            EXPECT_EQ(h.renderer.modelPipelines.mainThreadBuilds, builds)
                << "key " << key << " made a pipeline on the main thread (shading "
                << (shading == Shading::Uber ? "uber" : "hybrid") << ")";
        }
        EXPECT_EQ(h.renderer.textures.size(), textures);
        EXPECT_EQ(h.renderer.meshes.size(), meshes) << "a key made a mesh on its frame";
        destroyHeadless(h);
        EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
    }
}

// The variant cache is bounded: past maxVariants the least recently drawn variant goes (über
// stays), it is destroyed only frames later, and drawn again it comes back the way it came
// first: über meanwhile, a worker, an off-screen first draw.
TEST_F(SpecializedVsUber, BackFacesLastChangesNoSurfacePixel) {
    Headless all;
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.cullHiddenBackFaces = false;
    createHeadless(all, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    size_t silhouette = 0;
    int compared = 0;
    for (int model = 0; model < ModelCount; ++model)
        for (int illumination : {Lambert, Gouraud, Phong})
            for (int view = 0; view < 3; ++view) {
                const bool perspective = view > 0;
                State s = comparisonState(model, 200, 150);
                s.theta = 35;
                s.phi = 25;
                s.perspective = perspective;
                if (view == 2) s.nearPlane = 29.0f;  // through the model: its inside shows
                s.varsUnif.typeIllumination = illumination;
                const FrameRGBA8 culled = renderFrame(gpu8(), s), drawn = renderFrame(all, s);
                const OracleImage oracle = renderOracle(s, makeModelMesh(model, 0));
                size_t inside = 0;
                for (size_t i = 0; i < culled.rgba.size() / 4; ++i)
                    if (std::memcmp(&culled.rgba[i * 4], &drawn.rgba[i * 4], 4) != 0)
                        ++(oracle.edge[i] ? silhouette : inside);
                EXPECT_EQ(inside, 0u) << modelName(model) << " " << describe(effectsOf(s))
                                      << (view == 0 ? " orthographic" : view == 1 ? " perspective" : " cut by the near plane");
                ++compared;
            }
    destroyHeadless(all);
    std::printf("%d frames compared, %zu silhouette pixels differ\n", compared, silhouette);
    EXPECT_EQ(compared, ModelCount * 9);
    EXPECT_EQ(all.ctx.log->errors.load() + all.ctx.log->warnings.load(), 0);
}

TEST_F(SpecializedVsUber, PipelineCacheHeaderIsChecked) {
    const Context& ctx = gpu8().ctx;
    VkPipelineCacheHeaderVersionOne header{};
    header.headerSize = sizeof header;
    header.headerVersion = VK_PIPELINE_CACHE_HEADER_VERSION_ONE;
    header.vendorID = ctx.properties.vendorID;
    header.deviceID = ctx.properties.deviceID;
    std::memcpy(header.pipelineCacheUUID, ctx.properties.pipelineCacheUUID, VK_UUID_SIZE);
    const std::string good(reinterpret_cast<const char*>(&header), sizeof header);
    EXPECT_EQ(pipelineCacheProblem(ctx, good), "");
    EXPECT_NE(pipelineCacheProblem(ctx, good.substr(0, 10)).find("truncated"), std::string::npos);
    VkPipelineCacheHeaderVersionOne foreign = header;
    foreign.vendorID ^= 1;
    EXPECT_NE(pipelineCacheProblem(ctx, std::string(reinterpret_cast<const char*>(&foreign), sizeof foreign)).find("another device"), std::string::npos);
    foreign = header;
    foreign.pipelineCacheUUID[3] ^= 0x40;
    EXPECT_NE(pipelineCacheProblem(ctx, std::string(reinterpret_cast<const char*>(&foreign), sizeof foreign)).find("another driver"), std::string::npos);
    foreign = header;
    foreign.headerSize = 1000;
    EXPECT_NE(pipelineCacheProblem(ctx, std::string(reinterpret_cast<const char*>(&foreign), sizeof foreign)).find("corrupt"), std::string::npos);
}

}  // namespace
}  // namespace tp3::test
