// Issue "effects": the specialized pipelines draw exactly what the über shader draws, and a
// run builds only the variants its frames need.
#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <unistd.h>
#include "compare.h"
#include "gpu_fixture.h"
#include "gpu/pipeline_cache.h"
#include "gpu/shaders.h"
#include "render/effects.h"
#include "render/warmup.h"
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

// A headless renderer in hybrid mode with validation on; returns its context options (for a
// warm-up device made alike).
ContextOptions createHybrid(Headless& h) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.shading = Shading::Hybrid;
    createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    return o;
}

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
    s = withKeys(s, "t o o");  // transparent dice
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
// builds (and warms, on its own device) the variant; later frames use the variant.
TEST_F(SpecializedVsUber, HybridFallsBackThenSwitches) {
    Headless h;
    const ContextOptions o = createHybrid(h);
    setWarmup(h.renderer, makeWarmup(h.ctx, o, VK_FORMAT_R8G8B8A8_UNORM));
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
    EXPECT_NE(std::find(built.begin(), built.end(), "specialized[1,0,0,0,0,0,1,0,1,0,0,0,0,-1]"), built.end());
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
}

// A shader reload keeps the warm-up device, and the warm-up compiles the new shaders.
TEST_F(SpecializedVsUber, HybridReloadKeepsTheWarmupOnTheNewShaders) {
    Headless h;
    const ContextOptions o = createHybrid(h);
    std::shared_ptr<Warmup> warmup = makeWarmup(h.ctx, o, VK_FORMAT_R8G8B8A8_UNORM);
    setWarmup(h.renderer, warmup);
    replaceShaders(h.renderer, builtShaderSpirv());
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

// Sets (or, with nullptr, removes) an environment variable for one test.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) saved_ = old;
        if (value) setenv(name, value, 1);
        else unsetenv(name);
    }
    ~ScopedEnv() {
        if (saved_) setenv(name_, saved_->c_str(), 1);
        else unsetenv(name_);
    }

private:
    const char* name_;
    std::optional<std::string> saved_;
};

// One hybrid run that draws s once, with a warm-up device keeping its record in record; how many
// frames the warm-up device drew, and whether the variant was used once built.
int hybridRunWarmDraws(const State& s, const std::string& record) {
    Headless h;
    const ContextOptions o = createHybrid(h);
    std::shared_ptr<Warmup> warmup = makeWarmup(h.ctx, o, VK_FORMAT_R8G8B8A8_UNORM, record);
    setWarmup(h.renderer, warmup);
    renderFrame(h, s);
    finishBuilding(h.ctx, h.renderer.modelPipelines);
    const int fallbacks = h.renderer.modelPipelines.fallbackDraws;
    renderFrame(h, s);
    EXPECT_EQ(h.renderer.modelPipelines.fallbackDraws, fallbacks) << "the variant is used once built";
    const int draws = warmDrawCount(*warmup);
    destroyHeadless(h);
    EXPECT_EQ(h.ctx.log->errors.load() + h.ctx.log->warnings.load(), 0);
    return draws;
}

State smallGouraud() {
    State s;
    s.width = 96;
    s.height = 64;
    s.varsUnif.typeIllumination = Gouraud;
    return s;
}

std::vector<std::string> fileLines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// A warm-up draw only fills Mesa's on-disk cache and takes CPU from the frames, so a
// variant is warmed once: the record (a file kept between runs) lists what was drawn, for this
// driver, these shaders and this Mesa cache, and a later run draws nothing for it (and makes no
// warm-up device) while a variant the record lacks is still warmed.
TEST_F(SpecializedVsUber, HybridWarmsEachVariantOnceAcrossRuns) {
    ScopedEnv cacheOn("MESA_SHADER_CACHE_DISABLE", nullptr);
    const std::string record = ::testing::TempDir() + "tp3-warmed-" + std::to_string(getpid()) + ".txt";
    std::filesystem::remove(record);
    const State gouraud = smallGouraud();
    EXPECT_EQ(hybridRunWarmDraws(gouraud, record), 1) << "a first run warms the variant";
    const std::vector<std::string> lines = fileLines(record);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_NE(lines[0].find("specialized[1,0,0,0,0,0,1,0,1,0,0,0,0,-1]"), std::string::npos) << lines[0];
    EXPECT_EQ(hybridRunWarmDraws(gouraud, record), 0) << "a later run warmed the variant again";
    State textured = withKeys(gouraud, "t");
    EXPECT_EQ(hybridRunWarmDraws(textured, record), 1) << "a variant the record lacks was not warmed";
    EXPECT_EQ(fileLines(record).size(), 2u);
    std::filesystem::remove(record);
}

// With Mesa's shader cache off the warm-up device cannot help the main device: it is not made,
// and the variants are still built and used.
TEST_F(SpecializedVsUber, HybridDoesNotWarmWithMesasCacheOff) {
    ScopedEnv cacheOff("MESA_SHADER_CACHE_DISABLE", "true");
    const std::string record = ::testing::TempDir() + "tp3-warmed-off-" + std::to_string(getpid()) + ".txt";
    std::filesystem::remove(record);
    const State gouraud = smallGouraud();
    EXPECT_EQ(hybridRunWarmDraws(gouraud, record), 0);
    EXPECT_FALSE(std::filesystem::exists(record));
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
