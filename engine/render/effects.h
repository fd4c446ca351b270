// The effects a frame really needs, derived from its State. Specialized pipelines are keyed by
// this set; its fields are the shaders' specialization constants.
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
    int illumination = Phong;
    bool blinn = false;
    bool direct3D = false;
    bool normalsAsColour = false;
    bool textured = false;
    bool materialColour = true;
    int blackTexel = BlackTexelBlack;
    auto operator<=>(const Effects&) const = default;
};

// Canonical: a switch the frame does not use takes a fixed value, so states that draw the same
// share one variant (no texture: no black-texel mode; normals as colour: no lighting switches).
Effects effectsOf(const State& s);
// The values of constant_id 0..6 (see shaders/blocks.glsl); -1 everywhere for the über path.
using SpecializationValues = std::array<int32_t, 7>;
SpecializationValues specializationOf(const Effects& e);
constexpr SpecializationValues kUberSpecialization{-1, -1, -1, -1, -1, -1, -1};
// e.g. "Phong+Blinn+D3D+dice/half" for logs and tests.
std::string describe(const Effects& e);

}  // namespace tp3
