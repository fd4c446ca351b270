#include "io/state_json.h"
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <variant>
#include <vector>
#include "scene/camera.h"

namespace tp3 {
namespace {

using json = nlohmann::json;

// ---- the field table: the single place that says where each State field lives and what it
// accepts; writing, reading and validation all walk it, so they cannot drift apart ----

template <class T>
using Ref = T& (*)(State&);
using AnyRef = std::variant<Ref<float>, Ref<int>, Ref<bool>, Ref<glm::vec2>, Ref<glm::vec3>,
                            Ref<glm::vec4>>;

struct Field {
    const char* group;
    const char* name;
    AnyRef ref;
    bool (*ok)(double);    // tested on each number (each component of a vector)
    const char* expected;  // the accepted values in words (for one number), for the errors
    // Added after the first state files were written: absent, it keeps its default (older
    // files still load). Written always.
    bool optional = false;
};

// A captureless lambda turned into a plain accessor pointer (the unary + converts it).
#define TP3_AT(member) +[](State& s) -> auto& { return s.member; }

bool anyNumber(double) { return true; }
bool nonNegative(double v) { return v >= 0; }
bool positive(double v) { return v > 0; }
bool unitRange(double v) { return v >= 0 && v <= 1; }
bool cutoffRange(double v) { return (v >= 0 && v <= 90) || v == 180; }  // 180: a point light
bool thetaRange(double v) { return v >= 0 && v < 360; }
bool phiRange(double v) { return v >= -90 && v <= 90; }
bool fovyRange(double v) { return v > 0 && v < 180; }
bool zeroToTwo(double v) { return v >= 0 && v <= 2; }
bool modelRange(double v) { return v >= 0 && v < int(ModelCount); }
// 256 x 256 is the benchmark's finest ladder step; beyond it meshes grow past memory budgets.
bool tessellationRange(double v) { return v >= 0 && v <= 256; }
bool sizeRange(double v) { return v >= 1 && v <= 16384; }
bool frameRange(double v) { return v >= 0 && v <= INT_MAX; }
bool scrollRange(double v) { return v >= -100 && v <= 100; }

constexpr const char* kBool = "true or false";
constexpr const char* kNumber = "a number";

// Colours are only required to be finite: values outside [0,1] are legitimate lighting
// experiments. The background is a clear colour of a UNORM image, hence [0,1].
const Field kFields[] = {
    {"LightSource", "ambient", TP3_AT(LightSource.ambient), anyNumber, kNumber},
    {"LightSource", "diffuse", TP3_AT(LightSource.diffuse), anyNumber, kNumber},
    {"LightSource", "specular", TP3_AT(LightSource.specular), anyNumber, kNumber},
    {"LightSource", "position", TP3_AT(LightSource.position), anyNumber, kNumber},
    {"LightSource", "spotDirection", TP3_AT(LightSource.spotDirection), anyNumber, kNumber},
    {"LightSource", "spotExponent", TP3_AT(LightSource.spotExponent), nonNegative, "a number >= 0"},
    {"LightSource", "spotCutoff", TP3_AT(LightSource.spotCutoff), cutoffRange,
     "a number in [0,90] or 180"},
    {"LightSource", "constantAttenuation", TP3_AT(LightSource.constantAttenuation), nonNegative,
     "a number >= 0"},
    {"LightSource", "linearAttenuation", TP3_AT(LightSource.linearAttenuation), nonNegative,
     "a number >= 0"},
    {"LightSource", "quadraticAttenuation", TP3_AT(LightSource.quadraticAttenuation), nonNegative,
     "a number >= 0"},

    {"FrontMaterial", "emission", TP3_AT(FrontMaterial.emission), anyNumber, kNumber},
    {"FrontMaterial", "ambient", TP3_AT(FrontMaterial.ambient), anyNumber, kNumber},
    {"FrontMaterial", "diffuse", TP3_AT(FrontMaterial.diffuse), anyNumber, kNumber},
    {"FrontMaterial", "specular", TP3_AT(FrontMaterial.specular), anyNumber, kNumber},
    {"FrontMaterial", "shininess", TP3_AT(FrontMaterial.shininess), nonNegative, "a number >= 0"},

    {"LightModel", "ambient", TP3_AT(LightModel.ambient), anyNumber, kNumber},
    {"LightModel", "localViewer", TP3_AT(LightModel.localViewer), anyNumber, kBool},
    {"LightModel", "twoSide", TP3_AT(LightModel.twoSide), anyNumber, kBool},

    {"varsUnif", "typeIllumination", TP3_AT(varsUnif.typeIllumination), zeroToTwo,
     "an integer in 0..2 (0 Lambert, 1 Gouraud, 2 Phong)"},
    {"varsUnif", "utiliseBlinn", TP3_AT(varsUnif.utiliseBlinn), anyNumber, kBool},
    {"varsUnif", "utiliseDirect", TP3_AT(varsUnif.utiliseDirect), anyNumber, kBool},
    {"varsUnif", "afficheNormales", TP3_AT(varsUnif.afficheNormales), anyNumber, kBool},
    {"varsUnif", "texnumero", TP3_AT(varsUnif.texnumero), zeroToTwo,
     "an integer in 0..2 (0 none, 1 dice, 2 checkerboard)"},
    {"varsUnif", "utiliseCouleur", TP3_AT(varsUnif.utiliseCouleur), anyNumber, kBool},
    {"varsUnif", "afficheTexelNoir", TP3_AT(varsUnif.afficheTexelNoir), zeroToTwo,
     "an integer in 0..2 (0 black, 1 half-coloured, 2 transparent)"},

    {"scene", "model", TP3_AT(model), modelRange,
     "an integer in 0..6 (cube, torus, sphere, teapot, second cube, cylinder, cone)"},
    {"scene", "lambertByDerivatives", TP3_AT(lambertByDerivatives), anyNumber, kBool, true},
    {"scene", "tessellation", TP3_AT(tessellation), tessellationRange,
     "an integer in 0..256 (0: the model's default)"},
    {"scene", "theta", TP3_AT(theta), thetaRange, "a number in [0,360)"},
    {"scene", "phi", TP3_AT(phi), phiRange, "a number in [-90,90]"},
    {"scene", "modelScale", TP3_AT(modelScale), positive, "a number > 0"},
    {"scene", "showAxes", TP3_AT(showAxes), anyNumber, kBool},
    {"scene", "axesLength", TP3_AT(axesLength), nonNegative, "a number >= 0"},
    {"scene", "showLightMarker", TP3_AT(showLightMarker), anyNumber, kBool},
    {"scene", "wireframe", TP3_AT(wireframe), anyNumber, kBool},
    {"scene", "lens", TP3_AT(lens), zeroToTwo, "an integer in 0..2 (0 frame, 1 exact surface, 2 error map)", true},
    {"scene", "anisotropicFiltering", TP3_AT(anisotropicFiltering), anyNumber, kBool},

    {"view", "cameraDistance", TP3_AT(cameraDistance), positive, "a number > 0"},
    {"view", "perspective", TP3_AT(perspective), anyNumber, kBool},
    {"view", "orthoHalfHeight", TP3_AT(orthoHalfHeight), positive, "a number > 0"},
    {"view", "fovy", TP3_AT(fovy), fovyRange, "a number in (0,180)"},
    {"view", "nearPlane", TP3_AT(nearPlane), positive, "a number > 0"},
    {"view", "farPlane", TP3_AT(farPlane), positive, "a number > 0"},  // and > nearPlane

    {"window", "width", TP3_AT(width), sizeRange, "an integer in 1..16384"},
    {"window", "height", TP3_AT(height), sizeRange, "an integer in 1..16384"},
    {"window", "background", TP3_AT(background), unitRange, "a number in [0,1]"},

    {"animation", "animate", TP3_AT(animate), anyNumber, kBool},
    {"animation", "animPhiStep", TP3_AT(animPhiStep), anyNumber, kNumber},
    {"animation", "animSpotStep", TP3_AT(animSpotStep), anyNumber, kNumber},
    {"animation", "frame", TP3_AT(frame), frameRange, "an integer >= 0"},
    {"animation", "textureSliding", TP3_AT(textureSliding), anyNumber, kBool},
    {"animation", "textureScroll", TP3_AT(textureScroll), scrollRange, "a number in [-100,100]"},
};
#undef TP3_AT

const char* const kGroups[] = {"LightSource", "FrontMaterial", "LightModel", "varsUnif",
                               "scene",       "view",          "window",     "animation"};
constexpr const char* kMatrices = "matrices";

// ---- small text helpers ----

std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

std::string floatText(float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

// The offending JSON value as written, shortened so one error stays one line.
std::string shown(const json& v) {
    if (v.is_number_float() && !std::isfinite(v.get<double>())) return "a non-finite number";
    // dump() recurses once per level: a hostile nested value would overflow the stack.
    if (v.is_object()) return "an object of " + std::to_string(v.size()) + " fields";
    if (v.is_array())
        for (const json& e : v)
            if (e.is_structured()) return "an array of " + std::to_string(v.size()) + " values";
    const std::string t = v.dump();
    return t.size() > 40 ? t.substr(0, 37) + "..." : t;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw StateError(path + ": " + what);
}

[[noreturn]] void expectedGot(const std::string& path, const std::string& expected,
                              const std::string& got) {
    fail(path, "expected " + expected + ", got " + got);
}

// ---- writing ----

// The shortest decimal that reads back as v, as a double: files then show 0.1 rather than
// 0.10000000149011612. Falls back to the exact widening if the double would not round back.
double shortestDouble(float v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    double d = 0;
    std::from_chars(buf, r.ptr, d);
    return float(d) == v ? d : double(v);
}

template <class J>
J toJsonValue(float v) { return J(shortestDouble(v)); }
template <class J>
J toJsonValue(int v) { return J(v); }
template <class J>
J toJsonValue(bool v) { return J(v); }
template <class J, int N>
J toJsonValue(const glm::vec<N, float>& v) {
    J a = J::array();
    for (int i = 0; i < N; ++i) a.push_back(shortestDouble(v[i]));
    return a;
}

template <class J, int C, int R>
J matrixJson(const glm::mat<C, R, float>& m) {  // column-major, as GLSL and glm store it
    J a = J::array();
    for (int c = 0; c < C; ++c)
        for (int r = 0; r < R; ++r) a.push_back(shortestDouble(m[c][r]));
    return a;
}

template <class J>
J matricesJson(const State& s) {
    const FrameMatrices m = computeMatrices(s);
    J j = J::object();
    j["model"] = matrixJson<J>(m.model);
    j["view"] = matrixJson<J>(m.view);
    j["projection"] = matrixJson<J>(m.projection);
    j["normal"] = matrixJson<J>(m.normal);
    return j;
}

// J is json (keys sorted) for stateToJson, ordered_json (table order) for the files.
template <class J>
J toJsonT(const State& in) {
    State s = in;  // the accessors take a mutable State; this copy is only read
    J j = J::object();
    for (const Field& f : kFields)
        j[f.group][f.name] = std::visit([&](auto ref) { return toJsonValue<J>(ref(s)); }, f.ref);
    j[kMatrices] = matricesJson<J>(in);
    return j;
}

// ---- checking a value already in a State (validateState, and the last step of reading) ----

void checkFloat(float v, const std::string& path, const Field& f) {
    if (!std::isfinite(v)) expectedGot(path, f.expected, "a non-finite number");
    if (!f.ok(v)) expectedGot(path, f.expected, floatText(v));
}

void checkValue(float v, const std::string& path, const Field& f) { checkFloat(v, path, f); }
void checkValue(int v, const std::string& path, const Field& f) {
    if (!f.ok(v)) expectedGot(path, f.expected, std::to_string(v));
}
void checkValue(bool, const std::string&, const Field&) {}
template <int N>
void checkValue(const glm::vec<N, float>& v, const std::string& path, const Field& f) {
    for (int i = 0; i < N; ++i) checkFloat(v[i], path + "[" + std::to_string(i) + "]", f);
}

// Constraints between fields, or on a vector as a whole.
void crossChecks(const State& s) {
    if (!(s.farPlane > s.nearPlane))
        expectedGot("view.farPlane", "a number > view.nearPlane (" + floatText(s.nearPlane) + ")",
                    floatText(s.farPlane));
    // normalize() of a zero (or underflowing) direction is NaN in the shaders
    const glm::vec3 d = s.LightSource.spotDirection;
    if (!(double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z >= 1e-20))
        expectedGot("LightSource.spotDirection", "a non-zero vector",
                    "[" + floatText(d.x) + "," + floatText(d.y) + "," + floatText(d.z) + "]");
    // The light is positional (the course's w = 1): the shaders use its xyz as a point.
    if (s.LightSource.position.w != 1.0f)
        expectedGot("LightSource.position[3]", "1 (a positional light)", floatText(s.LightSource.position.w));
    // 1 / (c + l d + q d^2) must stay finite, also at d = 0.
    if (!(s.LightSource.constantAttenuation > 0))
        expectedGot("LightSource.constantAttenuation", "a number > 0",
                    floatText(s.LightSource.constantAttenuation));
}

// ---- reading ----

float readFloat(const json& v, const std::string& path, const Field& f) {
    if (!v.is_number()) expectedGot(path, f.expected, shown(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) expectedGot(path, f.expected, "a non-finite number");
    if (std::fabs(d) > std::numeric_limits<float>::max())
        expectedGot(path, f.expected, shown(v) + " (beyond float range)");
    return float(d);  // range-checked as a float by checkValue, so the State is what is tested
}

void readInto(Ref<float> ref, State& s, const json& v, const std::string& path, const Field& f) {
    ref(s) = readFloat(v, path, f);
}

void readInto(Ref<int> ref, State& s, const json& v, const std::string& path, const Field& f) {
    if (!v.is_number_integer()) expectedGot(path, f.expected, shown(v));
    // every int field has a range well inside int, so the double is exact where it matters
    const double d = v.is_number_unsigned() ? double(v.get<std::uint64_t>())
                                            : double(v.get<std::int64_t>());
    if (!f.ok(d)) expectedGot(path, f.expected, shown(v));
    ref(s) = int(d);
}

void readInto(Ref<bool> ref, State& s, const json& v, const std::string& path, const Field& f) {
    if (!v.is_boolean()) expectedGot(path, f.expected, shown(v));
    ref(s) = v.get<bool>();
}

template <int N>
void readInto(Ref<glm::vec<N, float>> ref, State& s, const json& v, const std::string& path,
              const Field& f) {
    if (!v.is_array() || v.size() != N)
        expectedGot(path, "an array of " + std::to_string(N) + " numbers", shown(v));
    for (int i = 0; i < N; ++i) ref(s)[i] = readFloat(v[i], path + "[" + std::to_string(i) + "]", f);
}

void rejectUnknownKeys(const json& obj, const std::string& path,
                       const std::set<std::string>& allowed) {
    for (const auto& [key, value] : obj.items())
        if (!allowed.count(key)) fail(join(path, key), "unknown field");
}

std::set<std::string> fieldNames(const std::string& group) {
    std::set<std::string> names;
    for (const Field& f : kFields)
        if (group == f.group) names.insert(f.name);
    return names;
}

const json& requireMember(const json& obj, const std::string& path, const std::string& key,
                          const std::string& expected) {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), "missing (expected " + expected + ")");
    return *it;
}

void readGroup(const json& root, const std::string& group, State& s) {
    const json& g = requireMember(root, "", group, "an object");
    if (!g.is_object()) expectedGot(group, "an object", shown(g));
    rejectUnknownKeys(g, group, fieldNames(group));
    for (const Field& f : kFields) {
        if (group != f.group) continue;
        const std::string path = join(group, f.name);
        if (f.optional && !g.contains(f.name)) continue;
        const json& v = requireMember(g, group, f.name, f.expected);
        std::visit([&](auto ref) { readInto(ref, s, v, path, f); }, f.ref);
        std::visit([&](auto ref) { checkValue(ref(s), path, f); }, f.ref);
    }
}

// ---- files ----

// nlohmann keeps the last of two equal keys silently; a state file with both is a mistake.
struct KeyFrame {
    std::set<std::string> keys;
    std::string path;
    std::string last;
};

json::parser_callback_t duplicateKeyGuard() {
    auto frames = std::make_shared<std::vector<KeyFrame>>();
    return [frames](int depth, json::parse_event_t event, json& parsed) {
        using E = json::parse_event_t;
        // The schema is two objects deep; refusing deeper input early also keeps a hostile
        // file from costing memory in proportion to its depth.
        if (depth > 3) throw StateError("the state file nests deeper than its layout allows");
        if (event == E::object_start) {
            const std::string path =
                frames->empty() ? "" : join(frames->back().path, frames->back().last);
            frames->push_back({{}, path, ""});
        } else if (event == E::object_end) {
            frames->pop_back();
        } else if (event == E::key) {
            KeyFrame& f = frames->back();
            f.last = parsed.get<std::string>();
            if (!f.keys.insert(f.last).second) fail(join(f.path, f.last), "duplicate key");
        }
        return true;
    };
}

// nlohmann's what() starts with "[json.exception.parse_error.101] "; the rest is the news.
std::string withoutPrefix(const char* what) {
    const std::string w = what;
    const auto end = w.find("] ");
    return w.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? w.substr(end + 2) : w;
}

json parseFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw StateError("cannot read: is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw StateError(std::string("cannot open: ") + std::strerror(errno));
    try {
        return json::parse(in, duplicateKeyGuard());
    } catch (const json::parse_error& e) {
        throw StateError("invalid JSON (byte " + std::to_string(e.byte) + "): " +
                         withoutPrefix(e.what()));
    } catch (const json::exception& e) {  // e.g. "number overflow parsing '1e999'"
        throw StateError("invalid JSON: " + withoutPrefix(e.what()));
    }
}

}  // namespace

nlohmann::json stateToJson(const State& s) { return toJsonT<json>(s); }

State stateFromJson(const nlohmann::json& j) {
    if (!j.is_object()) expectedGot("(root)", "an object", shown(j));
    std::set<std::string> allowed(std::begin(kGroups), std::end(kGroups));
    allowed.insert(kMatrices);  // derived output: accepted and ignored
    rejectUnknownKeys(j, "", allowed);
    State s;  // every field is overwritten: the table covers them all
    for (const char* group : kGroups) readGroup(j, group, s);
    crossChecks(s);
    return s;
}

void validateState(const State& in) {
    State s = in;  // the accessors take a mutable State; this copy is only read
    for (const Field& f : kFields) {
        const std::string path = join(f.group, f.name);
        std::visit([&](auto ref) { checkValue(ref(s), path, f); }, f.ref);
    }
    crossChecks(s);
}

State loadStateFile(const std::string& path) {
    try {
        return stateFromJson(parseFile(path));
    } catch (const StateError& e) {
        throw StateError(path + ": " + e.what());
    }
}

void saveStateFile(const std::string& path, const State& s) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw StateError(path + ": cannot write: " + std::strerror(errno));
    out << toJsonT<nlohmann::ordered_json>(s).dump(2) << '\n';
    out.close();
    if (!out) throw StateError(path + ": cannot write: " + std::strerror(errno));
}

}  // namespace tp3
