// Issue "effects": the specialized pipelines draw exactly what the über shader draws, and a
// run builds only the variants its frames need.
#include <algorithm>
#include <chrono>
#include <future>
#include <cstdlib>
#include <cstring>
#include <set>
#include "compare.h"
#include "gpu_fixture.h"
#include "hybrid_fixture.h"
#include "gpu/check.h"
#include "gpu/pipeline_cache.h"
#include "gpu/shaders.h"
#include "render/anticipation.h"
#include "render/effects.h"
#include "scene/controls.h"
#include "compare.h"
#include "reference/oracle.h"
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

class SpecializedVsUber : public GpuTest {};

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
TEST_F(SpecializedVsUber, HybridEvictsTheLeastRecentlyDrawnAndBuildsItAgain) {
    Headless h;
    createBoundedHybrid(h, 2);
    ModelPipelines& m = h.renderer.modelPipelines;
    const State a = smallGouraud(), b = withKeys(a, "r"), c = withKeys(a, "s");
    auto variants = [&m] {
        size_t n = 0;
        for (const auto& [key, p] : m.ready) n += key.constants != kUberSpecialization;
        return n;
    };
    const size_t uber = m.ready.size();
    drawUntilSwitched(h, a);
    drawUntilSwitched(h, b);
    renderFrame(h, a);  // a drawn after b: b is now the least recently drawn
    EXPECT_EQ(variants(), 2u);
    EXPECT_EQ(m.evictions, 0);
    drawUntilSwitched(h, c);
    EXPECT_EQ(variants(), 2u) << "the bound was not kept";
    EXPECT_EQ(m.ready.size(), uber + 2) << "an über pipeline went";
    EXPECT_EQ(m.evictions, 1);
    EXPECT_TRUE(m.ready.count({specializationOf(effectsOf(a))})) << "the most recently drawn variant went";
    EXPECT_FALSE(m.ready.count({specializationOf(effectsOf(b))})) << "the least recently drawn variant stayed";
    for (int i = 0; i < 4; ++i) renderFrame(h, c);
    EXPECT_TRUE(m.retired.empty()) << "a retired variant was never destroyed";
    const int fallbacks = m.fallbackDraws, warmed = int(m.warmed.size());
    drawUntilSwitched(h, b);
    EXPECT_EQ(m.fallbackDraws, fallbacks + 1) << "über draws an evicted variant until it is back";
    EXPECT_EQ(int(m.warmed.size()), warmed + 1) << "the variant came back without its off-screen first draw";
    EXPECT_EQ(describe(m.warmed.back()), describe(PipelineKey{specializationOf(effectsOf(b))}));
    EXPECT_EQ(m.fallbackDraws, fallbacks + 1) << "the variant is not used again after its first draw";
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// In the window's idle time the variants one key away are built and first drawn off-screen
// before the key: its frame then draws with them at once (no über frame, no worker after it),
// each first drawn once, before it is used.
TEST_F(SpecializedVsUber, AnticipationReadiesTheVariantsOneKeyAway) {
    Headless h;
    createBoundedHybrid(h, kDefaultMaxVariants);
    ModelPipelines& m = h.renderer.modelPipelines;
    const State s = smallGouraud();
    drawUntilSwitched(h, s);
    const std::vector<Neighbour> neighbours = neighbourStates(h.renderer, s, kDefaultMaxVariants - 1);
    EXPECT_GE(neighbours.size(), 5u) << "i, r, s, t, n and g each draw another variant";
    ASSERT_LT(anticipateAll(h, s, 1.0, false), 200) << "anticipation never settled";
    EXPECT_TRUE(m.created.empty()) << "an anticipated variant was never first drawn";
    const int builds = m.mainThreadBuilds;
    for (const char* key : {"i", "r", "s", "t", "n", "g", "o"}) {
        const State next = withKeys(s, key);
        for (const PipelineKey& k : variantKeysOf(h.renderer, next))
            EXPECT_NE(std::find(m.warmed.begin(), m.warmed.end(), k), m.warmed.end())
                << "key " << key << ": " << describe(k) << " was not first drawn off-screen";
        const int fallbacks = m.fallbackDraws, warmed = int(m.warmed.size());
        renderFrame(h, next);
        EXPECT_EQ(m.fallbackDraws, fallbacks) << "key " << key << "'s frame was drawn by über";
        EXPECT_TRUE(m.building.empty()) << "key " << key << "'s frame started a worker";
        EXPECT_EQ(int(m.warmed.size()), warmed) << "key " << key << ": a variant first drawn twice";
        EXPECT_FALSE(warmNextVariant(h.renderer));
    }
    EXPECT_EQ(m.mainThreadBuilds, builds);
    EXPECT_EQ(m.evictions, 0);
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// An off-screen first draw holds the queue thread (llvmpipe compiles there), so anticipation
// starts one only where the time left before the next frame holds what one costs, or where
// the scene is still; its workers may run meanwhile.
TEST_F(SpecializedVsUber, AnticipationDrawsOnlyWhereTheIdleTimeHoldsIt) {
    Headless h;
    createBoundedHybrid(h, kDefaultMaxVariants);
    ModelPipelines& m = h.renderer.modelPipelines;
    const State s = smallGouraud();
    drawUntilSwitched(h, s);
    const int warmFrames = h.renderer.warmFrames;
    anticipateAll(h, s, 0.0, false);
    EXPECT_EQ(h.renderer.warmFrames, warmFrames) << "a first draw with no idle time left";
    EXPECT_FALSE(m.created.empty()) << "the workers did not build ahead";
    EXPECT_FALSE(warmNextVariant(h.renderer)) << "an anticipated variant was drawn as if a frame asked";
    anticipateAll(h, s, 0.0, true);
    EXPECT_GT(h.renderer.warmFrames, warmFrames) << "nothing first drawn while the scene is still";
    EXPECT_TRUE(m.created.empty());
    // A frame that asks for a variant made ahead but not yet first drawn makes it due at once.
    Headless g;
    createBoundedHybrid(g, kDefaultMaxVariants);
    drawUntilSwitched(g, s);
    anticipateAll(g, s, 0.0, false);
    const State next = withKeys(s, "r");
    ASSERT_TRUE(g.renderer.modelPipelines.created.count(variantKeysOf(g.renderer, next).at(0)));
    renderFrame(g, next);  // über draws it meanwhile
    EXPECT_TRUE(warmNextVariant(g.renderer)) << "the variant the frame asked for is not first drawn";
    destroyHeadless(g);
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
    EXPECT_EQ(g.ctx.log->errors.load() + g.ctx.log->warnings.load(), 0);
}

// With a small bound, anticipation fills what the cache holds beside the frame's own variant
// and stops: it never evicts what it made (or the frame's) to make the next, so it settles.
TEST_F(SpecializedVsUber, AnticipationKeepsTheBoundAndSettles) {
    Headless h;
    createBoundedHybrid(h, 3);
    ModelPipelines& m = h.renderer.modelPipelines;
    const State s = smallGouraud();
    drawUntilSwitched(h, s);
    ASSERT_LT(anticipateAll(h, s, 1.0, false), 200);
    const size_t built = m.built.size();
    EXPECT_EQ(m.lastDrawn.size(), 3u) << "the cache is not full of the frame's and its neighbours'";
    anticipateAll(h, s, 1.0, false);
    EXPECT_EQ(m.built.size(), built) << "anticipation built again what it evicted";
    EXPECT_EQ(m.evictions, 0);
    EXPECT_TRUE(m.ready.count(variantKeysOf(h.renderer, s).at(0))) << "the frame's own variant went";
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// Two frames in flight, as the swapchain path keeps them, and one variant kept for three
// effect sets drawn in turn: every frame evicts a variant the previous frame (still in flight)
// drew. The validation layer reports destroying a pipeline a pending command buffer uses.
TEST_F(SpecializedVsUber, EvictionNeverDestroysAPipelineInFlight) {
    Headless h;
    createBoundedHybrid(h, 0);  // its device and validation log; the renderer under test is r
    Renderer r;
    RendererOptions ro = h.renderer.options;
    ro.maxVariants = 1;
    createRenderer(r, h.ctx, VK_FORMAT_R8G8B8A8_UNORM, 2, ro);
    OffscreenTarget targets[2] = {createOffscreenTarget(h.ctx, {64, 48}, VK_FORMAT_R8G8B8A8_UNORM),
                                  createOffscreenTarget(h.ctx, {64, 48}, VK_FORMAT_R8G8B8A8_UNORM)};
    FrameCommands commands[2];
    for (FrameCommands& f : commands) createFrameCommands(h.ctx, f, true);
    State states[3] = {smallGouraud(), withKeys(smallGouraud(), "r"), withKeys(smallGouraud(), "s")};
    for (State& s : states) {
        s.width = 64;
        s.height = 48;
    }
    for (int frame = 0; frame < 30; ++frame) {
        const State& s = states[frame % 3];
        const FramePlan plan = prepareFrame(r, s);
        const uint32_t slot = uint32_t(frame % 2);
        FrameCommands& f = commands[slot];
        VK_CHECK(vkWaitForFences(h.ctx.device, 1, &f.done, VK_TRUE, UINT64_MAX));  // after prepare, as the swapchain path
        VkCommandBuffer cmd = beginFrameCommands(f);
        recordFrame(r, cmd, s, plan, renderTargetOf(targets[slot]), slot);
        VK_CHECK(vkEndCommandBuffer(cmd));
        VkCommandBufferSubmitInfo c{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        c.commandBuffer = cmd;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &c;
        VK_CHECK(vkResetFences(h.ctx.device, 1, &f.done));
        VK_CHECK(vkQueueSubmit2(h.ctx.queue, 1, &submit, f.done));  // not waited: in flight
        if (frame % 3 == 2) finishBuilding(h.ctx, r.modelPipelines);
        warmNextVariant(r);
    }
    EXPECT_GE(r.modelPipelines.evictions, 5) << "the test did not evict";
    VK_CHECK(vkDeviceWaitIdle(h.ctx.device));
    for (FrameCommands& f : commands) destroyFrameCommands(h.ctx, f);
    for (OffscreenTarget& t : targets) destroyOffscreenTarget(h.ctx, t);
    destroyRenderer(r);
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// The soak's memory readings (window/bench/soak.cpp): retiring keeps the frame's own variants
// and mesh and nothing else of the bounded caches (the teapot's filled-wireframe corners, drawn
// by an earlier state, go too); what was retired is destroyed once no frame can draw it, and
// the frames before and after are the same.
TEST_F(SpecializedVsUber, RetiringForAReadingKeepsOnlyTheFramesOwn) {
    Headless h;
    createBoundedHybrid(h, 12);
    ModelPipelines& m = h.renderer.modelPipelines;
    const State teapot = withKeys(smallGouraud(), "m m m g");
    ASSERT_EQ(teapot.model, Teapot);
    warmUp(h.renderer, teapot);  // every model's mesh at this tessellation kept for good
    drawUntilSwitched(h, teapot);
    renderFrame(h, withKeys(smallGouraud(), "2"));  // a mesh of another tessellation
    const MeshKey teapotKey{Teapot, teapot.tessellation, 0};
    ASSERT_TRUE(h.renderer.meshes.count(teapotKey));
    ASSERT_TRUE(h.renderer.meshes.at(teapotKey).corners.buffer) << "the teapot's wireframe is not drawn filled here";
    const State other = withKeys(smallGouraud(), "r");
    drawUntilSwitched(h, other);
    const FrameRGBA8 before = renderFrame(h, other);
    size_t variants = m.created.size();
    for (const auto& [key, p] : m.ready) variants += key.constants != kUberSpecialization;
    const size_t own = m.frameOwn.size();
    ASSERT_GT(variants, own) << "no variant besides the frame's to retire";
    const MeshUse& use = h.renderer.meshUse;
    ASSERT_TRUE(use.kept.count(teapotKey));
    ASSERT_NE(use.latest, teapotKey);
    const size_t otherMeshes = use.lastDrawn.size() - use.lastDrawn.count(use.latest);
    ASSERT_GE(otherMeshes, 1u);

    EXPECT_EQ(retireAllButTheFrames(h.renderer), int(variants - own + otherMeshes + 1));  // + the corners
    for (const auto& [key, p] : m.ready)
        EXPECT_TRUE(key.constants == kUberSpecialization || m.frameOwn.count(key)) << describe(key) << " stayed";
    EXPECT_TRUE(m.created.empty()) << "a variant made ahead stayed";
    for (const auto& [key, mesh] : h.renderer.meshes) {
        EXPECT_TRUE(use.kept.count(key) || key == use.latest) << "a mesh of another state stayed";
        EXPECT_TRUE(!mesh.corners.buffer || key == use.latestCorners) << "another mesh's corners stayed";
    }
    for (int i = 0; i < 4; ++i) EXPECT_EQ(renderFrame(h, other).rgba, before.rgba) << "frame " << i << " after";
    EXPECT_TRUE(m.retired.empty()) << "retired pipelines never destroyed";
    EXPECT_TRUE(h.renderer.meshUse.retired.empty()) << "retired corners never destroyed";
    EXPECT_EQ(m.evictions, 0) << "the retiring counted as evictions";
    drawUntilSwitched(h, teapot);  // made again where a frame asks
    ASSERT_TRUE(h.renderer.meshes.count(teapotKey));
    EXPECT_TRUE(h.renderer.meshes.at(teapotKey).corners.buffer);
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// In hybrid mode a reload builds the über pipelines only, not again every variant of
// the session (152 in the hybrid soak: the frame of the v took 7 s); the variants come back in
// the background when frames ask for them, über drawing meanwhile.
TEST_F(SpecializedVsUber, HybridReloadLeavesTheVariantsToTheWorkers) {
    Headless h;
    createHybrid(h);
    auto variants = [&h] {
        size_t n = 0;
        for (const auto& [key, p] : h.renderer.modelPipelines.ready) n += key.constants != kUberSpecialization;
        return n;
    };
    State s;
    s.width = 96;
    s.height = 64;
    for (const char* keys : {"i", "i i", "r", "t"}) {
        renderFrame(h, withKeys(s, keys));
        finishBuilding(h.ctx, h.renderer.modelPipelines);
    }
    ASSERT_EQ(variants(), 4u);
    replaceShaders(h.renderer, builtShaderSpirv());
    EXPECT_EQ(variants(), 0u) << "the reload rebuilt variants";
    const int fallbacks = h.renderer.modelPipelines.fallbackDraws;
    renderFrame(h, withKeys(s, "i"));
    EXPECT_EQ(h.renderer.modelPipelines.fallbackDraws, fallbacks + 1) << "über draws while it is rebuilt";
    finishBuilding(h.ctx, h.renderer.modelPipelines);
    EXPECT_EQ(variants(), 1u);
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// Key v in the window, hybrid: the set keeps the variants of the frame on screen, made and
// first drawn off-screen with it, so that the frames after the swap draw with them at once.
TEST_F(SpecializedVsUber, HybridReloadKeepsTheCurrentFramesVariants) {
    Headless h;
    createBoundedHybrid(h, kDefaultMaxVariants);
    ModelPipelines& m = h.renderer.modelPipelines;
    State s = withKeys(smallGouraud(), "m t o o");  // transparent texels on the torus: two variants
    drawUntilSwitched(h, s);
    drawUntilSwitched(h, withKeys(s, "r"));
    const ShaderSetRecipe recipe = shaderSetRecipe(h.renderer, &s);
    ASSERT_EQ(recipe.keep.size(), 2u);
    std::unique_ptr<ShaderSet> set = buildShaderSet(h.renderer, recipe, builtShaderSpirv());
    const int warmFrames = h.renderer.warmFrames;
    int steps = 0;
    while (warmShaderSetStep(h.renderer, *set, s)) ++steps;
    EXPECT_EQ(steps, int(warmUpStates(h.renderer, s).size()) + 1) << "the current frame was not drawn last";
    EXPECT_EQ(h.renderer.warmFrames, warmFrames + steps);
    installShaderSet(h.renderer, *set);
    for (const PipelineKey& k : recipe.keep) EXPECT_TRUE(m.ready.count(k)) << describe(k) << " went with the reload";
    EXPECT_FALSE(m.ready.count(variantKeysOf(h.renderer, withKeys(s, "r")).at(0))) << "another frame's variant was kept";
    const int fallbacks = m.fallbackDraws;
    renderFrame(h, s);
    EXPECT_EQ(m.fallbackDraws, fallbacks) << "über drew the frame after the reload";
    EXPECT_TRUE(m.building.empty());
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// Key v in the window: the new pipelines are built on another thread while frames go on with
// the old ones, first drawn off-screen one per step, and swapped in all at once; a set that
// cannot be built changes nothing.
TEST_F(SpecializedVsUber, ShaderSetBuiltAwayFromTheFramesThenSwappedIn) {
    Headless h;
    createBoundedHybrid(h, kDefaultMaxVariants);
    const State s = smallGouraud();
    drawUntilSwitched(h, s);
    const PipelineKey uberKey{};
    const VkPipeline oldUber = h.renderer.modelPipelines.ready.at(uberKey);
    auto building = std::async(std::launch::async, [&h, recipe = shaderSetRecipe(h.renderer)] {
        return buildShaderSet(h.renderer, recipe, builtShaderSpirv());
    });
    int meanwhile = 0;
    while (building.wait_for(std::chrono::seconds(0)) != std::future_status::ready && meanwhile < 1000) {
        renderFrame(h, s);  // the old pipelines draw meanwhile
        ++meanwhile;
    }
    std::unique_ptr<ShaderSet> set = building.get();
    const int warmFrames = h.renderer.warmFrames;
    size_t steps = 0;
    while (warmShaderSetStep(h.renderer, *set, s)) {
        ++steps;
        EXPECT_EQ(h.renderer.modelPipelines.ready.at(uberKey), oldUber) << "a step swapped the pipelines in";
        renderFrame(h, s);
    }
    EXPECT_EQ(steps, warmUpStates(h.renderer, s).size()) << "not every new über pipeline was first drawn";
    EXPECT_EQ(h.renderer.warmFrames, warmFrames + int(steps));
    const VkPipeline newUber = set->model.ready.at(uberKey);
    installShaderSet(h.renderer, *set);
    EXPECT_EQ(h.renderer.modelPipelines.ready.at(uberKey), newUber);
    const FrameRGBA8 after = renderFrame(h, s);
    EXPECT_FALSE(after.rgba.empty());
    // A set that cannot be made (a stage missing): nothing built, nothing changed.
    std::vector<std::vector<uint32_t>> broken = builtShaderSpirv();
    broken.pop_back();
    EXPECT_ANY_THROW(buildShaderSet(h.renderer, shaderSetRecipe(h.renderer), broken));
    EXPECT_EQ(h.renderer.modelPipelines.ready.at(uberKey), newUber);
    destroyHeadless(h);
    std::printf("%d frames drawn while the set was built, %zu first draws\n", meanwhile, steps);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// A variant whose background build fails is drawn by über from then on; later
// frames, other variants and the teardown are not affected.
TEST_F(SpecializedVsUber, HybridSurvivesAFailedBuild) {
    Headless h;
    createHybrid(h);
    const SpecializationValues doomed = specializationOf(effectsOf(withKeys(State{}, "i i")));
    h.renderer.modelPipelines.beforeBuild = [doomed](const PipelineKey& key) {
        if (key.constants == doomed) throw std::runtime_error("injected failure");
    };
    State gouraud = withKeys(State{}, "i i");
    gouraud.width = 96;
    gouraud.height = 64;
    State phong = gouraud;
    phong.varsUnif.typeIllumination = Phong;
    const FrameRGBA8 first = renderFrame(h, gouraud);
    finishBuilding(h.ctx, h.renderer.modelPipelines);
    EXPECT_EQ(h.renderer.modelPipelines.failed.size(), 1u);
    FrameRGBA8 again;
    EXPECT_NO_THROW(again = renderFrame(h, gouraud));
    EXPECT_TRUE(sameFrame(first, again, 0)) << "über keeps drawing the failed variant";
    EXPECT_NO_THROW(renderFrame(h, phong));  // another variant: built in the background
    // The teardown waits for that worker before the modules and the cache go.
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// Drawing the front faces first and the back faces only where one can show changes no surface
// pixel: every model (the teapot is open: its back faces get their own pass), lit three ways,
// turned, in both projections, and cut open by the near plane. Only silhouette pixels may
// differ, where a pixel centre lies exactly on the edge between a front and a back triangle and
// the top-left rule gave it to the back one (the oracle's edge mask holds them).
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
