// The State as JSON: the --state / --dump-state files of tp3-dump and the tests' fixtures.
//
// Layout (every key required on read, no other key allowed; "matrices" is optional and ignored):
//   "LightSource":   ambient, diffuse, specular, position (4 numbers each), spotDirection (3),
//                    spotExponent, spotCutoff, constantAttenuation, linearAttenuation,
//                    quadraticAttenuation
//   "FrontMaterial": emission, ambient, diffuse, specular (4 numbers each), shininess
//   "LightModel":    ambient (4 numbers), localViewer, twoSide (booleans)
//   "varsUnif":      typeIllumination, utiliseBlinn, utiliseDirect, afficheNormales, texnumero,
//                    utiliseCouleur, afficheTexelNoir (ints and booleans, as in the shaders)
//   "scene":         model, tessellation (ints), theta, phi, modelScale (numbers),
//                    showAxes, axesLength, showLightMarker, wireframe
//   "view":          cameraDistance, perspective, orthoHalfHeight, fovy, nearPlane, farPlane
//   "window":        width, height (ints), background (4 numbers)
//   "animation":     animate, animPhiStep, animSpotStep, frame
//   "matrices":      written only: model, view, projection (16 numbers each) and normal (9),
//                    column-major, from computeMatrices(), for tools that check the maths.
// The four uniform blocks keep the names of the course's shaders; the other groups use the
// State's member names. Floats are written as the shortest decimal that reads back as the same
// float (0.1, not 0.10000000149011612), so a round trip is exact.
//
// Reading is strict: ints must be JSON integers, booleans JSON booleans, numbers finite and
// within float range, and every value within its range (the ranges are in state_json.cpp's
// field table, next to each field). Errors name the field by its JSON path, e.g.
//   LightSource.spotCutoff: expected a number in [0,90] or 180, got 200
#pragma once
#include <stdexcept>
#include <string>
#include <nlohmann/json.hpp>
#include "scene/state.h"

namespace tp3 {

struct StateError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

nlohmann::json stateToJson(const State& s);
// Throws StateError naming the first offending field.
State stateFromJson(const nlohmann::json& j);
// The checks of stateFromJson applied to a State already in memory (same messages).
void validateState(const State& s);

// Errors name the file; a JSON syntax error also gives nlohmann's byte, line and column.
State loadStateFile(const std::string& path);
// Pretty-printed with 2 spaces, keys in the order of the layout above.
void saveStateFile(const std::string& path, const State& s);

}  // namespace tp3
