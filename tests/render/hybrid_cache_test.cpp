// Hybrid shading's bounded variant cache, its anticipation and key v's reload: the variants
// kept stay within the bound, the ones made ahead never evict the frame's own, no pipeline in
// flight is destroyed, and a reload or a failed build leaves the frames drawing.
#include <chrono>
#include <filesystem>
#include <future>
#include <set>
#include "../platform.h"
#include "compare.h"
#include "controls/controls.h"
#include "gpu/check.h"
#include "gpu/shaders.h"
#include "gpu_fixture.h"
#include "hybrid_fixture.h"
#include "render/anticipation.h"
#include "render/first_draws.h"
#include "render/pass_shape.h"
#include "render/shader_sets.h"
#include "scene/shapes.h"

namespace tp3::test {
namespace {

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

// A variant this machine has never drawn costs a compile at its first draw (40-150 ms on
// llvmpipe), whatever the last first draws cost: anticipation leaves it to a still scene
// where the idle time holds only a cheap one, and takes it there once it has been drawn before
// (render/drawn_before.h). What was drawn is kept across runs, beside the pipeline cache.
TEST_F(SpecializedVsUber, AnticipationWaitsForStillTimeForAVariantNeverDrawnHere) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("tp3-first-draws-" + std::to_string(test::processId()));
    std::filesystem::remove_all(dir);
    const State s = smallGouraud();
    std::vector<PipelineKey> made;
    {
        Headless h;
        RendererOptions ro;
        ro.shading = Shading::Hybrid;
        ro.warmDraws = true;
        ro.pipelineCachePath = (dir / "tp3" / "pipeline-cache.bin").string();
        ContextOptions o = contextOptionsFromEnvironment({});
        o.validate = true;
        createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
        ModelPipelines& m = h.renderer.modelPipelines;
        drawUntilSwitched(h, s);
        const PipelineKey own = variantKeysOf(h.renderer, s).at(0);
        EXPECT_TRUE(wasDrawnBefore(h.renderer.drawnBefore, own)) << "its off-screen first draw was not noted";
        h.renderer.warmDrawSeconds = 0.0;  // the last first draws were cheap
        const int warmFrames = h.renderer.warmFrames;
        anticipateAll(h, s, 0.02, false);
        EXPECT_EQ(h.renderer.warmFrames, warmFrames) << "a never-drawn variant first drawn in 20 ms of idle time";
        ASSERT_FALSE(m.created.empty()) << "the workers did not build ahead";
        for (const auto& [key, created] : m.created) {
            EXPECT_GE(firstDrawSeconds(h.renderer, {key}), kColdFirstDrawSeconds) << describe(key);
            noteDrawn(h.renderer.drawnBefore, key);
            made.push_back(key);
            EXPECT_EQ(firstDrawSeconds(h.renderer, {key}), 0.0) << describe(key);
        }
        EXPECT_TRUE(anticipateStep(h.renderer, s, 0.02, false));
        EXPECT_EQ(h.renderer.warmFrames, warmFrames + 1) << "one drawn before was not first drawn";
        anticipateAll(h, s, 0.0, true);  // still: every one
        EXPECT_TRUE(m.created.empty());
        destroyHeadless(h);
        EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
    }
    Headless next;
    RendererOptions ro;
    ro.pipelineCachePath = (dir / "tp3" / "pipeline-cache.bin").string();
    createHeadless(next, contextOptionsFromEnvironment({}), VK_FORMAT_R8G8B8A8_UNORM, ro);
    EXPECT_TRUE(wasDrawnBefore(next.renderer.drawnBefore, variantKeysOf(next.renderer, s).at(0)));
    for (const PipelineKey& k : made) EXPECT_TRUE(wasDrawnBefore(next.renderer.drawnBefore, k)) << describe(k);
    destroyHeadless(next);
    std::filesystem::remove_all(dir);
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

// The soak's memory readings (bench/window/soak.cpp): retiring keeps the frame's own variants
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
    h.renderer.modelPipelines.settings.beforeBuild = [doomed](const PipelineKey& key) {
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

}  // namespace
}  // namespace tp3::test
