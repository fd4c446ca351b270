#include "controls/controls.h"
#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include "io/state_json.h"

namespace tp3 {
namespace {

// Steps and clamps of REFERENCE.md.
constexpr float kCutoffStep = 2.0f;  // a / z, degrees
constexpr float kCutoffMax = 90.0f;
constexpr float kExponentStep = 0.3f;  // d / e
constexpr float kExponentMax = 89.0f;
constexpr float kShininessFactor = 1.1f;  // j / u
// The course leaves shininess unclamped; the clamp only keeps pow(x, shininess) finite and
// positive (u pressed forever would reach 0, j forever would overflow to inf).
constexpr float kShininessMin = 1e-3f;
constexpr float kShininessMax = 1e4f;
constexpr float kLightStep = 0.3f;             // arrows
constexpr double kTurnPerPixel = 1.0 / 3.0;    // left drag, degrees per pixel
constexpr double kSpotPerPixel = 0.06;         // middle drag
constexpr double kLightPerPixel = 0.03;        // right drag
constexpr float kPhiMax = 90.0f;
constexpr float kAnimThetaStep = 0.3f;
constexpr float kAnimSpotLow = 5.0f;
constexpr float kAnimSpotHigh = 60.0f;
constexpr float kPointLightCutoff = 180.0f;

const char* const kModelNames[ModelCount] = {"cube",        "torus",    "sphere", "teapot",
                                             "second cube", "cylinder", "cone"};
const char* const kIlluminationNames[] = {"Lambert", "Gouraud", "Phong"};
const char* const kTextureNames[] = {"none", "dice", "checkerboard"};
const char* const kBlackTexelNames[] = {"black", "half-coloured", "transparent"};

// ---- helpers ----

std::string num(double v) {  // %g: "17", "1.3", "110" rather than float noise
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string flag(bool b) { return b ? "true" : "false"; }

std::string vecText(const glm::vec3& v) {
    return "(" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ")";
}

// Into [0,360); the float test catches a double just below 360 that rounds up to it.
float wrap360(double degrees) {
    double r = std::fmod(degrees, 360.0);
    if (r < 0) r += 360.0;
    const float f = float(r);
    return f >= 360.0f ? 0.0f : f;
}

float clampPhi(double phi) { return float(std::clamp(phi, double(-kPhiMax), double(kPhiMax))); }

int cycle(int v, int count) { return (v + 1) % count; }

// In a state the spotCutoff is in [0,90] or 180; the keys work in [0,90] (180 + 2 gives 90).
State addCutoff(const State& s, float delta) {
    State r = s;
    r.LightSource.spotCutoff = std::clamp(s.LightSource.spotCutoff + delta, 0.0f, kCutoffMax);
    return r;
}

State addExponent(const State& s, float delta) {
    State r = s;
    r.LightSource.spotExponent =
        std::clamp(s.LightSource.spotExponent + delta, 0.0f, kExponentMax);
    return r;
}

State scaleShininess(const State& s, float factor) {
    State r = s;
    r.FrontMaterial.shininess =
        std::clamp(s.FrontMaterial.shininess * factor, kShininessMin, kShininessMax);
    return r;
}

State moveLight(const State& s, double dx, double dy) {
    State r = s;
    r.LightSource.position.x = float(s.LightSource.position.x + dx);
    r.LightSource.position.y = float(s.LightSource.position.y + dy);
    return r;
}

std::string cutoffMessage(const State& s) { return "spotCutoff = " + num(s.LightSource.spotCutoff); }
std::string exponentMessage(const State& s) {
    return "spotExponent = " + num(s.LightSource.spotExponent);
}
std::string shininessMessage(const State& s) {
    return "shininess = " + num(s.FrontMaterial.shininess);
}
std::string lightMessage(const State& s) {
    return "light position = " + vecText(glm::vec3(s.LightSource.position));
}

const char* const kLensNames[] = {"frame", "exact surface", "error map"};

std::string lensMessage(const State& s) {
    std::string line = "lens = " + std::to_string(s.lens) + " (" + kLensNames[s.lens] + ")";
    if (s.lens != LensFrame && s.model == Teapot)
        line += ": the teapot has no exact shape (tp3-bench's reference for it is a CPU fine mesh); the frame shows";
    return line;
}

// The lens's tessellation steps: powers of two from 8 to 256, since the error depends on it.
State scaleTessellation(const State& s, bool finer) {
    State r = s;
    const int now = s.tessellation > 0 ? s.tessellation : 32;
    r.tessellation = std::clamp(finer ? now * 2 : now / 2, 8, 256);
    return r;
}

std::string tessellationMessage(const State& s) { return "tessellation = " + std::to_string(s.tessellation); }

// ---- the tables ----

const std::vector<KeyEntry> kKeys = {
    {.tokens = {"q", "ESC"},
     .help = "quit",
     .available = true,
     .apply = [](const State& s) { return s; },
     .message = [](const State&) { return std::string("quit"); },
     .action = KeyAction::Quit},
    {.tokens = {"x"},
     .help = "show or hide the axes",
     .available = true,
     .apply = [](const State& s) { State r = s; r.showAxes = !s.showAxes; return r; },
     .message = [](const State& s) { return "showAxes = " + flag(s.showAxes); }},
    {.tokens = {"v"},
     .help = "reload the shaders and rebuild the pipelines",
     .available = true,
     .apply = [](const State& s) { return s; },
     .message = [](const State&) { return std::string("reload shaders"); },
     .action = KeyAction::ReloadShaders},
    {.tokens = {"p"},
     .help = "toggle the projection: orthographic or perspective",
     .available = true,
     .apply = [](const State& s) { State r = s; r.perspective = !s.perspective; return r; },
     .message = [](const State& s) {
         return std::string("projection = ") + (s.perspective ? "perspective" : "orthographic");
     }},
    {.tokens = {"i"},
     .help = "cycle the illumination model: Lambert, Gouraud, Phong",
     .available = true,
     .apply = [](const State& s) {
         State r = s;
         r.varsUnif.typeIllumination = cycle(s.varsUnif.typeIllumination, 3);
         return r;
     },
     .message = [](const State& s) {
         const int t = s.varsUnif.typeIllumination;
         return "typeIllumination = " + std::to_string(t) + " (" + kIlluminationNames[t] + ")";
     }},
    {.tokens = {"r"},
     .help = "toggle the specular model: Phong or Blinn",
     .available = true,
     .apply = [](const State& s) {
         State r = s;
         r.varsUnif.utiliseBlinn = !s.varsUnif.utiliseBlinn;
         return r;
     },
     .message = [](const State& s) {
         const bool b = s.varsUnif.utiliseBlinn;
         return "utiliseBlinn = " + flag(b) + (b ? " (Blinn)" : " (Phong)");
     }},
    {.tokens = {"s"},
     .help = "toggle the spot model: OpenGL or Direct3D",
     .available = true,
     .apply = [](const State& s) {
         State r = s;
         r.varsUnif.utiliseDirect = !s.varsUnif.utiliseDirect;
         return r;
     },
     .message = [](const State& s) {
         const bool d = s.varsUnif.utiliseDirect;
         return "utiliseDirect = " + flag(d) + (d ? " (Direct3D)" : " (OpenGL)");
     }},
    {.tokens = {"a", "=", "+"},
     .help = "widen the spot cone: cutoff +2 degrees, clamped to [0,90]",
     .available = true,
     .apply = [](const State& s) { return addCutoff(s, kCutoffStep); },
     .message = cutoffMessage},
    {.tokens = {"z", "-", "_"},
     .help = "narrow the spot cone: cutoff -2 degrees, clamped to [0,90]",
     .available = true,
     .apply = [](const State& s) { return addCutoff(s, -kCutoffStep); },
     .message = cutoffMessage},
    {.tokens = {"d", "/"},
     .help = "spot exponent +0.3, clamped to [0,89]",
     .available = true,
     .apply = [](const State& s) { return addExponent(s, kExponentStep); },
     .message = exponentMessage},
    {.tokens = {"e", "."},
     .help = "spot exponent -0.3, clamped to [0,89]",
     .available = true,
     .apply = [](const State& s) { return addExponent(s, -kExponentStep); },
     .message = exponentMessage},
    {.tokens = {"j", "]"},
     .help = "shininess x1.1",
     .available = true,
     .apply = [](const State& s) { return scaleShininess(s, kShininessFactor); },
     .message = shininessMessage},
    {.tokens = {"u", "["},
     .help = "shininess /1.1",
     .available = true,
     .apply = [](const State& s) { return scaleShininess(s, 1.0f / kShininessFactor); },
     .message = shininessMessage},
    {.tokens = {"m"},
     .help = "next model: cube, torus, sphere, teapot, second cube, cylinder, cone",
     .available = true,
     .apply = [](const State& s) { State r = s; r.model = cycle(s.model, ModelCount); return r; },
     .message = [](const State& s) { return std::string("model = ") + kModelNames[s.model]; }},
    {.tokens = {"t"},
     .help = "next texture: none, dice, checkerboard",
     .available = true,
     .apply = [](const State& s) {
         State r = s;
         r.varsUnif.texnumero = cycle(s.varsUnif.texnumero, 3);
         return r;
     },
     .message = [](const State& s) {
         const int t = s.varsUnif.texnumero;
         return "texnumero = " + std::to_string(t) + " (" + kTextureNames[t] + ")";
     },
     .feature = "texture"},
    {.tokens = {"o"},
     .help = "next black-texel mode: black, half-coloured, transparent",
     .available = true,
     .apply = [](const State& s) {
         State r = s;
         r.varsUnif.afficheTexelNoir = cycle(s.varsUnif.afficheTexelNoir, 3);
         return r;
     },
     .message = [](const State& s) {
         const int t = s.varsUnif.afficheTexelNoir;
         return "afficheTexelNoir = " + std::to_string(t) + " (" + kBlackTexelNames[t] + ")";
     },
     .feature = "black texels"},
    {.tokens = {"k"},
     .help = "slide the texture over the surface or stop it (report, question 2)",
     .available = true,
     .apply = [](const State& s) {
         State r = s;
         r.textureSliding = !s.textureSliding;
         return r;
     },
     .message = [](const State& s) { return "textureSliding = " + flag(s.textureSliding); }},
    {.tokens = {"c"},
     .help = "use the object's colour with the texture or not",
     .available = true,
     .apply = [](const State& s) {
         State r = s;
         r.varsUnif.utiliseCouleur = !s.varsUnif.utiliseCouleur;
         return r;
     },
     .message = [](const State& s) { return "utiliseCouleur = " + flag(s.varsUnif.utiliseCouleur); },
     .feature = "texture colour"},
    {.tokens = {"g"},
     .help = "toggle wireframe or filled",
     .available = true,
     .apply = [](const State& s) { State r = s; r.wireframe = !s.wireframe; return r; },
     .message = [](const State& s) { return "wireframe = " + flag(s.wireframe); }},
    {.tokens = {"n"},
     .help = "show the normals as colours (debugging)",
     .available = true,
     .apply = [](const State& s) {
         State r = s;
         r.varsUnif.afficheNormales = !s.varsUnif.afficheNormales;
         return r;
     },
     .message = [](const State& s) { return "afficheNormales = " + flag(s.varsUnif.afficheNormales); }},
    {.tokens = {"l"},
     .help = "cycle the accuracy lens: the frame, the exact surface, the error map (not the course's)",
     .available = true,
     .apply = [](const State& s) { State r = s; r.lens = cycle(s.lens, 3); return r; },
     .message = lensMessage},
    {.tokens = {"1"},
     .help = "halve the tessellation, down to 8 (not the course's; 0, the default, counts as 32)",
     .available = true,
     .apply = [](const State& s) { return scaleTessellation(s, false); },
     .message = tessellationMessage},
    {.tokens = {"2"},
     .help = "double the tessellation, up to 256 (not the course's; 0, the default, counts as 32)",
     .available = true,
     .apply = [](const State& s) { return scaleTessellation(s, true); },
     .message = tessellationMessage},
    {.tokens = {"SPACE"},
     .help = "start or stop the animation",
     .available = true,
     .apply = [](const State& s) { State r = s; r.animate = !s.animate; return r; },
     .message = [](const State& s) { return "animate = " + flag(s.animate); }},
    {.tokens = {"0"},
     .help = "reset the model rotation and the light (position, direction, cutoff)",
     .available = true,
     .apply = resetView,
     .message = [](const State&) {
         return std::string("theta = 0, phi = 0, light position, spotDirection and spotCutoff reset");
     }},
    {.tokens = {"LEFT"},
     .help = "move the light: x -0.3",
     .available = true,
     .apply = [](const State& s) { return moveLight(s, -kLightStep, 0); },
     .message = lightMessage},
    {.tokens = {"RIGHT"},
     .help = "move the light: x +0.3",
     .available = true,
     .apply = [](const State& s) { return moveLight(s, kLightStep, 0); },
     .message = lightMessage},
    {.tokens = {"UP"},
     .help = "move the light: y +0.3",
     .available = true,
     .apply = [](const State& s) { return moveLight(s, 0, kLightStep); },
     .message = lightMessage},
    {.tokens = {"DOWN"},
     .help = "move the light: y -0.3",
     .available = true,
     .apply = [](const State& s) { return moveLight(s, 0, -kLightStep); },
     .message = lightMessage},
};

const std::vector<DragEntry> kDrags = {
    {.token = "LMB",
     .values = 2,
     .help = "left drag: turn the model, theta -= dx/3 (wraps), phi -= dy/3 (clamped to [-90,90])",
     .apply = [](const State& s, double dx, double dy) {
         State r = s;
         r.theta = wrap360(s.theta - dx * kTurnPerPixel);
         r.phi = clampPhi(s.phi - dy * kTurnPerPixel);
         return r;
     },
     .message = [](const State& s) { return "theta = " + num(s.theta) + ", phi = " + num(s.phi); }},
    {.token = "MMB",
     .values = 2,
     .help = "middle drag: aim the spot, direction x += 0.06 dx, y -= 0.06 dy",
     .apply = [](const State& s, double dx, double dy) {
         State r = s;
         r.LightSource.spotDirection.x = float(s.LightSource.spotDirection.x + kSpotPerPixel * dx);
         r.LightSource.spotDirection.y = float(s.LightSource.spotDirection.y - kSpotPerPixel * dy);
         return r;
     },
     .message = [](const State& s) { return "spotDirection = " + vecText(s.LightSource.spotDirection); }},
    {.token = "RMB",
     .values = 2,
     .help = "right drag: move the light, x += 0.03 dx, y -= 0.03 dy",
     .apply = [](const State& s, double dx, double dy) {
         return moveLight(s, kLightPerPixel * dx, -kLightPerPixel * dy);
     },
     .message = lightMessage},
    {.token = "WHEEL",
     .values = 1,
     .help = "wheel: spot cutoff += n degrees, clamped to [0,90]",
     .apply = [](const State& s, double n, double) {
         State r = s;
         const double c = std::clamp(s.LightSource.spotCutoff + n, 0.0, double(kCutoffMax));
         r.LightSource.spotCutoff = float(c);
         return r;
     },
     .message = cutoffMessage},
};

// ---- parsing ----

std::string quoted(std::string_view token) { return "'" + std::string(token) + "'"; }

[[noreturn]] void unknownInput(std::string_view token) {
    throw InputError("unknown input " + quoted(token) + " (see the key list of --help)");
}

// A finite decimal number; a leading '+' is accepted, as a user might write "+3".
double parseNumber(std::string_view text, std::string_view token) {
    std::string_view t = text;
    if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
    double v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range)
        throw InputError("input " + quoted(token) + ": number " + quoted(text) + " is out of range");
    if (ec != std::errc() || end != t.data() + t.size())
        throw InputError("input " + quoted(token) + ": " + quoted(text) + " is not a number");
    if (!std::isfinite(v))  // from_chars reads "nan" and "inf"
        throw InputError("input " + quoted(token) + ": non-finite number " + quoted(text));
    return v;
}

std::vector<double> parseNumbers(std::string_view list, std::string_view token) {
    std::vector<double> values;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = list.find(',', start);
        values.push_back(parseNumber(list.substr(start, comma - start), token));
        if (comma == std::string_view::npos) return values;
        start = comma + 1;
    }
}

const DragEntry* findDrag(std::string_view name) {
    for (const DragEntry& d : kDrags)
        if (d.token == name) return &d;
    return nullptr;
}

const KeyEntry* findKey(std::string_view token) {
    for (const KeyEntry& k : kKeys)
        if (std::find(k.tokens.begin(), k.tokens.end(), token) != k.tokens.end()) return &k;
    return nullptr;
}

std::string dragForm(const DragEntry& d) { return d.token + (d.values == 2 ? ":dx,dy" : ":n"); }

// A drag's size is unbounded, so its result is checked against the State's ranges (a light
// pushed beyond float range would be inf). Keys are steps and clamps and need no check.
InputResult applyDrag(const State& s, const DragEntry& d, std::string_view token) {
    const std::size_t colon = token.find(':');
    if (colon == std::string_view::npos)
        throw InputError("malformed input " + quoted(token) + ": expected " + dragForm(d));
    const std::vector<double> v = parseNumbers(token.substr(colon + 1), token);
    if (int(v.size()) != d.values)
        throw InputError("malformed input " + quoted(token) + ": expected " + dragForm(d));
    InputResult r;
    r.state = d.apply(s, v[0], d.values == 2 ? v[1] : 0.0);
    try {
        validateState(r.state);
    } catch (const StateError& e) {
        throw InputError("input " + quoted(token) + " gives an invalid state: " + e.what());
    }
    r.message = d.message(r.state);
    return r;
}

InputResult applyKey(const State& s, const KeyEntry& k, std::string_view token) {
    if (!k.available)
        throw InputError("key " + quoted(token) + " (" + k.feature + ") is not available yet");
    InputResult r;
    r.state = k.apply(s);
    r.message = k.message(r.state);
    r.quit = k.action == KeyAction::Quit;
    r.reloadShaders = k.action == KeyAction::ReloadShaders;
    return r;
}

// The spot's animation: between 5 and 60 degrees it bounces at the ends; a cone left wider or
// narrower by the keys glides back into that range instead of jumping; a point light (180) has
// no cone to animate.
void animateCutoff(float& cutoff, float& step) {
    if (cutoff == kPointLightCutoff) return;
    if (cutoff > kAnimSpotHigh) {
        step = -std::fabs(step);
        cutoff = std::max(kAnimSpotHigh, cutoff + step);
    } else if (cutoff < kAnimSpotLow) {
        step = std::fabs(step);
        cutoff = std::min(kAnimSpotLow, cutoff + step);
    } else {
        cutoff += step;
        if (cutoff >= kAnimSpotHigh) { cutoff = kAnimSpotHigh; step = -std::fabs(step); }
        if (cutoff <= kAnimSpotLow) { cutoff = kAnimSpotLow; step = std::fabs(step); }
    }
}

// phi bounces at +-90: it stops at the end and its step turns around.
void animatePhi(float& phi, float& step) {
    phi += step;
    if (phi >= kPhiMax) { phi = kPhiMax; step = -std::fabs(step); }
    if (phi <= -kPhiMax) { phi = -kPhiMax; step = std::fabs(step); }
}

}  // namespace

const std::vector<KeyEntry>& controlsTable() { return kKeys; }
const std::vector<DragEntry>& dragTable() { return kDrags; }

InputResult applyInput(const State& s, std::string_view token) {
    if (const KeyEntry* k = findKey(token)) return applyKey(s, *k, token);
    const DragEntry* d = findDrag(token.substr(0, token.find(':')));
    if (!d) unknownInput(token);
    return applyDrag(s, *d, token);
}

State withKeys(State s, std::string_view keys) {
    for (const std::string& token : splitInputs(keys)) s = applyInput(s, token).state;
    return s;
}

std::vector<std::string> splitInputs(std::string_view keys) {
    std::vector<std::string> tokens;
    std::string current;
    for (const char c : keys) {
        if (!std::isspace(static_cast<unsigned char>(c))) {
            current += c;
        } else if (!current.empty()) {
            tokens.push_back(current);
            current.clear();
        }
    }
    if (!current.empty()) tokens.push_back(current);
    return tokens;
}

State advanceAnimation(const State& s) {
    State r = s;
    r.frame = s.frame < INT_MAX ? s.frame + 1 : s.frame;
    if (!s.animate) return r;
    r.theta = wrap360(double(s.theta) + kAnimThetaStep);
    animatePhi(r.phi, r.animPhiStep);
    animateCutoff(r.LightSource.spotCutoff, r.animSpotStep);
    return r;
}

bool pictureMoves(const State& s) { return s.animate || s.textureSliding; }

State resetView(const State& s) {
    const State defaults;
    State r = s;
    r.theta = defaults.theta;
    r.phi = defaults.phi;
    r.LightSource.position = defaults.LightSource.position;
    r.LightSource.spotDirection = defaults.LightSource.spotDirection;
    r.LightSource.spotCutoff = defaults.LightSource.spotCutoff;
    return r;
}

std::string controlsHelp() {
    std::string text;
    auto line = [&text](std::string keys, const std::string& help) {
        keys.resize(std::max<std::size_t>(keys.size() + 1, 14), ' ');
        text += "  " + keys + help + "\n";
    };
    for (const KeyEntry& k : kKeys) {
        std::string keys;
        for (const std::string& t : k.tokens) keys += (keys.empty() ? "" : " ") + t;
        line(keys, k.help + (k.available ? "" : " (not available yet)"));
    }
    for (const DragEntry& d : kDrags) line(dragForm(d), d.help);
    return text;
}

}  // namespace tp3
