// The key table of controls.h: every token's effect, steps, clamps, errors and the animation.
#include <gtest/gtest.h>
#include <cmath>
#include <set>
#include "controls/controls.h"
#include "io/state_json.h"

namespace tp3 {
namespace {

State press(State s, const std::string& token, int times = 1) {
    for (int i = 0; i < times; ++i) s = applyInput(s, token).state;
    return s;
}

std::string inputError(const State& s, const std::string& token) {
    try {
        applyInput(s, token);
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError for " << token;
    return "";
}

// Two states are equal when their JSON is (state_json's tests check the JSON covers them all).
bool sameState(const State& a, const State& b) { return stateToJson(a) == stateToJson(b); }

TEST(ControlsTable, EveryTokenAppliesOrSaysItIsNotAvailable) {
    const State s;
    for (const KeyEntry& k : controlsTable()) {
        EXPECT_FALSE(k.help.empty());
        for (const std::string& t : k.tokens) {
            if (k.available) {
                InputResult r;
                EXPECT_NO_THROW(r = applyInput(s, t)) << t;
                EXPECT_FALSE(r.message.empty()) << t;
                EXPECT_NO_THROW(validateState(r.state)) << t;
            } else {
                const std::string e = inputError(s, t);
                EXPECT_NE(e.find("is not available yet"), std::string::npos) << e;
                EXPECT_NO_THROW(validateState(k.apply(s))) << t;  // ready for when it is
            }
        }
    }
}

TEST(ControlsTable, TokensAreUniqueAndListedInTheHelp) {
    std::set<std::string> seen;
    const std::string help = controlsHelp();
    for (const KeyEntry& k : controlsTable())
        for (const std::string& t : k.tokens) {
            EXPECT_TRUE(seen.insert(t).second) << t;
            EXPECT_NE(help.find(t), std::string::npos) << t;
        }
    for (const DragEntry& d : dragTable()) EXPECT_NE(help.find(d.token + ":"), std::string::npos);
}

TEST(ControlsTable, AliasesEqualTheirKey) {
    State s;
    s.LightSource.spotCutoff = 40;
    for (const KeyEntry& k : controlsTable()) {
        if (!k.available) continue;
        const State first = applyInput(s, k.tokens[0]).state;
        for (const std::string& t : k.tokens) EXPECT_TRUE(sameState(applyInput(s, t).state, first)) << t;
    }
}

TEST(ControlsKeys, QuitAndReload) {
    const State s;
    for (const char* t : {"q", "ESC"}) {
        const InputResult r = applyInput(s, t);
        EXPECT_TRUE(r.quit);
        EXPECT_EQ(r.message, "quit");
        EXPECT_TRUE(sameState(r.state, s));
    }
    const InputResult v = applyInput(s, "v");
    EXPECT_TRUE(v.reloadShaders);
    EXPECT_FALSE(v.quit);
    EXPECT_FALSE(applyInput(s, "x").quit);
}

// The lens's keys (not the course's): l cycles frame, exact surface, error map; 1 and 2 halve
// and double the tessellation within 8..256, the default 0 counting as 32.
TEST(ControlsKeys, LensAndTessellation) {
    State s;
    EXPECT_EQ(press(s, "l").lens, LensExact);
    EXPECT_EQ(press(s, "l", 2).lens, LensError);
    EXPECT_EQ(press(s, "l", 3).lens, LensFrame);
    EXPECT_EQ(applyInput(s, "l").message, "lens = 1 (exact surface)");
    s.model = Teapot;
    EXPECT_NE(applyInput(s, "l").message.find("the teapot has no exact shape"), std::string::npos);
    s = State{};
    EXPECT_EQ(press(s, "2").tessellation, 64);
    EXPECT_EQ(press(s, "1").tessellation, 16);
    EXPECT_EQ(press(s, "2", 5).tessellation, 256);
    EXPECT_EQ(press(s, "1", 5).tessellation, 8);
    s.tessellation = 100;
    EXPECT_EQ(press(s, "2").tessellation, 200);
    EXPECT_EQ(press(s, "2", 2).tessellation, 256);
    EXPECT_EQ(applyInput(s, "1").message, "tessellation = 50");
}

TEST(ControlsKeys, Toggles) {
    const State s;
    EXPECT_EQ(press(s, "x").showAxes, !s.showAxes);
    EXPECT_EQ(press(s, "p").perspective, !s.perspective);
    EXPECT_EQ(press(s, "r").varsUnif.utiliseBlinn, !s.varsUnif.utiliseBlinn);
    EXPECT_EQ(press(s, "s").varsUnif.utiliseDirect, !s.varsUnif.utiliseDirect);
    EXPECT_EQ(press(s, "g").wireframe, !s.wireframe);
    EXPECT_EQ(press(s, "n").varsUnif.afficheNormales, !s.varsUnif.afficheNormales);
    EXPECT_EQ(press(s, "SPACE").animate, !s.animate);
    EXPECT_TRUE(sameState(press(s, "x", 2), s));
    EXPECT_EQ(applyInput(s, "p").message, "projection = perspective");
    EXPECT_EQ(applyInput(s, "s").message, "utiliseDirect = true (Direct3D)");
}

TEST(ControlsKeys, SpotCutoffStepsAndClamps) {
    const State s;
    const InputResult a = applyInput(s, "a");
    EXPECT_EQ(a.state.LightSource.spotCutoff, 17.0f);
    EXPECT_EQ(a.message, "spotCutoff = 17");
    EXPECT_EQ(press(s, "z").LightSource.spotCutoff, 13.0f);
    EXPECT_EQ(press(s, "a", 50).LightSource.spotCutoff, 90.0f);
    EXPECT_EQ(press(s, "z", 50).LightSource.spotCutoff, 0.0f);
    State point = s;
    point.LightSource.spotCutoff = 180;  // a point light: the keys come back into [0,90]
    EXPECT_EQ(press(point, "a").LightSource.spotCutoff, 90.0f);
    EXPECT_EQ(press(point, "z").LightSource.spotCutoff, 90.0f);
}

TEST(ControlsKeys, SpotExponentStepsAndClamps) {
    const State s;
    EXPECT_FLOAT_EQ(press(s, "d").LightSource.spotExponent, 1.3f);
    EXPECT_FLOAT_EQ(press(s, "e").LightSource.spotExponent, 0.7f);
    EXPECT_EQ(press(s, "d", 400).LightSource.spotExponent, 89.0f);
    EXPECT_EQ(press(s, "e", 10).LightSource.spotExponent, 0.0f);
    EXPECT_EQ(applyInput(s, "d").message, "spotExponent = 1.3");
}

TEST(ControlsKeys, ShininessMultipliesAndStaysFinite) {
    const State s;
    EXPECT_FLOAT_EQ(press(s, "j").FrontMaterial.shininess, 110.0f);
    EXPECT_FLOAT_EQ(press(s, "u").FrontMaterial.shininess, 100.0f / 1.1f);
    EXPECT_NEAR(press(s, "j", 5).FrontMaterial.shininess, 100 * std::pow(1.1, 5), 1e-3);
    EXPECT_EQ(press(s, "j", 500).FrontMaterial.shininess, 1e4f);
    EXPECT_EQ(press(s, "u", 500).FrontMaterial.shininess, 1e-3f);
    EXPECT_EQ(applyInput(s, "j").message, "shininess = 110");
}

TEST(ControlsKeys, IlluminationCyclesThree) {
    State s;
    EXPECT_EQ(s.varsUnif.typeIllumination, Phong);
    s = press(s, "i");
    EXPECT_EQ(s.varsUnif.typeIllumination, Lambert);
    const InputResult r = applyInput(s, "i");
    EXPECT_EQ(r.state.varsUnif.typeIllumination, Gouraud);
    EXPECT_EQ(r.message, "typeIllumination = 1 (Gouraud)");
    EXPECT_EQ(press(s, "i", 3).varsUnif.typeIllumination, Lambert);
}

TEST(ControlsKeys, ModelCyclesSeven) {
    const State s;
    const InputResult r = applyInput(s, "m");
    EXPECT_EQ(r.state.model, Torus);
    EXPECT_EQ(r.message, "model = torus");
    EXPECT_EQ(applyInput(press(s, "m", 3), "m").message, "model = second cube");
    EXPECT_EQ(press(s, "m", 6).model, Cone);
    EXPECT_EQ(press(s, "m", 7).model, Cube);
}

TEST(ControlsKeys, ArrowsMoveTheLight) {
    const State s;
    EXPECT_FLOAT_EQ(press(s, "LEFT").LightSource.position.x, 3.7f);
    EXPECT_FLOAT_EQ(press(s, "RIGHT").LightSource.position.x, 4.3f);
    EXPECT_FLOAT_EQ(press(s, "UP").LightSource.position.y, 1.3f);
    EXPECT_FLOAT_EQ(press(s, "DOWN").LightSource.position.y, 0.7f);
    EXPECT_EQ(press(s, "DOWN").LightSource.position.z, 15.0f);
    EXPECT_EQ(applyInput(s, "RIGHT").message, "light position = (4.3, 1, 15)");
}

TEST(ControlsKeys, ZeroResetsTheViewAndTheLightOnly) {
    const State d;
    State s = press(d, "LMB:30,60");
    s = press(s, "MMB:10,10");
    s = press(s, "RMB:10,10");
    s = press(s, "a", 3);
    s = press(s, "d");
    s = press(s, "m");
    const State r = press(s, "0");
    EXPECT_EQ(r.theta, 0.0f);
    EXPECT_EQ(r.phi, 0.0f);
    EXPECT_EQ(r.LightSource.position, d.LightSource.position);
    EXPECT_EQ(r.LightSource.spotDirection, d.LightSource.spotDirection);
    EXPECT_EQ(r.LightSource.spotCutoff, d.LightSource.spotCutoff);
    EXPECT_EQ(r.LightSource.spotExponent, s.LightSource.spotExponent);  // not reset
    EXPECT_EQ(r.model, s.model);
    EXPECT_TRUE(sameState(resetView(s), r));
}

TEST(ControlsKeys, TextureKeys) {
    const State s;
    InputResult t = applyInput(s, "t");
    EXPECT_EQ(t.state.varsUnif.texnumero, TextureDice);
    EXPECT_EQ(t.message, "texnumero = 1 (dice)");
    EXPECT_EQ(applyInput(t.state, "t").state.varsUnif.texnumero, TextureCheckerboard);
    EXPECT_EQ(applyInput(applyInput(t.state, "t").state, "t").state.varsUnif.texnumero, TextureNone);
    InputResult o = applyInput(s, "o");
    EXPECT_EQ(o.state.varsUnif.afficheTexelNoir, BlackTexelHalf);
    EXPECT_EQ(applyInput(o.state, "o").state.varsUnif.afficheTexelNoir, BlackTexelTransparent);
    EXPECT_EQ(applyInput(applyInput(o.state, "o").state, "o").state.varsUnif.afficheTexelNoir,
              BlackTexelBlack);
    EXPECT_FALSE(applyInput(s, "c").state.varsUnif.utiliseCouleur);
    EXPECT_TRUE(applyInput(applyInput(s, "c").state, "c").state.varsUnif.utiliseCouleur);
}

TEST(ControlsMouse, LeftDragTurnsTheModel) {
    const State s;
    const InputResult r = applyInput(s, "LMB:30,-30");
    EXPECT_FLOAT_EQ(r.state.theta, 350.0f);  // 0 - 10 wraps
    EXPECT_FLOAT_EQ(r.state.phi, 10.0f);
    EXPECT_EQ(r.message, "theta = 350, phi = 10");
    EXPECT_FLOAT_EQ(press(s, "LMB:-3,0").theta, 1.0f);
    EXPECT_FLOAT_EQ(press(s, "LMB:-1080.6,0").theta, 0.2f);
    EXPECT_EQ(press(s, "LMB:0,-600").phi, 90.0f);
    EXPECT_EQ(press(s, "LMB:0,600").phi, -90.0f);
    EXPECT_FLOAT_EQ(press(s, "LMB:+1.5,0").theta, 359.5f);
    for (double dx : {1e-9, -1e-9, 1080.0, -1080.0, 1e12}) {
        const float theta = press(s, "LMB:" + std::to_string(dx) + ",0").theta;
        EXPECT_GE(theta, 0.0f) << dx;
        EXPECT_LT(theta, 360.0f) << dx;
    }
}

TEST(ControlsMouse, MiddleDragAimsTheSpot) {
    const State s;
    const State r = press(s, "MMB:10,-5");
    EXPECT_FLOAT_EQ(r.LightSource.spotDirection.x, -5.0f + 0.6f);
    EXPECT_FLOAT_EQ(r.LightSource.spotDirection.y, -2.0f + 0.3f);
    EXPECT_EQ(r.LightSource.spotDirection.z, -10.0f);
}

TEST(ControlsMouse, RightDragMovesTheLight) {
    const State r = press(State{}, "RMB:10,20");
    EXPECT_FLOAT_EQ(r.LightSource.position.x, 4.3f);
    EXPECT_FLOAT_EQ(r.LightSource.position.y, 0.4f);
    EXPECT_EQ(r.LightSource.position.z, 15.0f);
}

TEST(ControlsMouse, WheelChangesTheCutoffWithinItsClamp) {
    const State s;
    EXPECT_FLOAT_EQ(press(s, "WHEEL:2.5").LightSource.spotCutoff, 17.5f);
    EXPECT_FLOAT_EQ(press(s, "WHEEL:-1").LightSource.spotCutoff, 14.0f);
    EXPECT_EQ(press(s, "WHEEL:100").LightSource.spotCutoff, 90.0f);
    EXPECT_EQ(press(s, "WHEEL:-100").LightSource.spotCutoff, 0.0f);
    EXPECT_EQ(applyInput(s, "WHEEL:2").message, "spotCutoff = 17");
}

TEST(ControlsErrors, UnknownAndMalformedTokens) {
    const State s;
    EXPECT_NE(inputError(s, "Z9").find("'Z9'"), std::string::npos);
    EXPECT_NE(inputError(s, "").find("unknown"), std::string::npos);
    EXPECT_NE(inputError(s, "Q").find("unknown"), std::string::npos);  // case-sensitive
    EXPECT_NE(inputError(s, "XMB:1,2").find("'XMB:1,2'"), std::string::npos);
    for (const char* t : {"LMB:1", "LMB", "LMB:", "LMB:1,2,3", "LMB:a,b", "LMB:1,", "LMB:,1",
                          "LMB:1 ,2", "WHEEL:1,2", "WHEEL:", "RMB:0x10,0", "MMB:1,+-2"}) {
        const std::string e = inputError(s, t);
        EXPECT_NE(e.find(std::string("'") + t + "'"), std::string::npos) << e;
    }
    EXPECT_NE(inputError(s, "LMB:1").find("expected LMB:dx,dy"), std::string::npos);
}

TEST(ControlsErrors, NonFiniteAndOverflowingNumbers) {
    const State s;
    EXPECT_NE(inputError(s, "LMB:nan,0").find("non-finite"), std::string::npos);
    EXPECT_NE(inputError(s, "WHEEL:inf").find("non-finite"), std::string::npos);
    EXPECT_NE(inputError(s, "MMB:0,-infinity").find("non-finite"), std::string::npos);
    EXPECT_NE(inputError(s, "LMB:1e999,0").find("out of range"), std::string::npos);
    // finite in double, but the spot direction would overflow float
    const std::string e = inputError(s, "MMB:1e300,0");
    EXPECT_NE(e.find("LightSource.spotDirection[0]"), std::string::npos) << e;
}

TEST(ControlsSplit, WhitespaceSeparated) {
    EXPECT_EQ(splitInputs("  a z\tLMB:1,2\n SPACE "),
              (std::vector<std::string>{"a", "z", "LMB:1,2", "SPACE"}));
    EXPECT_TRUE(splitInputs("").empty());
    EXPECT_TRUE(splitInputs(" \t\n").empty());
}

TEST(ControlsAnimation, StoppedOnlyCountsFrames) {
    State s;
    s.theta = 10;
    const State r = advanceAnimation(s);
    EXPECT_EQ(r.frame, 1);
    State expected = s;
    expected.frame = 1;
    EXPECT_TRUE(sameState(r, expected));
}

TEST(ControlsAnimation, OneFrameSteps) {
    State s;
    s.animate = true;
    s.theta = 359.9f;
    const State r = advanceAnimation(s);
    EXPECT_NEAR(r.theta, 0.2f, 1e-4);
    EXPECT_FLOAT_EQ(r.phi, 0.5f);
    EXPECT_FLOAT_EQ(r.LightSource.spotCutoff, 15.3f);
    EXPECT_EQ(r.frame, 1);
}

TEST(ControlsAnimation, PhiAndSpotBounceWithinTheirRanges) {
    State s;
    s.animate = true;
    bool phiTop = false, phiBottom = false, spotTop = false, spotBottom = false;
    for (int i = 0; i < 2000; ++i) {
        const State next = advanceAnimation(s);
        ASSERT_GE(next.phi, -90.0f);
        ASSERT_LE(next.phi, 90.0f);
        ASSERT_GE(next.LightSource.spotCutoff, 5.0f);
        ASSERT_LE(next.LightSource.spotCutoff, 60.0f);
        ASSERT_GE(next.theta, 0.0f);
        ASSERT_LT(next.theta, 360.0f);
        if (next.phi == 90.0f) { phiTop = true; EXPECT_LT(next.animPhiStep, 0); }
        if (next.phi == -90.0f) { phiBottom = true; EXPECT_GT(next.animPhiStep, 0); }
        if (next.LightSource.spotCutoff == 60.0f) { spotTop = true; EXPECT_LT(next.animSpotStep, 0); }
        if (next.LightSource.spotCutoff == 5.0f) { spotBottom = true; EXPECT_GT(next.animSpotStep, 0); }
        s = next;
    }
    EXPECT_TRUE(phiTop && phiBottom && spotTop && spotBottom);
    EXPECT_EQ(s.frame, 2000);
    EXPECT_NO_THROW(validateState(s));
}

TEST(ControlsAnimation, WideConeGlidesBackAndPointLightStays) {
    State s;
    s.animate = true;
    s.LightSource.spotCutoff = 90;
    s = advanceAnimation(s);
    EXPECT_FLOAT_EQ(s.LightSource.spotCutoff, 89.7f);
    EXPECT_LT(s.animSpotStep, 0);
    s.LightSource.spotCutoff = 2;
    s = advanceAnimation(s);
    EXPECT_FLOAT_EQ(s.LightSource.spotCutoff, 2.3f);
    EXPECT_GT(s.animSpotStep, 0);
    s.LightSource.spotCutoff = 180;
    EXPECT_EQ(advanceAnimation(s).LightSource.spotCutoff, 180.0f);
}

}  // namespace
}  // namespace tp3
