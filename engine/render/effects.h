// The effects a frame really needs, derived from its State. Specialized pipelines are keyed by
// this set; its fields are the shaders' specialization constants (shaders/blocks.glsl).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include "scene/state.h"

namespace tp3 {

enum class Shading {
    Uber,         // one pipeline per stage layout; the shaders read every switch from uniforms
    Specialized,  // one pipeline per effect set, switches folded by specialization constants
    Hybrid,       // specialized, drawing with the über pipeline while a variant is being built
};
// "uber", "specialized", "hybrid" (the --shading choices, tools/cli_args.cpp).
const char* shadingName(Shading s);

struct Effects {
    // The statement's switches.
    int illumination = Phong;
    bool blinn = false;
    bool direct3D = false;
    bool normalsAsColour = false;
    bool textured = false;
    int blackTexel = BlackTexelBlack;
    // What the scene's constants make trivial when false.
    bool spot = true;               // spotCutoff < 180
    bool distanceAttenuation = false;  // a linear or quadratic coefficient
    bool specular = true;           // a non-zero specular product
    bool localViewer = false;
    bool twoSide = false;
    bool sceneColour = false;       // emission or scene ambient x material ambient
    bool lambertDerivatives = false;  // Lambert's face normal from derivatives, not a geometry stage
    auto operator<=>(const Effects&) const = default;
};

// Canonical: a switch the frame does not use takes a fixed value, so states that draw the same
// share one variant (no texture: no black-texel mode; normals as colour: no lighting switches;
// no spot: no spot style; no specular: neither its model nor the viewer's position). Whether the
// material colour is used (key c) is not an effect: the CPU folds it into the light products.
Effects effectsOf(const State& s);
// The values of constant_id 0..13 (see shaders/blocks.glsl); -1 everywhere for the über path.
// guards false: the numerical guards compiled out (constant 13), for the benchmark only.
using SpecializationValues = std::array<int32_t, 14>;
SpecializationValues specializationOf(const Effects& e, bool guards = true);
constexpr SpecializationValues kUberSpecialization{-1, -1, -1, -1, -1, -1, -1,
                                                  -1, -1, -1, -1, -1, -1, -1};
// e.g. "Phong+Blinn+D3D+dice/half" for logs and tests.
std::string describe(const Effects& e);

}  // namespace tp3
