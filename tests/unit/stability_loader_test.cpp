// The state loader against the lighting's hard cases' other source: a state file's non-finite
// numbers (render/stability_test.cpp renders the finite ones). Every number is refused with an
// error naming its field, and so is a State made in code.
#include <cmath>
#include <limits>
#include <string>
#include <vector>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include "io/state_json.h"

namespace tp3::test {
namespace {

// Every number of a state file, NaN or infinite, is refused with an error naming its field.
TEST(StabilityLoader, EveryNumberRefusesNonFinite) {
    const nlohmann::json good = stateToJson(State{});
    int tried = 0;
    for (const auto& [group, fields] : good.items()) {
        if (group == "matrices") continue;
        for (const auto& [field, value] : fields.items()) {
            std::vector<std::string> paths;
            if (value.is_number()) paths.push_back("");
            if (value.is_array())
                for (size_t k = 0; k < value.size(); ++k)
                    paths.push_back("[" + std::to_string(k) + "]");
            for (const std::string& suffix : paths)
                for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL, 1e39}) {
                    nlohmann::json j = good;
                    nlohmann::json& leaf =
                        suffix.empty() ? j[group][field] : j[group][field][suffix[1] - '0'];
                    leaf = bad;
                    const std::string path = group + "." + field + suffix;
                    ++tried;
                    try {
                        stateFromJson(j);
                        ADD_FAILURE() << path << " = " << bad << " was accepted";
                    } catch (const StateError& e) {
                        const std::string what = e.what();
                        EXPECT_EQ(what.rfind(path + ":", 0), 0u) << what;
                        // Floats: "non-finite" or "beyond float range"; ints: "expected an
                        // integer...".
                        const bool named = what.find(std::isfinite(bad) ? "1e+39" : "non-finite") !=
                                           std::string::npos;
                        EXPECT_TRUE(named) << what;
                    }
                }
        }
    }
    EXPECT_GT(tried, 100);
}

// A State made in code with a non-finite value fails validation, naming the field.
TEST(StabilityLoader, ValidateRefusesNonFinite) {
    State s;
    s.FrontMaterial.shininess = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW(
        try { validateState(s); } catch (const StateError& e) {
            EXPECT_NE(std::string(e.what()).find("FrontMaterial.shininess"), std::string::npos)
                << e.what();
            throw;
        },
        StateError);
    s = State{};
    s.LightSource.position.y = std::numeric_limits<float>::infinity();
    EXPECT_THROW(validateState(s), StateError);
}

}  // namespace
}  // namespace tp3::test
