// The state table's sample (tools/bench/window/state_sample.h): each row's keys reach the state
// its name says, through the controls table the window uses, and no state comes twice.
#include <gtest/gtest.h>
#include <set>
#include <string>
#include "bench/window/state_sample.h"
#include "controls/controls.h"

namespace {

tp3::State reached(const std::string& keys) {
    tp3::State s;
    for (const std::string& token : tp3::splitInputs(keys)) s = tp3::applyInput(s, token).state;
    return s;
}

bool says(const std::string& name, const char* what) { return name.find(what) != std::string::npos; }

TEST(StateSample, EveryCombinationOfTheHeavyClassesOnce) {
    const std::vector<tp3w::BenchState> states = tp3w::benchStates({});
    // 5 models x 5 textures x wireframe x projection x illumination, the default state first
    // in place of the cube's plain combination.
    EXPECT_EQ(states.size(), 5u * 5u * 2u * 2u * 2u);
    EXPECT_TRUE(states.front().keys.empty());
    std::set<std::string> names, seen;
    for (const tp3w::BenchState& st : states) {
        EXPECT_TRUE(names.insert(st.name).second) << st.name;
        const tp3::State s = reached(st.keys);
        const std::string n = st.name;
        EXPECT_EQ(s.wireframe, says(n, "wireframe")) << n;
        EXPECT_EQ(s.perspective, says(n, "perspective")) << n;
        EXPECT_EQ(s.varsUnif.typeIllumination == tp3::Lambert, says(n, "Lambert")) << n;
        const int texture = says(n, "checkerboard") ? tp3::TextureCheckerboard
                            : says(n, "die")        ? tp3::TextureDice
                                                    : tp3::TextureNone;
        EXPECT_EQ(s.varsUnif.texnumero, texture) << n;
        EXPECT_EQ(s.varsUnif.afficheTexelNoir == tp3::BlackTexelTransparent, says(n, "transparent")) << n;
        const int model = says(n, "teapot") ? tp3::Teapot
                          : says(n, "torus")  ? tp3::Torus
                          : says(n, "sphere") ? tp3::Sphere
                          : says(n, "cone")   ? tp3::Cone
                                              : tp3::Cube;
        EXPECT_EQ(s.model, model) << n;
        const std::string key = std::to_string(s.model) + "/" + std::to_string(s.varsUnif.texnumero) + "/" +
                                std::to_string(s.varsUnif.afficheTexelNoir) + "/" + std::to_string(s.wireframe) +
                                std::to_string(s.perspective) + std::to_string(s.varsUnif.typeIllumination);
        EXPECT_TRUE(seen.insert(key).second) << n << ": a state already in the table";
    }
}

TEST(StateSample, AModelAlone) {
    const std::vector<tp3w::BenchState> states = tp3w::benchStates({"teapot"});
    EXPECT_EQ(states.size(), 1u + 40u) << "the default state, then the teapot's 40";
    for (size_t i = 1; i < states.size(); ++i) EXPECT_EQ(reached(states[i].keys).model, tp3::Teapot);
}

}  // namespace
