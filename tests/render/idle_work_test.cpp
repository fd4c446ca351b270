// Review F1-F7 (shared/REVIEW.md at 6abfffa): what the window prepares in its idle time
// (anticipation, off-screen first draws, idle-priority workers) keeps the older promises: a
// texture that cannot be loaded never ends it, the variant bound holds while the scene moves,
// nothing a frame, a reload or the exit needs waits for idle-priority work.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>
#include "../platform.h"
#include "controls/controls.h"
#include "gpu_fixture.h"
#include "hybrid_fixture.h"
#include "io/texture_io.h"
#include "render/anticipation.h"
#include "render/first_draws.h"
#include "render/pass_shape.h"
#include "render/scene_resources.h"
#include "render/shader_sets.h"

namespace tp3::test {
namespace {

bool anyLogged(const Headless& h) { return h.ctx.log->errors.load() + h.ctx.log->warnings.load() > 0; }

// Every variant pipeline alive that the bound counts: ready (drawn or first drawn) and made
// ahead, waiting for a first draw.
size_t variantsAlive(const ModelPipelines& m) { return m.lastDrawn.size() + m.created.size(); }

// TP3_TEXTURE_DIR pointed at a folder with a good checkerboard and a truncated die for the
// test's life.
class TruncatedDie {
public:
    TruncatedDie() {
        const std::string source = textureDirectory();
        dir_ = std::filesystem::temp_directory_path() / ("tp3-truncated-die-" + std::to_string(processId()));
        std::filesystem::create_directories(dir_);
        std::filesystem::copy_file(source + "/echiquier.png", dir_ / "echiquier.png",
                                   std::filesystem::copy_options::overwrite_existing);
        std::ifstream in(source + "/de.png", std::ios::binary);
        std::string head(300, '\0');
        in.read(head.data(), std::streamsize(head.size()));
        std::ofstream(dir_ / "de.png", std::ios::binary).write(head.data(), in.gcount());
        setEnv("TP3_TEXTURE_DIR", dir_.string());
    }
    ~TruncatedDie() {
        unsetEnv("TP3_TEXTURE_DIR");
        std::filesystem::remove_all(dir_);
    }

private:
    std::filesystem::path dir_;
};

// F1: the neighbour state of key t needs the die; a file that cannot be decoded is passed
// over by anticipation (as by the start-up's warm draws), and key t still refuses with its
// message, the state left as it was.
TEST(IdleWork, AnticipationPassesOverATextureThatCannotBeLoaded) {
    TruncatedDie die;
    Headless h;
    createBoundedHybrid(h, kDefaultMaxVariants);
    const State s = smallGouraud();
    drawUntilSwitched(h, s);
    int steps = 0;
    EXPECT_NO_THROW(steps = anticipateAll(h, s, 1.0, true)) << "the idle time ended on the die's file";
    EXPECT_LT(steps, 200) << "anticipation never settled";
    EXPECT_TRUE(h.renderer.refusedTextures.count(TextureDice));
    EXPECT_FALSE(h.renderer.textures.count(TextureDice));
    for (const Neighbour& n : neighbourStates(h.renderer, s, kDefaultMaxVariants))
        EXPECT_NE(n.state.varsUnif.texnumero, TextureDice) << "a neighbour that cannot be drawn";
    EXPECT_THROW(prepareTexture(h.renderer, TextureDice), TextureError) << "key t no longer refuses";
    EXPECT_NO_THROW(renderFrame(h, withKeys(s, "t t")));  // the checkerboard still loads
    destroyHeadless(h);
    EXPECT_FALSE(anyLogged(h));
}

// A worker that a busy machine gives no core: the builds made on an idle-priority thread
// (anticipated variants) block until released; the others go through. priorityAfter: the
// blocked thread's priority once released.
struct StarvedIdleWorkers {
    std::atomic<bool> released{false}, blockedOne{false}, timedOut{false};
    std::atomic<ThreadPriority> priorityAfter{ThreadPriority::Other};
    void install(ModelPipelines& m) {
        m.settings.beforeBuild = [this](const PipelineKey&) {
            if (thisThreadPriority() != ThreadPriority::Idle) return;
            blockedOne = true;
            // Bounded, so that a regression fails instead of hanging the suite.
            const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
            while (!released && std::chrono::steady_clock::now() < until)
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
            if (!released) timedOut = true;
            priorityAfter = thisThreadPriority();
        };
    }
    // An idle thread may itself wait for a core before it reaches the seam (the suite runs
    // beside other tests): bounded, so that a regression fails rather than hangs.
    void waitUntilBlocked() const {
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        while (!blockedOne && std::chrono::steady_clock::now() < until)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ASSERT_TRUE(blockedOne) << "the idle worker never reached its build";
    }
};

// Draws s until the leftover builds are reaped. Released, an idle worker still needs a core to
// finish: raised back to normal priority where the system allows it, else given time (bounded).
void drawUntilReaped(Headless& h, const State& s) {
    ModelPipelines& m = h.renderer.modelPipelines;
    (void)raiseIdleWork(m);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!m.leftovers.empty() && std::chrono::steady_clock::now() < until) {
        renderFrame(h, s);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

// F2: a variant started speculatively, then asked for by a frame, is built again at normal
// priority: the frame's variant comes while the idle one is still starved; the idle one's
// pipeline is destroyed once it finishes.
TEST(IdleWork, AVariantAFrameNeedsNeverWaitsForIdleTime) {
    StarvedIdleWorkers starved;  // before h: its workers, joined by h's teardown, use it
    Headless h;
    createBoundedHybrid(h, kDefaultMaxVariants);
    ModelPipelines& m = h.renderer.modelPipelines;
    starved.install(m);
    const State s = smallGouraud();
    drawUntilSwitched(h, s);
    ASSERT_TRUE(anticipateStep(h.renderer, s, 1.0, false)) << "no neighbour started";
    ASSERT_EQ(m.building.size(), 1u);
    const PipelineKey speculative = m.building.begin()->first;
    const auto neighbour = std::find_if(controlsTable().begin(), controlsTable().end(), [&](const KeyEntry& e) {
        const std::vector<PipelineKey> keys = variantKeysOf(h.renderer, withKeys(s, e.tokens.front()));
        return e.available && e.action == KeyAction::None && !keys.empty() && keys.front() == speculative;
    });
    ASSERT_NE(neighbour, controlsTable().end());
    const State next = withKeys(s, neighbour->tokens.front());
    starved.waitUntilBlocked();
    EXPECT_TRUE(idleWorkRunning(m));
    renderFrame(h, next);  // über, and the variant asked for
    finishBuilding(h.ctx, m);
    while (warmNextVariant(h.renderer)) {}
    EXPECT_TRUE(m.ready.count(speculative)) << "the frame's variant waited for the idle worker";
    EXPECT_FALSE(starved.timedOut) << "the frame's build waited for the idle worker";
    EXPECT_EQ(m.leftovers.size(), 1u);
    starved.released = true;
    drawUntilReaped(h, next);
    EXPECT_TRUE(m.leftovers.empty()) << "the superseded build was never reaped";
    EXPECT_FALSE(idleWorkRunning(m));
    destroyHeadless(h);
    EXPECT_FALSE(anyLogged(h)) << "a pipeline leaked or was destroyed in use";
}

// F2: key v swaps its set in without waiting for the previous set's idle-priority workers;
// they finish later with the modules they read, and nothing leaks.
TEST(IdleWork, AReloadNeverWaitsForIdleTime) {
    StarvedIdleWorkers starved;  // before h: its workers, joined by h's teardown, use it
    Headless h;
    createBoundedHybrid(h, kDefaultMaxVariants);
    starved.install(h.renderer.modelPipelines);
    const State s = smallGouraud();
    drawUntilSwitched(h, s);
    ASSERT_TRUE(anticipateStep(h.renderer, s, 1.0, false));
    starved.waitUntilBlocked();
    std::unique_ptr<ShaderSet> set = buildShaderSet(h.renderer, shaderSetRecipe(h.renderer, &s), builtShaderSpirv());
    while (warmShaderSetStep(h.renderer, *set, s)) {}
    installShaderSet(h.renderer, *set);
    EXPECT_FALSE(starved.timedOut) << "the swap waited for the idle worker";
    EXPECT_EQ(h.renderer.modelPipelines.leftovers.size(), 1u) << "the old set's worker was not handed over";
    renderFrame(h, s);
    starved.released = true;
    drawUntilReaped(h, s);
    EXPECT_TRUE(h.renderer.modelPipelines.leftovers.empty());
    destroyHeadless(h);
    EXPECT_FALSE(anyLogged(h)) << "the old modules or the late pipeline leaked";
}

// F2, the exit: an idle worker still running is raised back to normal priority where the
// system allows it (root, CAP_SYS_NICE), so the teardown's wait is bounded; where it refuses
// (unprivileged), raiseIdleWork says so and the window ends without waiting (tp3_window.cpp).
TEST(IdleWork, TheExitRaisesIdleWorkersOrSaysItCannot) {
    StarvedIdleWorkers starved;  // before h: its workers, joined by h's teardown, use it
    Headless h;
    createBoundedHybrid(h, kDefaultMaxVariants);
    ModelPipelines& m = h.renderer.modelPipelines;
    starved.install(m);
    const State s = smallGouraud();
    drawUntilSwitched(h, s);
    ASSERT_TRUE(anticipateStep(h.renderer, s, 1.0, false));
    ASSERT_TRUE(idleWorkRunning(m));
    starved.waitUntilBlocked();  // inside the build, at idle priority
    const bool raised = raiseIdleWork(m);
    starved.released = true;
    finishBuilding(h.ctx, m);
    EXPECT_EQ(starved.priorityAfter.load() == ThreadPriority::Normal, raised) << "raiseIdleWork's answer is not what the thread got";
    std::printf("idle worker raised back to normal priority: %s\n", raised ? "yes" : "no (refused here)");
    destroyHeadless(h);
    EXPECT_FALSE(anyLogged(h));
}

// F3: variants made ahead for states one key away, never first drawn (a moving heavy scene
// leaves no idle time for it), count against the bound and go when no longer one key away:
// walking through states, what is alive stays within the bound.
TEST(IdleWork, MadeAheadVariantsStayWithinTheBoundWhileTheSceneMoves) {
    Headless h;
    constexpr size_t kBound = 6;
    createBoundedHybrid(h, kBound);
    ModelPipelines& m = h.renderer.modelPipelines;
    State s = smallGouraud();
    drawUntilSwitched(h, s);
    size_t most = 0;
    for (const char* key : {"i", "r", "s", "n", "i", "r", "g", "s", "i", "n", "r", "i"}) {
        anticipateAll(h, s, 0.0, false);  // builds ahead, no time for a first draw
        most = std::max(most, variantsAlive(m));
        s = withKeys(s, key);
        drawUntilSwitched(h, s);
        most = std::max(most, variantsAlive(m));
    }
    EXPECT_LE(most, kBound) << "made-ahead variants went past the bound";
    EXPECT_GT(m.dropped, 0) << "no made-ahead variant was dropped: the walk did not test it";
    for (const auto& [key, c] : m.created)
        EXPECT_TRUE(m.pinned.count(key)) << describe(key) << " is kept though no longer one key away";
    destroyHeadless(h);
    EXPECT_FALSE(anyLogged(h));
}

// F6 (the review's repro): with the cache full of the previous state's pinned variants, the
// variant just made for the pressed key is not the one evicted.
TEST(IdleWork, AStalePinnedSetDoesNotEvictTheVariantJustMade) {
    Headless h;
    createBoundedHybrid(h, 3);
    ModelPipelines& m = h.renderer.modelPipelines;
    const State s = smallGouraud();
    drawUntilSwitched(h, s);
    ASSERT_LT(anticipateAll(h, s, 1.0, true), 200);
    ASSERT_EQ(m.lastDrawn.size(), 3u);
    const State next = withKeys(s, "s");
    const PipelineKey pressed = variantKeysOf(h.renderer, next).at(0);
    ASSERT_FALSE(m.ready.count(pressed)) << "the key's variant was anticipated: pick another key";
    renderFrame(h, next);
    finishBuilding(h.ctx, m);
    while (warmNextVariant(h.renderer)) {}
    EXPECT_TRUE(m.ready.count(pressed)) << "the pressed key's variant was evicted at once";
    EXPECT_EQ(m.evictions, 1);
    const size_t built = m.built.size();
    for (int i = 0; i < 3; ++i) {
        renderFrame(h, next);
        finishBuilding(h.ctx, m);
        while (warmNextVariant(h.renderer)) {}
    }
    EXPECT_EQ(m.built.size(), built) << "the pressed key's variant was built again";
    destroyHeadless(h);
    EXPECT_FALSE(anyLogged(h));
}

// F7: a bound below one frame's need (transparent texels draw two variants) keeps the frame's
// own rather than evicting one layer to make the other for ever.
TEST(IdleWork, ABoundBelowOneFramesNeedDoesNotRebuildForEver) {
    Headless h;
    createBoundedHybrid(h, 1);
    ModelPipelines& m = h.renderer.modelPipelines;
    const State s = withKeys(smallGouraud(), "m t o o");  // the torus: lists (a convex model blends)
    ASSERT_EQ(variantKeysOf(h.renderer, s).size(), 2u);
    for (int i = 0; i < 3; ++i) drawUntilSwitched(h, s);
    const size_t built = m.built.size(), warmed = m.warmed.size();
    const int fallbacks = m.fallbackDraws;
    for (int i = 0; i < 5; ++i) drawUntilSwitched(h, s);
    EXPECT_EQ(m.built.size(), built) << "the frame's variants are built again and again";
    EXPECT_EQ(m.warmed.size(), warmed);
    EXPECT_EQ(m.fallbackDraws, fallbacks) << "über draws a frame whose variants were made";
    // Another state: the bound applies again, the previous frame's variants go.
    drawUntilSwitched(h, smallGouraud());
    drawUntilSwitched(h, smallGouraud());
    EXPECT_EQ(m.lastDrawn.size(), 1u);
    destroyHeadless(h);
    EXPECT_FALSE(anyLogged(h));
}

// A frame that asks for a variant not ready starts its wait; the window first-draws once the
// wait is long (tools/window/pacing.h), measured from the ask, not from the last input.
TEST(IdleWork, AFramesWaitForItsVariantIsMeasuredFromTheAsk) {
    Headless h;
    createBoundedHybrid(h, kDefaultMaxVariants);
    ModelPipelines& m = h.renderer.modelPipelines;
    const State s = smallGouraud();
    EXPECT_EQ(longestWaitSeconds(m), 0.0);
    renderFrame(h, s);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    renderFrame(h, s);  // asks again: the wait goes on from the first ask
    EXPECT_GE(longestWaitSeconds(m), 0.02);
    finishBuilding(h.ctx, m);
    while (warmNextVariant(h.renderer)) {}
    EXPECT_EQ(longestWaitSeconds(m), 0.0) << "a ready variant still counted as waited for";
    destroyHeadless(h);
    EXPECT_FALSE(anyLogged(h));
}

}  // namespace
}  // namespace tp3::test
