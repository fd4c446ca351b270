// The State <-> JSON contract of state_json.h: exact round trips, the layout, strict reading.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include "io/state_json.h"
#include "scene/camera.h"

namespace tp3 {
namespace {

using nlohmann::json;

// Field by field, on purpose: comparing two stateToJson outputs would not notice a State field
// that the JSON forgot.
void expectSameState(const State& a, const State& b) {
    EXPECT_EQ(a.LightSource.ambient, b.LightSource.ambient);
    EXPECT_EQ(a.LightSource.diffuse, b.LightSource.diffuse);
    EXPECT_EQ(a.LightSource.specular, b.LightSource.specular);
    EXPECT_EQ(a.LightSource.position, b.LightSource.position);
    EXPECT_EQ(a.LightSource.spotDirection, b.LightSource.spotDirection);
    EXPECT_EQ(a.LightSource.spotExponent, b.LightSource.spotExponent);
    EXPECT_EQ(a.LightSource.spotCutoff, b.LightSource.spotCutoff);
    EXPECT_EQ(a.LightSource.constantAttenuation, b.LightSource.constantAttenuation);
    EXPECT_EQ(a.LightSource.linearAttenuation, b.LightSource.linearAttenuation);
    EXPECT_EQ(a.LightSource.quadraticAttenuation, b.LightSource.quadraticAttenuation);
    EXPECT_EQ(a.FrontMaterial.emission, b.FrontMaterial.emission);
    EXPECT_EQ(a.FrontMaterial.ambient, b.FrontMaterial.ambient);
    EXPECT_EQ(a.FrontMaterial.diffuse, b.FrontMaterial.diffuse);
    EXPECT_EQ(a.FrontMaterial.specular, b.FrontMaterial.specular);
    EXPECT_EQ(a.FrontMaterial.shininess, b.FrontMaterial.shininess);
    EXPECT_EQ(a.LightModel.ambient, b.LightModel.ambient);
    EXPECT_EQ(a.LightModel.localViewer, b.LightModel.localViewer);
    EXPECT_EQ(a.LightModel.twoSide, b.LightModel.twoSide);
    EXPECT_EQ(a.varsUnif.typeIllumination, b.varsUnif.typeIllumination);
    EXPECT_EQ(a.varsUnif.utiliseBlinn, b.varsUnif.utiliseBlinn);
    EXPECT_EQ(a.varsUnif.utiliseDirect, b.varsUnif.utiliseDirect);
    EXPECT_EQ(a.varsUnif.afficheNormales, b.varsUnif.afficheNormales);
    EXPECT_EQ(a.varsUnif.texnumero, b.varsUnif.texnumero);
    EXPECT_EQ(a.varsUnif.utiliseCouleur, b.varsUnif.utiliseCouleur);
    EXPECT_EQ(a.varsUnif.afficheTexelNoir, b.varsUnif.afficheTexelNoir);
    EXPECT_EQ(a.model, b.model);
    EXPECT_EQ(a.tessellation, b.tessellation);
    EXPECT_EQ(a.theta, b.theta);
    EXPECT_EQ(a.phi, b.phi);
    EXPECT_EQ(a.modelScale, b.modelScale);
    EXPECT_EQ(a.cameraDistance, b.cameraDistance);
    EXPECT_EQ(a.perspective, b.perspective);
    EXPECT_EQ(a.orthoHalfHeight, b.orthoHalfHeight);
    EXPECT_EQ(a.fovy, b.fovy);
    EXPECT_EQ(a.nearPlane, b.nearPlane);
    EXPECT_EQ(a.farPlane, b.farPlane);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_EQ(a.background, b.background);
    EXPECT_EQ(a.showAxes, b.showAxes);
    EXPECT_EQ(a.axesLength, b.axesLength);
    EXPECT_EQ(a.showLightMarker, b.showLightMarker);
    EXPECT_EQ(a.wireframe, b.wireframe);
    EXPECT_EQ(a.animate, b.animate);
    EXPECT_EQ(a.animPhiStep, b.animPhiStep);
    EXPECT_EQ(a.animSpotStep, b.animSpotStep);
    EXPECT_EQ(a.frame, b.frame);
}

// Every field moved off its default, with floats that have no short binary form.
State modifiedState() {
    State s;
    s.LightSource.ambient = {0.1f, 0.2f, 0.3f, 0.4f};
    s.LightSource.diffuse = {1.0f / 3, 2.5f, -0.7f, 1};
    s.LightSource.specular = {0.9f, 0.8f, 0.7f, 0.6f};
    s.LightSource.position = {-4.3f, 1.7f, 14.9f, 1};
    s.LightSource.spotDirection = {-4.94f, -1.7f, -10.01f};
    s.LightSource.spotExponent = 1.3f;
    s.LightSource.spotCutoff = 180;
    s.LightSource.constantAttenuation = 0.5f;
    s.LightSource.linearAttenuation = 0.01f;
    s.LightSource.quadraticAttenuation = 1e-7f;
    s.FrontMaterial.emission = {0.05f, 0, 0, 1};
    s.FrontMaterial.ambient = {0.2f, 0.2f, 0.2f, 1};
    s.FrontMaterial.diffuse = {0.3f, 0.6f, 0.9f, 1};
    s.FrontMaterial.specular = {0.5f, 0.5f, 0.5f, 1};
    s.FrontMaterial.shininess = 100.0f * 1.1f * 1.1f;
    s.LightModel.ambient = {0.2f, 0.2f, 0.2f, 1};
    s.LightModel.localViewer = true;
    s.LightModel.twoSide = true;
    s.varsUnif = {Gouraud, true, true, true, TextureCheckerboard, false, BlackTexelTransparent};
    s.model = Cone;
    s.tessellation = 17;
    s.theta = 359.7f;
    s.phi = -89.5f;
    s.modelScale = 4.5f;
    s.cameraDistance = 31.0f;
    s.perspective = true;
    s.orthoHalfHeight = 7.5f;
    s.fovy = 45.0f;
    s.nearPlane = 0.25f;
    s.farPlane = 100.0f;
    s.width = 320;
    s.height = 200;
    s.background = {0.1f, 0.2f, 0.3f, 1};
    s.showAxes = false;
    s.axesLength = 3.3f;
    s.showLightMarker = false;
    s.wireframe = true;
    s.animate = true;
    s.animPhiStep = -0.5f;
    s.animSpotStep = -0.3f;
    s.frame = 1234;
    return s;
}

State roundTrip(const State& s) { return stateFromJson(json::parse(stateToJson(s).dump())); }

// The message of the StateError that reading j throws ("" and a failure if none).
std::string errorOf(const json& j) {
    try {
        stateFromJson(j);
    } catch (const StateError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no StateError for " << j.dump();
    return "";
}

// The default state's JSON with one value replaced (pointer like "/LightSource/spotCutoff").
json withValue(const std::string& pointer, const json& value) {
    json j = stateToJson(State{});
    j[json::json_pointer(pointer)] = value;
    return j;
}

json without(const std::string& group, const std::string& key) {
    json j = stateToJson(State{});
    if (key.empty()) j.erase(group); else j[group].erase(key);
    return j;
}

std::string tempPath(const std::string& name) {
    return (std::filesystem::path(::testing::TempDir()) / ("tp3_state_json_" + name)).string();
}

std::string writeFile(const std::string& name, const std::string& text) {
    const std::string path = tempPath(name);
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

std::string loadError(const std::string& path) {
    try {
        loadStateFile(path);
    } catch (const StateError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no StateError for " << path;
    return "";
}

TEST(StateJsonRoundTrip, DefaultStateSurvivesExactly) { expectSameState(roundTrip(State{}), State{}); }

TEST(StateJsonRoundTrip, ModifiedStateSurvivesExactly) {
    const State s = modifiedState();
    expectSameState(roundTrip(s), s);
}

TEST(StateJsonRoundTrip, FileSurvivesExactlyAndIsIndentedByTwo) {
    const State s = modifiedState();
    const std::string path = tempPath("roundtrip.json");
    saveStateFile(path, s);
    expectSameState(loadStateFile(path), s);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str().rfind("{\n  \"LightSource\": {\n    \"ambient\": [", 0), 0u) << text.str();
    EXPECT_EQ(text.str().back(), '\n');
}

TEST(StateJsonLayout, UniformBlocksKeepTheirNames) {
    const json j = stateToJson(State{});
    EXPECT_EQ(j["LightSource"]["spotCutoff"], 15);
    EXPECT_EQ(j["LightSource"]["position"], json::parse("[4,1,15,1]"));
    EXPECT_EQ(j["LightSource"]["spotDirection"].size(), 3u);
    EXPECT_EQ(j["FrontMaterial"]["shininess"], 100);
    EXPECT_EQ(j["LightModel"]["localViewer"], false);
    EXPECT_EQ(j["varsUnif"]["typeIllumination"], 2);
    EXPECT_EQ(j["scene"]["model"], 0);
    EXPECT_EQ(j["view"]["perspective"], false);
    EXPECT_EQ(j["window"]["width"], 900);
    EXPECT_EQ(j["animation"]["frame"], 0);
    EXPECT_EQ(j.size(), 9u);  // eight groups and the matrices
}

TEST(StateJsonLayout, FloatsAreWrittenShort) {
    const std::string text = stateToJson(State{}).dump();
    EXPECT_NE(text.find("[0.1,0.1,0.1,1.0]"), std::string::npos) << text;
    EXPECT_EQ(text.find("0.10000000149"), std::string::npos) << text;
}

TEST(StateJsonMatrices, ArePresentColumnMajor) {
    const State s;
    const json m = stateToJson(s)["matrices"];
    ASSERT_TRUE(m.is_object());
    EXPECT_EQ(m.size(), 4u);
    for (const char* name : {"model", "view", "projection"}) {
        ASSERT_EQ(m[name].size(), 16u) << name;
        for (const json& v : m[name]) EXPECT_TRUE(v.is_number()) << name;
    }
    ASSERT_EQ(m["normal"].size(), 9u);
    const FrameMatrices f = computeMatrices(s);
    EXPECT_FLOAT_EQ(m["view"][14].get<float>(), f.view[3][2]);  // column 3, row 2
    EXPECT_FLOAT_EQ(m["view"][14].get<float>(), -30.0f);
    EXPECT_FLOAT_EQ(m["projection"][5].get<float>(), f.projection[1][1]);
    EXPECT_FLOAT_EQ(m["normal"][8].get<float>(), f.normal[2][2]);
}

TEST(StateJsonMatrices, AreOptionalAndIgnoredOnRead) {
    json j = stateToJson(modifiedState());
    j["matrices"] = "anything";
    expectSameState(stateFromJson(j), modifiedState());
    j.erase("matrices");
    expectSameState(stateFromJson(j), modifiedState());
}

TEST(StateJsonErrors, MissingFieldNamesItsPath) {
    const std::string e = errorOf(without("FrontMaterial", "shininess"));
    EXPECT_NE(e.find("FrontMaterial.shininess"), std::string::npos) << e;
    EXPECT_NE(e.find("missing"), std::string::npos) << e;
    EXPECT_NE(errorOf(without("view", "")).find("view: missing"), std::string::npos);
}

// A field added after the first state files (scene.lambertByDerivatives): a file written
// before it still loads, with the default; written, it is there.
TEST(StateJson, FieldsAddedLaterMayBeAbsent) {
    State s = modifiedState();
    s.lambertByDerivatives = true;
    json j = stateToJson(s);
    EXPECT_TRUE(j["scene"]["lambertByDerivatives"].get<bool>());
    j["scene"].erase("lambertByDerivatives");
    const State read = stateFromJson(j);
    EXPECT_FALSE(read.lambertByDerivatives);
    s.lambertByDerivatives = false;
    expectSameState(read, s);
}

// The lens (scene.lens) came later too: absent, the frame; present, kept; out of 0..2, refused.
TEST(StateJson, LensIsOptionalAndChecked) {
    State s = modifiedState();
    s.lens = LensError;
    json j = stateToJson(s);
    EXPECT_EQ(j["scene"]["lens"].get<int>(), LensError);
    EXPECT_EQ(stateFromJson(j).lens, LensError);
    j["scene"].erase("lens");
    EXPECT_EQ(stateFromJson(j).lens, LensFrame);
    j["scene"]["lens"] = 3;
    EXPECT_NE(errorOf(j).find("scene.lens"), std::string::npos) << errorOf(j);
}

TEST(StateJsonErrors, UnknownFieldNamesItsPath) {
    EXPECT_EQ(errorOf(withValue("/LightSource/spotCutof", 15)),
              "LightSource.spotCutof: unknown field");
    EXPECT_EQ(errorOf(withValue("/extra", 1)), "extra: unknown field");
}

TEST(StateJsonErrors, WrongTypesAreRejected) {
    const struct { const char* pointer; json value; const char* expected; } cases[] = {
        {"/LightSource/spotCutoff", "15", "LightSource.spotCutoff: expected a number"},
        {"/LightModel/twoSide", 1, "LightModel.twoSide: expected true or false, got 1"},
        {"/varsUnif/utiliseBlinn", nullptr, "varsUnif.utiliseBlinn: expected true or false"},
        {"/varsUnif/typeIllumination", 1.0, "varsUnif.typeIllumination: expected an integer"},
        {"/varsUnif/texnumero", true, "varsUnif.texnumero: expected an integer"},
        {"/window/width", 900.5, "window.width: expected an integer in 1..16384, got 900.5"},
        {"/LightSource", 3, "LightSource: expected an object, got 3"},
        {"/scene/theta", json::array({1}), "scene.theta: expected a number"},
    };
    for (const auto& c : cases) {
        const std::string e = errorOf(withValue(c.pointer, c.value));
        EXPECT_EQ(e.rfind(c.expected, 0), 0u) << c.pointer << ": " << e;
    }
    EXPECT_EQ(errorOf(json::array()), "(root): expected an object, got []");
}

TEST(StateJsonErrors, VectorsNeedTheirLength) {
    EXPECT_EQ(errorOf(withValue("/LightSource/position", json::parse("[1,2,3]"))),
              "LightSource.position: expected an array of 4 numbers, got [1,2,3]");
    EXPECT_EQ(errorOf(withValue("/LightSource/spotDirection", json::parse("[1,2,3,4]"))),
              "LightSource.spotDirection: expected an array of 3 numbers, got [1,2,3,4]");
    EXPECT_EQ(errorOf(withValue("/FrontMaterial/diffuse/2", "x")),
              "FrontMaterial.diffuse[2]: expected a number, got \"x\"");
}

TEST(StateJsonErrors, SpotCutoffOutsideItsRange) {
    EXPECT_EQ(errorOf(withValue("/LightSource/spotCutoff", 200)),
              "LightSource.spotCutoff: expected a number in [0,90] or 180, got 200");
    EXPECT_EQ(stateFromJson(withValue("/LightSource/spotCutoff", 180)).LightSource.spotCutoff, 180);
    EXPECT_EQ(stateFromJson(withValue("/LightSource/spotCutoff", 90)).LightSource.spotCutoff, 90);
}

TEST(StateJsonErrors, OutOfRangeValuesNameTheirPath) {
    const struct { const char* pointer; json value; } cases[] = {
        {"/varsUnif/typeIllumination", 3},  {"/varsUnif/texnumero", -1},
        {"/varsUnif/afficheTexelNoir", 3},  {"/scene/model", 7},
        {"/LightSource/spotCutoff", -1},    {"/LightSource/spotCutoff", 90.5},
        {"/LightSource/spotExponent", -0.1}, {"/FrontMaterial/shininess", -1},
        {"/window/width", 0},               {"/window/height", 16385},
        {"/scene/tessellation", -1},        {"/scene/tessellation", 257},
        {"/scene/phi", 90.5},               {"/scene/theta", 360},
        {"/scene/theta", -1},               {"/LightSource/linearAttenuation", -1},
        {"/LightSource/constantAttenuation", -0.5}, {"/LightSource/quadraticAttenuation", -1},
        {"/view/nearPlane", 0},             {"/view/farPlane", 0.05},
        {"/view/fovy", 180},                {"/scene/modelScale", 0},
        {"/window/background/0", 1.5},      {"/animation/frame", -1},
        {"/varsUnif/typeIllumination", 4294967296LL},
        {"/LightSource/position/3", 0},     {"/LightSource/position/3", 2},
        {"/LightSource/constantAttenuation", 0},
    };
    for (const auto& c : cases) {
        std::string path = std::string(c.pointer).substr(1);
        std::replace(path.begin(), path.end(), '/', '.');
        for (const char* index : {".0", ".3"})
            if (const auto dot = path.rfind(index); dot != std::string::npos && dot == path.size() - 2)
                path = path.substr(0, dot) + "[" + path.substr(dot + 1) + "]";
        const std::string e = errorOf(withValue(c.pointer, c.value));
        EXPECT_EQ(e.rfind(path + ": expected ", 0), 0u) << c.pointer << " = " << c.value << ": " << e;
    }
}

TEST(StateJsonErrors, CrossFieldChecks) {
    EXPECT_EQ(errorOf(withValue("/view/farPlane", 0.1)),
              "view.farPlane: expected a number > view.nearPlane (0.1), got 0.1");
    EXPECT_EQ(errorOf(withValue("/LightSource/spotDirection", json::parse("[0,0,0]"))),
              "LightSource.spotDirection: expected a non-zero vector, got [0,0,0]");
}

TEST(StateJsonErrors, NonFiniteAndHugeNumbers) {
    const std::string inf = errorOf(withValue("/LightSource/position/1",
                                              std::numeric_limits<double>::infinity()));
    EXPECT_EQ(inf, "LightSource.position[1]: expected a number, got a non-finite number");
    EXPECT_EQ(errorOf(withValue("/scene/phi", 1e300)),
              "scene.phi: expected a number in [-90,90], got 1e+300 (beyond float range)");
    // nlohmann refuses 1e999 while parsing, so it surfaces as a file error
    const std::string path = writeFile("huge.json", R"({"scene": {"phi": 1e999}})");
    const std::string e = loadError(path);
    EXPECT_EQ(e.rfind(path + ": invalid JSON", 0), 0u) << e;
    EXPECT_NE(e.find("1e999"), std::string::npos) << e;
}

TEST(StateJsonErrors, ValidateStateChecksAStateInMemory) {
    EXPECT_NO_THROW(validateState(State{}));
    EXPECT_NO_THROW(validateState(modifiedState()));
    State s;
    s.theta = 400;
    EXPECT_THROW(validateState(s), StateError);
    s = State{};
    s.LightSource.spotDirection.x = std::numeric_limits<float>::infinity();
    try {
        validateState(s);
        ADD_FAILURE();
    } catch (const StateError& e) {
        EXPECT_STREQ(e.what(), "LightSource.spotDirection[0]: expected a number, got a non-finite number");
    }
}

TEST(StateJsonFiles, SyntaxErrorNamesTheFileAndLine) {
    const std::string path = writeFile("syntax.json", "{\n  \"LightSource\": {},\n}\n");
    const std::string e = loadError(path);
    EXPECT_EQ(e.rfind(path + ": invalid JSON (byte ", 0), 0u) << e;
    EXPECT_NE(e.find("line 3"), std::string::npos) << e;
}

TEST(StateJsonFiles, FieldErrorNamesTheFileAndPath) {
    json j = stateToJson(State{});
    j["LightSource"]["spotCutoff"] = 200;
    const std::string path = writeFile("range.json", j.dump(2));
    EXPECT_EQ(loadError(path),
              path + ": LightSource.spotCutoff: expected a number in [0,90] or 180, got 200");
}

TEST(StateJsonFiles, DuplicateKeysAreRejected) {
    std::string text = stateToJson(State{}).dump();
    text.replace(text.find("\"spotCutoff\""), 0, "\"spotCutoff\":20,");
    const std::string path = writeFile("duplicate.json", text);
    EXPECT_EQ(loadError(path), path + ": LightSource.spotCutoff: duplicate key");
}

TEST(StateJsonFiles, MissingAndUnwritableFiles) {
    const std::string missing = tempPath("does_not_exist.json");
    EXPECT_EQ(loadError(missing), missing + ": cannot open: No such file or directory");
    EXPECT_NE(loadError(::testing::TempDir()).find("is a directory"), std::string::npos);
    const std::string bad = tempPath("no_such_dir/state.json");
    try {
        saveStateFile(bad, State{});
        ADD_FAILURE();
    } catch (const StateError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(bad + ": cannot write", 0), 0u) << e.what();
    }
}

}  // namespace
}  // namespace tp3

// The sliding texture's offset (key k) comes from the frame clock and wraps into [0,1).
TEST(StateJsonTextureOffset, FollowsTheFrameClockAndWraps) {
    tp3::State s;
    EXPECT_EQ(tp3::textureOffset(s), glm::vec2(0.0f));
    s.textureSliding = true;
    s.frame = 60;  // one second
    EXPECT_NEAR(tp3::textureOffset(s).x, s.textureScroll.x, 1e-6);
    EXPECT_NEAR(tp3::textureOffset(s).y, s.textureScroll.y, 1e-6);
    s.frame = 60 * 1000000 + 60;  // a million seconds later: still exact after wrapping
    EXPECT_NEAR(tp3::textureOffset(s).x, s.textureScroll.x, 1e-6);
    s.textureScroll = {-0.25f, 0.0f};
    s.frame = 60;
    EXPECT_NEAR(tp3::textureOffset(s).x, 0.75f, 1e-6);
}

namespace tp3 {
// A hostile file nested far deeper than the layout is refused at once, not parsed in depth.
TEST(StateJsonErrors, DeepNestingIsRefused) {
    const std::string path = (std::filesystem::temp_directory_path() / "tp3_deep_state.json").string();
    {
        std::ofstream out(path);
        out << std::string(100000, '[') << std::string(100000, ']');
    }
    try {
        loadStateFile(path);
        ADD_FAILURE() << "a deeply nested file was accepted";
    } catch (const StateError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
}

TEST(StateJsonErrors, TinySpotDirectionIsRefused) {
    State s;
    s.LightSource.spotDirection = {1e-30f, 0, 0};
    EXPECT_THROW(validateState(s), StateError);
}

}  // namespace tp3
