#include "bench/window/state_sample.h"
#include <algorithm>
#include <initializer_list>
#include "bench/window/models.h"

namespace tp3w {
namespace {

struct Texture {
    const char* name;
    const char* keys;
};
// t: none -> die -> checkerboard; o o: black texels transparent.
constexpr Texture kTextures[] = {{"none", ""},
                                 {"die", "t"},
                                 {"transparent die", "t o o"},
                                 {"checkerboard", "t t"},
                                 {"transparent checkerboard", "t t o o"}};

std::string joined(std::initializer_list<std::string> parts, const char* sep) {
    std::string out;
    for (const std::string& p : parts)
        if (!p.empty()) out += (out.empty() ? "" : sep) + p;
    return out;
}

}  // namespace

std::vector<BenchState> benchStates(const std::vector<std::string>& models) {
    std::vector<BenchState> states{{"default (cube, filled, orthographic, Phong)", ""}};
    for (const Model& m : kModels) {
        if (!models.empty() && std::find(models.begin(), models.end(), m.name) == models.end()) continue;
        for (const Texture& t : kTextures)
            for (bool wire : {false, true})
                for (bool persp : {false, true})
                    for (bool lambert : {false, true}) {
                        if (std::string(m.name) == "cube" && !*t.keys && !wire && !persp && !lambert) continue;
                        BenchState s;
                        s.name = joined({m.name, t.name, wire ? "wireframe" : "", persp ? "perspective" : "",
                                         lambert ? "Lambert" : ""},
                                        ", ");
                        s.keys = joined({m.keys, t.keys, wire ? "g" : "", persp ? "p" : "", lambert ? "i" : ""}, " ");
                        states.push_back(s);
                    }
    }
    return states;
}

}  // namespace tp3w
