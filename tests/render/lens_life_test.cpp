// The lens's lifetime: warmLens makes and first-draws its pipelines so that the frame that turns
// the lens on builds none, without making the lens's own images; the images go once the lens
// has not drawn for kLensIdleFrames frames, and come back, right, when it is on again.
#include "controls/controls.h"
#include "gpu_fixture.h"
#include "render/first_draws.h"

namespace tp3::test {
namespace {

void createValidated(Headless& h, bool warmDraws) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.warmDraws = warmDraws;
    createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
}

void expectSilent(Headless& h) {
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0) << "validation spoke";
}

State torus() {
    State s = withKeys(State{}, "m");
    s.width = 90;  // neither a power of two
    s.height = 60;
    return s;
}

TEST(LensLife, AfterWarmLensTurningTheLensOnBuildsNoPipeline) {
    Headless h, fresh;
    createValidated(h, true);
    createValidated(fresh, true);
    const State off = torus();
    renderFrame(h, off);
    EXPECT_TRUE(warmLens(h.renderer, off));
    EXPECT_FALSE(warmLens(h.renderer, off)) << "warmed twice";
    EXPECT_EQ(h.renderer.lens.frameColour.image, VK_NULL_HANDLE) << "warmLens made the lens's own images";
    const int builds = h.renderer.lensShaders.builds;
    EXPECT_EQ(builds, 2) << "the lens pipeline and the torus's exact one";
    for (const char* keys : {"l", "l l"}) {  // the exact surface, then the error map
        const State on = withKeys(off, keys);
        const FrameRGBA8 a = renderFrame(h, on);
        EXPECT_EQ(h.renderer.lensShaders.builds, builds) << "keys \"" << keys << "\" built a lens pipeline";
        // The counter counts: without warmLens the same frame builds them.
        const int before = fresh.renderer.lensShaders.builds;
        const FrameRGBA8 b = renderFrame(fresh, on);
        if (std::string(keys) == "l") {
            EXPECT_EQ(fresh.renderer.lensShaders.builds, before + 2);
        }
        EXPECT_TRUE(a.rgba == b.rgba) << "keys \"" << keys << "\": another image after warmLens";
        const std::optional<LensStats> sa = lensStats(h.renderer, 0), sb = lensStats(fresh.renderer, 0);
        ASSERT_TRUE(sa && sb);
        EXPECT_EQ(sa->pixels, sb->pixels);
        EXPECT_EQ(sa->maxError, sb->maxError);
    }
    destroyHeadless(fresh);
    expectSilent(fresh);
    destroyHeadless(h);
    expectSilent(h);
}

TEST(LensLife, ImagesGoWhenTheLensIsOffAndComeBackRight) {
    Headless h, fresh;
    createValidated(h, false);
    createValidated(fresh, false);
    const State off = torus(), on = withKeys(off, "l l");
    renderFrame(h, on);
    ASSERT_NE(h.renderer.lens.frameColour.image, VK_NULL_HANDLE);
    static_assert(kLensIdleFrames > 1, "more than the frames in flight here");
    for (uint64_t f = 0; f < kLensIdleFrames; ++f) {
        renderFrame(h, off);
        ASSERT_NE(h.renderer.lens.frameColour.image, VK_NULL_HANDLE) << "released " << f + 1 << " frames after";
    }
    renderFrame(h, off);
    EXPECT_EQ(h.renderer.lens.frameColour.image, VK_NULL_HANDLE) << "kept though unused";
    EXPECT_EQ(h.renderer.lens.exactColour.image, VK_NULL_HANDLE);
    const FrameRGBA8 a = renderFrame(h, on), b = renderFrame(fresh, on);
    EXPECT_TRUE(a.rgba == b.rgba) << "the lens's frame once its images are made again";
    destroyHeadless(fresh);
    expectSilent(fresh);
    destroyHeadless(h);
    expectSilent(h);
}

}  // namespace
}  // namespace tp3::test
