// Statement parts 1 and 2 (E1-E7): the GPU image against the CPU double-precision oracle for
// every illumination x specular x spot model, on four models, in both projections.
#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>
#include "compare.h"
#include "controls/controls.h"
#include "gpu_fixture.h"
#include "scene/shapes.h"

namespace tp3::test {
namespace {

// Turned so three faces of the cube show, with a cone wide enough to cover most of the
// object: the spot's edge, its fall-off and the highlight are all in the image.
State litScene(int model, int illumination, bool blinn, bool direct, bool perspective) {
    State s = comparisonState(model);
    s.theta = 25;
    s.phi = 15;
    s.LightSource.spotCutoff = 30;
    s.LightSource.spotExponent = 2;
    s.FrontMaterial.shininess = 20;
    s.varsUnif.typeIllumination = illumination;
    s.varsUnif.utiliseBlinn = blinn;
    s.varsUnif.utiliseDirect = direct;
    s.perspective = perspective;
    return s;
}

Mesh meshOf(const State& s) { return makeModelMesh(s.model, s.tessellation, s.varsUnif.texnumero); }

Comparison gpuAgainstOracle(const State& gpuState, const State& oracleState) {
    FrameRGBA8 gpu = renderFrame(gpu8(), gpuState);
    OracleImage oracle = renderOracle(oracleState, meshOf(oracleState));
    return compareToOracle(gpu, oracle);
}

// Worst case per model, printed at the end for the record.
std::map<std::string, double>& worstByModel() {
    static std::map<std::string, double> w;
    return w;
}
struct PrintWorst : ::testing::Environment {
    void TearDown() override {
        for (auto& [model, worst] : worstByModel())
            std::printf("[oracle] worst non-edge difference on %s: %.0f/255\n", model.c_str(), worst * 255);
    }
};
const auto* kPrintWorst = ::testing::AddGlobalTestEnvironment(new PrintWorst);

using Params = std::tuple<int, bool, bool, int, bool>;  // illumination, blinn, direct, model, persp

class OracleMatch : public GpuTest, public ::testing::WithParamInterface<Params> {};

TEST_P(OracleMatch, WithinTolerance) {
    auto [illumination, blinn, direct, model, perspective] = GetParam();
    const State s = litScene(model, illumination, blinn, direct, perspective);
    const Comparison c = gpuAgainstOracle(s, s);
    double& worst = worstByModel()[modelName(model)];
    worst = std::max(worst, c.maxDiff);
    EXPECT_TRUE(oracleMatch(c));
    EXPECT_GT(c.compared, 20000u) << "the model must fill a good part of the frame";
}

std::string paramName(const ::testing::TestParamInfo<Params>& info) {
    auto [illumination, blinn, direct, model, perspective] = info.param;
    const char* illum[] = {"E3Lambert", "E2Gouraud", "E1Phong"};
    std::string name = std::string(illum[illumination]) + (blinn ? "_E4Blinn" : "_E4PhongSpec") +
                       (direct ? "_E6Direct3D" : "_E5OpenGL") + "_" + modelName(model) +
                       (perspective ? "_persp" : "_ortho");
    for (char& ch : name)
        if (ch == ' ') ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(AllModels, OracleMatch,
                         ::testing::Combine(::testing::Values(Lambert, Gouraud, Phong),
                                            ::testing::Bool(), ::testing::Bool(),
                                            ::testing::Values(Sphere, Cube, Torus, Teapot),
                                            ::testing::Bool()),
                         paramName);

// E3 both ways: Lambert's face normal from a geometry stage or from the
// derivatives of the position, on every model, in both projections, against the oracle's face
// normal; from inside the sphere too, where the faces seen are back faces.
using LambertParams = std::tuple<bool, int, bool>;  // by derivatives, model, perspective
class LambertWays : public GpuTest, public ::testing::WithParamInterface<LambertParams> {};

TEST_P(LambertWays, MatchTheOracle) {
    auto [derivatives, model, perspective] = GetParam();
    State s = litScene(model, Lambert, false, false, perspective);
    s.lambertByDerivatives = derivatives;
    const Comparison c = gpuAgainstOracle(s, s);
    EXPECT_TRUE(oracleMatch(c));
    EXPECT_GT(c.compared, 10000u);
}

std::string lambertName(const ::testing::TestParamInfo<LambertParams>& info) {
    auto [derivatives, model, perspective] = info.param;
    std::string name = std::string(derivatives ? "derivatives_" : "geometry_") + modelName(model) +
                       (perspective ? "_persp" : "_ortho");
    for (char& ch : name)
        if (ch == ' ') ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(EveryModel, LambertWays,
                         ::testing::Combine(::testing::Bool(), ::testing::Range(0, int(ModelCount)),
                                            ::testing::Bool()),
                         lambertName);

// The camera at 0.5 from the centre of the unit sphere, the light near the centre, no cone.
void insideTheSphere(State& s) {
    s.perspective = true;
    s.cameraDistance = 0.5f;
    s.LightSource.position = {0.2f, 0.3f, 0.1f, 1};
    s.LightSource.spotCutoff = 180;
}

// Inside the sphere every face seen is a back face: both ways give it its outward normal.
class LambertInside : public GpuTest, public ::testing::WithParamInterface<bool> {};

TEST_P(LambertInside, BackFacesMatchTheOracle) {
    State s = litScene(Sphere, Lambert, false, false, true);
    insideTheSphere(s);
    s.lambertByDerivatives = GetParam();
    for (bool twoSide : {false, true}) {
        s.LightModel.twoSide = twoSide;
        const Comparison c = gpuAgainstOracle(s, s);
        EXPECT_TRUE(oracleMatch(c, twoSide ? "two-sided" : "one-sided"));
    }
}

INSTANTIATE_TEST_SUITE_P(BothWays, LambertInside, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) {
                             return std::string(info.param ? "derivatives" : "geometry");
                         });

// The inputs the default scene leaves at zero or off: each one changes the image, and the GPU
// still matches the oracle with it, under every illumination model.
struct LightingInput {
    const char* name;
    void (*set)(State&);
    void (*scene)(State&) = nullptr;  // where the input shows, before and after alike
};
const LightingInput kInputs[] = {
    {"localViewer", [](State& s) { s.LightModel.localViewer = true; }, [](State& s) { s.perspective = true; }},
    {"attenuation", [](State& s) { s.LightSource.linearAttenuation = 0.02f; s.LightSource.quadraticAttenuation = 0.002f; }},
    {"emission", [](State& s) { s.FrontMaterial.emission = {0.1f, 0.2f, 0.0f, 1}; }},
    {"lightModelAmbient", [](State& s) { s.LightModel.ambient = {0.5f, 0.5f, 0.5f, 1}; }},
    // Light from the side, shininess 1: Blinn's B.N stays positive past the terminator, so
    // only the "no specular where N.L <= 0" rule keeps the dark side dark.
    {"noSpecularPastTheTerminator", [](State& s) {
         s.LightSource.position = {40, 0, -2, 1};
         s.LightSource.spotCutoff = 180;
         s.FrontMaterial.shininess = 1;
         s.varsUnif.utiliseBlinn = true;
     }},
    // Two-sided lighting: the camera and the light inside the sphere, whose inner wall is all
    // back faces. One-sided, they are lit with the outward normal (ambient only, the light
    // behind them); two-sided, with the inward one.
    {"twoSide", [](State& s) { s.LightModel.twoSide = true; }, insideTheSphere},
};

class LightingInputs : public GpuTest, public ::testing::WithParamInterface<int> {};

TEST_P(LightingInputs, ChangeTheImageAndMatchTheOracle) {
    const LightingInput& input = kInputs[GetParam()];
    for (int illumination : {Lambert, Gouraud, Phong}) {
        State before = litScene(Sphere, illumination, false, false, false);
        if (input.scene) input.scene(before);
        State after = before;
        input.set(after);
        const Comparison c = gpuAgainstOracle(after, after);
        EXPECT_TRUE(oracleMatch(c, std::string(input.name) + " " + std::to_string(illumination)))
            << input.name << " " << illumination;
        EXPECT_FALSE(matchesOracle(gpuAgainstOracle(after, before)))
            << input.name << " " << illumination << " made no difference";
    }
}

INSTANTIATE_TEST_SUITE_P(Inputs, LightingInputs, ::testing::Range(0, int(std::size(kInputs))),
                         [](const ::testing::TestParamInfo<int>& info) {
                             return std::string(kInputs[info.param].name);
                         });

// The oracle tells the models apart on these scenes, so a GPU that computed one model in place
// of another would fail OracleMatch. Each test pins one requirement.
class ModelsDiffer : public GpuTest {};

// A coarse sphere with the spot's edge crossing big triangles: per-vertex and per-pixel differ.
State coarseSphere(int illumination) {
    State s = litScene(Sphere, illumination, false, false, false);
    s.tessellation = 8;
    return s;
}

TEST_F(ModelsDiffer, E1_PhongIsNotGouraud) {
    State phong = coarseSphere(Phong), gouraud = coarseSphere(Gouraud);
    EXPECT_TRUE(oracleMatch(gpuAgainstOracle(phong, phong)));
    EXPECT_FALSE(matchesOracle(gpuAgainstOracle(phong, gouraud)));
}

TEST_F(ModelsDiffer, E2_GouraudSpotIsPerVertex) {
    State phong = coarseSphere(Phong), gouraud = coarseSphere(Gouraud);
    EXPECT_TRUE(oracleMatch(gpuAgainstOracle(gouraud, gouraud)));
    EXPECT_FALSE(matchesOracle(gpuAgainstOracle(gouraud, phong)));
}

TEST_F(ModelsDiffer, E3_LambertHasOneNormalPerTriangle) {
    State lambert = coarseSphere(Lambert), phong = coarseSphere(Phong);
    EXPECT_TRUE(oracleMatch(gpuAgainstOracle(lambert, lambert)));
    EXPECT_FALSE(matchesOracle(gpuAgainstOracle(lambert, phong)));
}

TEST_F(ModelsDiffer, E4_BlinnIsNotPhongSpecular) {
    State blinn = litScene(Sphere, Phong, true, false, false);
    State phongSpec = litScene(Sphere, Phong, false, false, false);
    EXPECT_FALSE(matchesOracle(gpuAgainstOracle(blinn, phongSpec)));
}

TEST_F(ModelsDiffer, E5_E6_Direct3DSpotIsSofterAndWider) {
    State gl = comparisonState(Cube, 900, 600), d3d = gl;
    d3d.varsUnif.utiliseDirect = true;
    EXPECT_FALSE(matchesOracle(gpuAgainstOracle(d3d, gl)));
    // Lit pixels of the front face: the Direct3D cone reaches past delta.
    auto litCount = [](const FrameRGBA8& f) {
        size_t n = 0;
        for (size_t i = 0; i < f.rgba.size(); i += 4) n += f.rgba[i] > 8 && f.rgba[i + 1] < 100;
        return n;
    };
    // The largest step in red between neighbouring pixels inside the front face: the OpenGL
    // cone ends in a cliff, the Direct3D one in a ramp.
    auto steepest = [](const FrameRGBA8& f) {
        int step = 0;
        for (int y = 130; y < 470; ++y)
            for (int x = 280; x < 620; ++x) {
                const uint8_t* p = &f.rgba[(size_t(y) * f.width + x) * 4];
                step = std::max({step, std::abs(p[0] - p[4]), std::abs(p[0] - p[f.width * 4])});
            }
        return step;
    };
    FrameRGBA8 a = renderFrame(gpu8(), gl), b = renderFrame(gpu8(), d3d);
    EXPECT_GT(litCount(b), litCount(a) + 1000);
    EXPECT_GT(steepest(a), 100) << "the OpenGL edge is hard";
    EXPECT_LT(steepest(b), 20) << "the Direct3D edge is soft";
}

// Two-sided lighting lights the back faces with the normal reversed, and only them: seen from
// inside, the sphere's wall is lit by the light inside it; seen from outside, nothing changes.
TEST_F(ModelsDiffer, TwoSideLightsBackFacesOnly) {
    for (int illumination : {Lambert, Gouraud, Phong}) {
        State outside = litScene(Sphere, illumination, false, false, true), outsideTwo = outside;
        outsideTwo.LightModel.twoSide = true;
        EXPECT_TRUE(sameFrame(renderFrame(gpu8(), outside), renderFrame(gpu8(), outsideTwo), 0,
                              "outside " + std::to_string(illumination)))
            << illumination << ": the front faces changed";
        State inside = outside;
        insideTheSphere(inside);
        State insideTwo = inside;
        insideTwo.LightModel.twoSide = true;
        const FrameRGBA8 one = renderFrame(gpu8(), inside), two = renderFrame(gpu8(), insideTwo);
        const Rgb centreOne = pixel(one, one.width / 2, one.height / 2);
        const Rgb centreTwo = pixel(two, two.width / 2, two.height / 2);
        // The default material is magenta: lit, its red gains at least a quarter.
        EXPECT_GT(centreTwo.r, centreOne.r + 0.25)
            << illumination << ": the inside is not lit (red " << centreOne.r << " -> " << centreTwo.r << ")";
    }
}

// E7: the spot's position, direction and cone size change the image, which stays exact.
class SpotControls : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(SpotControls, E7_ChangeIsVisibleAndExact) {
    const State before = comparisonState(Cube);
    const State after = withKeys(before, GetParam());
    const Comparison unchanged = gpuAgainstOracle(after, before);
    EXPECT_FALSE(matchesOracle(unchanged)) << "'" << GetParam() << "' did not change the image: "
                                           << unchanged.summary();
    const Comparison c = gpuAgainstOracle(after, after);
    EXPECT_TRUE(oracleMatch(c));
}

std::string inputName(const ::testing::TestParamInfo<const char*>& info) {
    const char* names[] = {"position_rmb", "direction_mmb", "cone_wheel",
                           "cone_keys", "exponent_keys", "style_key"};
    return names[info.index];
}

INSTANTIATE_TEST_SUITE_P(Inputs, SpotControls,
                         ::testing::Values("RMB:-60,40", "MMB:30,-20", "WHEEL:10", "z z z z",
                                           "d d d d d d", "s"),
                         inputName);

}  // namespace
}  // namespace tp3::test
