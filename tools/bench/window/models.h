// The models the bench draws, each with the keys that reach it from the default state.
#pragma once
#include <string>

namespace tp3w {

struct Model {
    const char* name;
    const char* keys;  // from the default state
    bool steady = true;  // one of the steady table's default four (the state table has them all)
};
inline constexpr Model kModels[] = {{"cube", ""},
                                    {"torus", "m"},
                                    {"sphere", "m m"},
                                    {"teapot", "m m m"},
                                    {"cone", "m m m m m m", false}};

// The entry named `name` (one of kModels'; the options have checked it).
inline const Model& benchModel(const std::string& name) {
    for (const Model& m : kModels)
        if (name == m.name) return m;
    return kModels[0];
}

}  // namespace tp3w
