// Issue "effects": the specialized pipelines draw exactly what the über shader draws, and a
// run builds only the variants its frames need.
#include <algorithm>
#include <cstring>
#include <set>
#include "compare.h"
#include "gpu_fixture.h"
#include "gpu/pipeline_cache.h"
#include "gpu/shaders.h"
#include "render/effects.h"
#include "render/warmup.h"
#include "scene/controls.h"

namespace tp3::test {
namespace {

// Every effect set the keys can reach (i, r, s, n, t, c, o), one State each, on the sphere
// (curved, so every lighting switch shows) and small so the sweep stays quick.
std::vector<State> everyEffectSet() {
    std::set<Effects> seen;
    std::vector<State> states;
    for (int illumination = 0; illumination < 3; ++illumination)
        for (int bits = 0; bits < 8; ++bits)
            for (int texture = 0; texture < 3; ++texture)
                for (int black = 0; black < 3; ++black) {
                    State s;
                    s.model = Sphere;
                    s.width = 160;
                    s.height = 120;
                    s.theta = 20;
                    s.LightSource.spotCutoff = 40;
                    s.varsUnif = {illumination, bool(bits & 1), bool(bits & 2), bool(bits & 4),
                                  texture, true, black};
                    for (bool colour : {true, false}) {
                        s.varsUnif.utiliseCouleur = colour;
                        if (seen.insert(effectsOf(s)).second) states.push_back(s);
                    }
                }
    return states;
}

TEST(Effects, CanonicalSetsAreFewerThanStates) {
    // 3 x 2 x 2 x (no texture + a texture x 2 colour uses x 3 black modes) + 3 with normals
    // shown (which texture it is changes the image, not the code).
    EXPECT_EQ(everyEffectSet().size(), 3u * 2 * 2 * 7 + 3);
}

TEST(Effects, UnusedSwitchesDoNotMakeVariants) {
    State a, b;
    b.varsUnif.afficheTexelNoir = BlackTexelTransparent;  // no texture: irrelevant
    b.varsUnif.utiliseCouleur = false;
    EXPECT_EQ(effectsOf(a), effectsOf(b));
    a.varsUnif.afficheNormales = b.varsUnif.afficheNormales = true;
    b.varsUnif.utiliseBlinn = true;  // normals shown: no lighting
    b.varsUnif.texnumero = TextureDice;
    EXPECT_EQ(effectsOf(a), effectsOf(b));
}

class SpecializedVsUber : public GpuTest {};

// Exact equality: llvmpipe folds the constants without reordering the remaining float
// operations (if a driver did reorder, 1/255 would be the bound to allow).
TEST_F(SpecializedVsUber, EveryReachableEffectSetDrawsTheSameImage) {
    int different = 0;
    for (const State& s : everyEffectSet()) {
        // The über shader is the statement's reference: expected.png, if they differ.
        const FrameRGBA8 specialized = renderFrame(gpu8(), s), uber = renderFrame(gpu8Uber(), s);
        const ::testing::AssertionResult same = sameFrame(uber, specialized, 0, describe(effectsOf(s)));
        if (!same) {
            ++different;
            ADD_FAILURE() << describe(effectsOf(s)) << ": " << same.message();
        }
    }
    EXPECT_EQ(different, 0);
}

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
    s = applyInput(applyInput(s, "i").state, "i").state;  // Lambert, then Gouraud
    renderFrame(h, s);
    s = applyInput(applyInput(s, "i").state, "x").state;  // back to Phong: already built
    renderFrame(h, s);
    s = applyInput(applyInput(applyInput(s, "t").state, "o").state, "o").state;  // transparent dice
    renderFrame(h, s);
    const std::vector<std::string> built = builtPipelines(h.renderer);
    destroyHeadless(h);
    const std::vector<std::string> expected = {
        "specialized[2,0,0,0,0,1,0]",                         // Phong
        "specialized[1,0,0,0,0,1,0]",                         // Gouraud (after i i)
        "specialized[2,0,0,0,1,1,2]+blend/back-faces",        // transparent texels: two passes
        "specialized[2,0,0,0,1,1,2]+blend/front-faces",
    };
    EXPECT_EQ(built, expected);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// Hybrid: the first frame of a new effect set draws with the über pipeline while the worker
// builds (and warms, on its own device) the variant; later frames use the variant.
TEST_F(SpecializedVsUber, HybridFallsBackThenSwitches) {
    Headless h;
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.shading = Shading::Hybrid;
    createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    setWarmup(h.renderer, makeWarmup(o, VK_FORMAT_R8G8B8A8_UNORM, h.ctx.log));
    State s;
    s.width = 96;
    s.height = 64;
    s.varsUnif.typeIllumination = Gouraud;
    const FrameRGBA8 first = renderFrame(h, s);
    EXPECT_EQ(h.renderer.modelPipelines.fallbackDraws, 1);
    finishBuilding(h.ctx, h.renderer.modelPipelines);
    const FrameRGBA8 second = renderFrame(h, s);
    EXPECT_EQ(h.renderer.modelPipelines.fallbackDraws, 1) << "the variant is used once ready";
    const std::vector<std::string> built = builtPipelines(h.renderer);
    destroyHeadless(h);
    EXPECT_TRUE(sameFrame(first, second, 0)) << "über and specialized draw the same image";
    EXPECT_NE(std::find(built.begin(), built.end(), "specialized[1,0,0,0,0,1,0]"), built.end());
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// REVIEW R1: a shader reload keeps the warm-up device, and the warm-up compiles the new shaders.
TEST_F(SpecializedVsUber, HybridReloadKeepsTheWarmupOnTheNewShaders) {
    Headless h;
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.shading = Shading::Hybrid;
    createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    std::shared_ptr<Warmup> warmup = makeWarmup(o, VK_FORMAT_R8G8B8A8_UNORM, h.ctx.log);
    setWarmup(h.renderer, warmup);
    std::vector<std::vector<uint32_t>> spirv;
    for (const std::string& name : shaderStageNames())
        spirv.push_back(readSpirv(spirvDirectory() + "/" + name + ".spv"));
    replaceShaders(h.renderer, spirv);
    EXPECT_EQ(h.renderer.modelPipelines.warm, warmup) << "the reload dropped the warm-up device";
    State s;
    s.width = 96;
    s.height = 64;
    s.varsUnif.typeIllumination = Gouraud;  // a variant not built yet: the worker warms it
    renderFrame(h, s);
    finishBuilding(h.ctx, h.renderer.modelPipelines);
    EXPECT_EQ(warmShaderGeneration(*warmup), 1) << "the warm-up drew with the build's shaders";
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// REVIEW R2: a variant whose background build fails is drawn by über from then on; later
// frames, other variants and the teardown are not affected.
TEST_F(SpecializedVsUber, HybridSurvivesAFailedBuild) {
    Headless h;
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.shading = Shading::Hybrid;
    createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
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
    EXPECT_EQ(again.rgba, first.rgba) << "über keeps drawing the failed variant";
    EXPECT_NO_THROW(renderFrame(h, phong));  // another variant: built in the background
    // The teardown waits for that worker before the modules and the cache go.
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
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
