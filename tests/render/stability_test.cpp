// The lighting's singular points. Every case of the catalogue (stability_cases.h), with
// every illumination x specular x spot model, in a 32-bit float target: no NaN, no Inf, every
// channel in [0,1], and within 3/255 of the CPU oracle (double precision, the same limits).
// Then sweeps of each parameter across its hard value: bounded steps, no flash. Then the state
// loader's refusal of non-finite numbers and the controls' clamps.
//
// The rendering path is a test parameter (ShaderPath): the über shader and the specialized
// pipelines run the same catalogue; another path is one more value there.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include "compare.h"
#include "float_compare.h"
#include "controls/controls.h"
#include "gpu/memory.h"
#include "gpu_fixture.h"
#include "io/state_json.h"
#include "scene/shapes.h"
#include "stability_cases.h"

namespace tp3::test {
namespace {

// ---- the paths a frame can take through the shaders: the über shader of the statement's
// section 3.2 (every switch read from uniforms) and the specialized pipelines (switches folded by
// specialization constants). Both run the same lighting.glsl, so both get the same catalogue.

enum class ShaderPath { Uber, Specialized };

std::string pathName(ShaderPath p) { return p == ShaderPath::Uber ? "Uber" : "Specialized"; }

// An RGBA32F über renderer of this file's own (the shared fixture's float one is specialized);
// its validation log is checked after each test, and it is destroyed (leaks reported) at the end.
struct UberFloat {
    Headless h;
    bool made = false;
    int seenErrors = 0, seenWarnings = 0;
};
UberFloat& uberFloat() {
    static UberFloat u;
    return u;
}
Headless& gpu32fUber() {
    UberFloat& u = uberFloat();
    if (!u.made) {
        ContextOptions o = contextOptionsFromEnvironment({});
        o.validate = true;
        RendererOptions r;
        r.shading = Shading::Uber;
        createHeadless(u.h, o, VK_FORMAT_R32G32B32A32_SFLOAT, r);
        u.made = true;
    }
    return u.h;
}
void expectNoUberValidationMessages() {
    UberFloat& u = uberFloat();
    if (!u.made || !u.h.ctx.log) return;
    const int e = u.h.ctx.log->errors.load(), w = u.h.ctx.log->warnings.load();
    EXPECT_EQ(e, u.seenErrors) << "the validation layer reported errors (see stderr)";
    EXPECT_EQ(w, u.seenWarnings) << "the validation layer reported warnings (see stderr)";
    u.seenErrors = e;
    u.seenWarnings = w;
}
struct UberFloatTeardown : ::testing::Environment {
    void TearDown() override {
        UberFloat& u = uberFloat();
        if (!u.made) return;
        std::shared_ptr<ValidationLog> log = u.h.ctx.log;
        destroyHeadless(u.h);
        u.made = false;
        if (log) {
            EXPECT_EQ(log->errors.load(), u.seenErrors)
                << "validation errors at destruction, e.g. leaks";
            EXPECT_EQ(log->warnings.load(), u.seenWarnings) << "validation warnings at destruction";
        }
    }
};
const auto* kUberFloatTeardown = ::testing::AddGlobalTestEnvironment(new UberFloatTeardown);

Headless& headlessFor(ShaderPath path) {
    return path == ShaderPath::Uber ? gpu32fUber() : gpu32f();
}

FrameRGBA32F renderWith(ShaderPath path, const State& s) {
    return renderFrameFloat(headlessFor(path), s);
}

const auto kPaths = ::testing::Values(ShaderPath::Uber, ShaderPath::Specialized);

// Every rendering test of this file: validation of both renderers checked after the body.
class StabilityTest : public GpuTest {
protected:
    void TearDown() override {
        GpuTest::TearDown();
        expectNoUberValidationMessages();
    }
};

// ---- test-only meshes: the renderer caches each model's mesh under (model, tessellation,
// texnumero); no state has a negative tessellation, so a mesh uploaded under one is what the
// renderer draws for a state carrying that key. The renderer frees it with its cache.

State withCustomMesh(ShaderPath path, const State& s, const std::string& id, const Mesh& mesh) {
    static std::map<std::string, int> keys;
    const int tessellation = keys.try_emplace(id, -1 - int(keys.size())).first->second;
    Headless& h = headlessFor(path);
    const auto key = std::make_tuple(int(s.model), tessellation, 0);
    if (!h.renderer.meshes.count(key)) {
        GpuMesh m;
        m.vertices =
            createBufferWithData(h.ctx, mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex),
                                 VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        m.indices =
            createBufferWithData(h.ctx, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t),
                                 VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
        m.count = uint32_t(mesh.indices.size());
        h.renderer.meshes[key] = m;
    }
    State g = s;
    g.tessellation = tessellation;
    return g;
}

Mesh meshOf(const State& s) { return makeModelMesh(s.model, s.tessellation, s.varsUnif.texnumero); }

// ---- the lighting models

struct Models {
    int illumination;
    bool blinn, direct;
};

std::vector<Models> allModels() {
    std::vector<Models> m;
    for (int illumination : {Lambert, Gouraud, Phong})
        for (bool blinn : {false, true})
            for (bool direct : {false, true}) m.push_back({illumination, blinn, direct});
    return m;
}

State withModels(State s, const Models& m) {
    s.varsUnif.typeIllumination = m.illumination;
    s.varsUnif.utiliseBlinn = m.blinn;
    s.varsUnif.utiliseDirect = m.direct;
    return s;
}

std::string describe(const State& s) {
    const char* illum[] = {"Lambert", "Gouraud", "Phong"};
    return std::string(illum[s.varsUnif.typeIllumination]) +
           (s.varsUnif.utiliseBlinn ? "/Blinn" : "/PhongSpec") +
           (s.varsUnif.utiliseDirect ? "/Direct3D" : "/OpenGL") +
           (s.perspective ? "/persp" : "/ortho");
}

// ---- the float frame against the oracle: float_compare.h

// ---- the catalogue

using CaseParam = std::tuple<ShaderPath, std::string>;  // path, catalogue group

class HardCases : public StabilityTest, public ::testing::WithParamInterface<CaseParam> {};

// The state as the GPU gets it: the case's mesh in place of the model's.
State gpuState(ShaderPath path, const HardCase& c, const State& s) {
    return c.mesh ? withCustomMesh(path, s, c.name, *c.mesh) : s;
}

// Every case of the group, every model, in both projections unless the case fixes one.
TEST_P(HardCases, FiniteInRangeAndAtTheLimit) {
    const auto& [path, group] = GetParam();
    static const std::vector<HardCase> cases = hardCases();
    int tested = 0;
    for (const HardCase& c : cases) {
        if (c.group != group) continue;
        ++tested;
        const Mesh mesh = c.mesh ? *c.mesh : meshOf(c.state);
        std::vector<bool> projections = {c.state.perspective};
        if (c.bothProjections) projections = {false, true};
        std::ostringstream failures;
        int runs = 0, failed = 0;
        for (bool perspective : projections)
            for (const Models& m : allModels()) {
                State s = withModels(c.state, m);
                s.perspective = perspective;
                const FrameRGBA32F frame = renderWith(path, gpuState(path, c, s));
                const OracleImage oracle = renderOracle(s, mesh);
                const FloatComparison cmp = compareFloat(frame, oracle);
                const std::string extra = c.extra ? c.extra(s, frame.rgba) : "";
                ++runs;
                if (!cmp.ok(size_t(s.width) * s.height / 2) || !extra.empty()) {
                    ++failed;
                    const std::vector<bool> edges = edgesOf(oracle);
                    failures << "\n  " << describe(s) << ": " << cmp.summary()
                             << (extra.empty() ? "" : "; ") << extra << "; "
                             << saveFailedComparison(toImage(oracle), toImage(frame),
                                                     c.name + "_" + describe(s), &edges);
                }
            }
        EXPECT_EQ(failed, 0) << c.name << " (" << pathName(path) << "), expected: " << c.expectation
                             << "\n"
                             << failed << " of " << runs << " runs failed:" << failures.str();
    }
    EXPECT_GT(tested, 0) << "no case in group " << group;
}

std::string caseParamName(const ::testing::TestParamInfo<CaseParam>& info) {
    return pathName(std::get<0>(info.param)) + "_" + std::get<1>(info.param);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, HardCases,
                         ::testing::Combine(kPaths, ::testing::ValuesIn(hardCaseGroups())),
                         caseParamName);

// A zero spot direction puts every point 90 degrees off the axis (the 30-degree cone lights
// nothing, as an empty one), and a direction's length never matters: the frames are those of
// the unit direction.
class SpotDirectionLength : public StabilityTest,
                            public ::testing::WithParamInterface<ShaderPath> {};

TEST_P(SpotDirectionLength, ZeroLightsNothingAndScaleDoesNotMatter) {
    const ShaderPath path = GetParam();
    for (const Models& m : allModels()) {
        State s = withModels(comparisonState(Cube, kCaseWidth, kCaseHeight), m);
        s.LightSource.position = glm::vec4(0, 0, 15, 1);
        s.LightSource.spotCutoff = 30;
        auto frameWith = [&](const glm::vec3& d) {
            State t = s;
            t.LightSource.spotDirection = d;
            return renderWith(path, t).rgba;
        };
        auto worstDifference = [](const std::vector<float>& a, const std::vector<float>& b) {
            float worst = 0;
            for (size_t i = 0; i < a.size(); ++i)
                worst =
                    std::max(worst, std::isfinite(a[i] - b[i]) ? std::abs(a[i] - b[i]) : INFINITY);
            return worst;
        };
        State empty = s;
        empty.LightSource.spotCutoff = 0;
        EXPECT_EQ(worstDifference(frameWith(glm::vec3(0)), renderWith(path, empty).rgba), 0.0f)
            << describe(s) << ": a zero direction does not put every point 90 degrees off the axis";
        const glm::vec3 d(-1, -0.5f, -4);
        const std::vector<float> unit = frameWith(glm::normalize(d));
        for (float scale : {1e-30f, 1e-19f, 1e19f, 1e30f})
            EXPECT_LE(worstDifference(unit, frameWith(scale * d)), 1e-5f)
                << describe(s) << ": direction x" << scale;
    }
}

INSTANTIATE_TEST_SUITE_P(Paths, SpotDirectionLength, kPaths,
                         [](const auto& info) { return pathName(info.param); });

// ---- continuity: a parameter swept in fine steps across its hard value

struct Sweep {
    std::string name, expectation;
    State base;
    std::optional<Mesh> mesh;
    std::vector<double> values;
    std::function<void(State&, double)> set;
    // Each step may change the frame by at most this fraction of the sweep's brightest frame's
    // energy (sum of r+g+b over the object). With `flip`, the parameter passes through a value
    // where the image turns over (a direction through zero): the bound is the change from one
    // side to the other, and the value in between must not go beyond it.
    double maxStep = 0;
    bool flip = false;
};

// Sweeps render 12 x 41 frames each: smaller frames, the energy needs no detail.
constexpr int kSweepWidth = 96, kSweepHeight = 72;

std::vector<double> steps(double from, double to, int n) {
    std::vector<double> v;
    for (int i = 0; i <= n; ++i) v.push_back(from + (to - from) * i / n);
    return v;
}

State sweepBase(int model) {
    State s = comparisonState(model, kSweepWidth, kSweepHeight);
    s.background = glm::vec4(0, 0, 0, 1);
    return s;
}

// A 24 x 24 grid in the cube's front-face plane (z = 5): Gouraud sees what the cube's two
// triangles per face would hide.
State gridSweepBase() {
    State s = sweepBase(Sphere);
    s.modelScale = 1;
    return s;
}

std::vector<Sweep> sweeps() {
    std::vector<Sweep> v;
    const Mesh grid = flatGrid(24, 5, 5, glm::vec3(0, 0, 1));
    {
        Sweep w{"Cutoff_0_to_2deg", "the spot grows from nothing, no flash at 0 degrees",
                gridSweepBase()};
        w.mesh = grid;
        w.base.LightSource.position = glm::vec4(0, 0, 105, 1);
        w.base.LightSource.spotDirection = glm::vec3(0, 0, -1);
        w.values = steps(0, 2, 40);
        w.set = [](State& s, double x) { s.LightSource.spotCutoff = float(x); };
        w.maxStep = 0.2;  // the disc grows with the cutoff squared: 8% in the last step
        v.push_back(w);
    }
    {
        Sweep w{"SpotExponent_0_to_1", "the cone dims smoothly from uniform", gridSweepBase()};
        w.mesh = grid;
        w.base.LightSource.position = glm::vec4(0, 0, 15, 1);
        w.base.LightSource.spotDirection = glm::vec3(0, 0, -1);
        w.base.LightSource.spotCutoff = 30;
        w.values = steps(0, 1, 40);
        w.set = [](State& s, double x) { s.LightSource.spotExponent = float(x); };
        w.maxStep = 0.05;  // cos^c changes by 0.4% at most per step
        v.push_back(w);
    }
    {
        Sweep w{"Shininess_0_to_1", "the highlight narrows smoothly from its exponent-0 limit",
                sweepBase(Sphere)};
        w.base.LightSource.position = glm::vec4(2, 3, 28, 1);
        w.base.LightSource.spotDirection = glm::vec3(0, 0, -1);
        w.base.LightSource.spotCutoff = 30;
        w.values = steps(0, 1, 40);
        w.set = [](State& s, double x) { s.FrontMaterial.shininess = float(x); };
        w.maxStep = 0.05;  // x^s changes by 0.4% at most per step (0^0 = 1 made it 24%)
        v.push_back(w);
    }
    {
        Sweep w{"LightAcrossSurface", "the light passes through the face's plane: light fades in",
                gridSweepBase()};
        w.mesh = grid;
        w.base.LightSource.spotDirection = glm::vec3(0, 0, -1);
        w.base.LightSource.spotCutoff = 60;
        w.values = steps(-0.5, 0.5, 40);  // the middle one is exactly 0
        w.set = [](State& s, double h) {
            s.LightSource.position = glm::vec4(1.3f, -0.7f, float(5 + h), 1);
        };
        w.maxStep = 0.3;  // the lit disc grows with h^2: 14% in the last step
        v.push_back(w);
    }
    {
        Sweep w{"SpotDirectionThroughZero",
                "the spot axis turns over through the zero vector, where every point is 90 degrees "
                "off it",
                gridSweepBase()};
        w.mesh = grid;
        w.base.LightSource.position = glm::vec4(0, 0, 15, 1);
        w.base.LightSource.spotCutoff = 80;
        w.values = steps(-1, 1, 40);  // the middle one is exactly 0
        w.set = [](State& s, double t) { s.LightSource.spotDirection = glm::vec3(float(t), 0, 0); };
        w.flip = true;
        v.push_back(w);
    }
    return v;
}

struct FrameStats {
    double energy = 0, maxValue = 0, minValue = 1;
};

// One sweep, every model.
void checkSweep(ShaderPath path, const Sweep& w) {
    const Mesh mesh = w.mesh ? *w.mesh : meshOf(w.base);
    // The object's pixels: the geometry does not change along a sweep.
    const OracleImage shape = renderOracle(w.base, mesh);
    std::vector<size_t> object;
    for (size_t i = 0; i < shape.covered.size(); ++i)
        if (shape.covered[i] && !shape.edge[i]) object.push_back(i);
    if (object.size() < 500) {
        ADD_FAILURE() << w.name << ": the object covers only " << object.size() << " pixels";
        return;
    }

    double worstRatio = 0;
    std::string worstAt;
    bool anyContent = false;
    for (const Models& m : allModels()) {
        std::vector<std::vector<float>> frames;
        std::vector<FrameStats> stats;
        for (double x : w.values) {
            State s = withModels(w.base, m);
            w.set(s, x);
            FrameRGBA32F f =
                renderWith(path, w.mesh ? withCustomMesh(path, s, "sweep_" + w.name, mesh) : s);
            FloatComparison values;
            scanValues(f, values);
            EXPECT_EQ(values.nonFinite + values.outOfRange, 0u)
                << w.name << " " << describe(s) << " at " << x << ": " << values.summary();
            FrameStats st;
            for (size_t i : object)
                for (int k = 0; k < 3; ++k) {
                    const double c = f.rgba[i * 4 + k];
                    st.energy += c;
                    st.maxValue = std::max(st.maxValue, c);
                    st.minValue = std::min(st.minValue, c);
                }
            frames.push_back(std::move(f.rgba));
            stats.push_back(st);
        }
        auto difference = [&](size_t a, size_t b) {
            double d = 0;
            for (size_t i : object)
                for (int k = 0; k < 3; ++k)
                    d += std::abs(double(frames[a][i * 4 + k]) - frames[b][i * 4 + k]);
            return d;
        };
        double peak = 0;
        for (const FrameStats& st : stats) peak = std::max(peak, st.energy);
        if (peak < 1.0) continue;  // nothing lit in this model (e.g. Gouraud misses a tiny cone)
        anyContent = true;
        const size_t n = frames.size(), mid = n / 2;
        // The allowed step: a fraction of the peak, or with a flip the change across it.
        double bound = w.maxStep * peak;
        if (w.flip) bound = difference(mid - 1, mid + 1) + 0.05 * peak;
        const std::string where = w.name + " " + describe(withModels(w.base, m));
        for (size_t i = 1; i < n; ++i) {
            const double d = difference(i - 1, i);
            if (d / peak > worstRatio) {
                worstRatio = d / peak;
                std::ostringstream at;
                at << describe(withModels(w.base, m)) << " between " << w.values[i - 1] << " and "
                   << w.values[i];
                worstAt = at.str();
            }
            EXPECT_LE(d, bound) << where << ": the step from " << w.values[i - 1] << " to "
                                << w.values[i] << " changes " << 100 * d / peak
                                << "% of the peak energy (bound " << 100 * bound / peak << "%)";
        }
        // A flash: one frame all black, or all white, between two that are not. Through a flip
        // the two sides light disjoint regions (cones about u and -u), so the frame in between
        // must instead stay pointwise within their envelope (black is their minimum).
        constexpr double kDark = 0.5 / 255, kBright = 1 - 0.5 / 255;
        for (size_t i = 1; i + 1 < n; ++i) {
            if (w.flip && i == mid) continue;
            auto black = [&](size_t k) { return stats[k].maxValue < kDark; };
            auto white = [&](size_t k) { return stats[k].minValue > kBright; };
            EXPECT_FALSE(black(i) && !black(i - 1) && !black(i + 1))
                << where << ": all black at " << w.values[i];
            EXPECT_FALSE(white(i) && !white(i - 1) && !white(i + 1))
                << where << ": all white at " << w.values[i];
        }
        if (w.flip) {
            size_t outside = 0;
            for (size_t i : object)
                for (int k = 0; k < 3; ++k) {
                    const float a = frames[mid - 1][i * 4 + k], b = frames[mid + 1][i * 4 + k],
                                c = frames[mid][i * 4 + k];
                    outside += c < std::min(a, b) - 1.0f / 255 || c > std::max(a, b) + 1.0f / 255;
                }
            EXPECT_EQ(outside, 0u) << where << ": at " << w.values[mid]
                                   << " the frame leaves the envelope of its two neighbours";
        }
    }
    EXPECT_TRUE(anyContent) << w.name << ": no model lit anything, the sweep tests nothing";
    std::printf("[continuity] %s %s: largest step %.1f%% of the peak energy (%s)\n",
                pathName(path).c_str(), w.name.c_str(), 100 * worstRatio, worstAt.c_str());
}

class Continuity : public StabilityTest, public ::testing::WithParamInterface<ShaderPath> {};

TEST_P(Continuity, BoundedStepsNoFlash) {
    for (const Sweep& w : sweeps()) {
        SCOPED_TRACE(w.name + ": " + w.expectation);
        checkSweep(GetParam(), w);
    }
}

INSTANTIATE_TEST_SUITE_P(Sweeps, Continuity, kPaths,
                         [](const auto& info) { return pathName(info.param); });

// ---- the controls (the state loader's refusals: tests/unit/stability_loader_test.cpp)

// The controls clamp: held keys and big wheel turns stay in range, and what they reach renders
// finite and in [0,1].
class StabilityControls : public StabilityTest, public ::testing::WithParamInterface<ShaderPath> {};

TEST_P(StabilityControls, ClampsHoldAndTheirEndsRender) {
    struct Held {
        const char* token;
        int times;
    };
    const Held held[] = {{"z", 60},   {"a", 60},   {"e", 400},         {"d", 400},
                         {"u", 2000}, {"j", 2000}, {"WHEEL:-1000", 1}, {"WHEEL:1000", 1}};
    for (const Held& h : held) {
        State s = comparisonState(Sphere, kCaseWidth, kCaseHeight);
        for (int i = 0; i < h.times; ++i) s = applyInput(s, h.token).state;
        EXPECT_NO_THROW(validateState(s)) << h.token;
        const LightSourceParameters& l = s.LightSource;
        EXPECT_TRUE(l.spotCutoff >= 0 && l.spotCutoff <= 90)
            << h.token << ": cutoff " << l.spotCutoff;
        EXPECT_TRUE(l.spotExponent >= 0 && l.spotExponent <= 89)
            << h.token << ": exponent " << l.spotExponent;
        EXPECT_TRUE(s.FrontMaterial.shininess >= 1e-3f && s.FrontMaterial.shininess <= 1e4f)
            << h.token << ": shininess " << s.FrontMaterial.shininess;
        for (const Models& m : allModels()) {
            FloatComparison c;
            scanValues(renderWith(GetParam(), withModels(s, m)), c);
            EXPECT_EQ(c.nonFinite + c.outOfRange, 0u)
                << h.token << " " << describe(withModels(s, m)) << ": " << c.summary();
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Paths, StabilityControls, kPaths,
                         [](const auto& info) { return pathName(info.param); });

}  // namespace
}  // namespace tp3::test
