// The keys and mouse gestures: the one table where every input's effect is written. The window
// front end (GLFW callbacks) and tp3-dump --keys both go through applyInput, so a key does the
// same thing in both.
//
// Input tokens: a key ("i", "SPACE", "ESC", "LEFT", "RIGHT", "UP", "DOWN", "0", "=", "+", "-",
// "_", "/", ".", "]", "[", ...: the tokens of controlsTable(), case-sensitive), a drag
// "LMB:dx,dy" / "MMB:dx,dy" / "RMB:dx,dy" (pixels, may be negative, decimals allowed) or a wheel
// step "WHEEL:n" (see dragTable()).
#pragma once
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
#include "scene/state.h"

namespace tp3 {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct InputResult {
    State state;
    std::string message;  // one console line saying the new value, e.g. "spotCutoff = 17"
    bool quit = false;
    bool reloadShaders = false;  // key v: the front end rebuilds its pipelines
};

// What a key asks of the front end beyond its new State.
enum class KeyAction { None, Quit, ReloadShaders };

struct KeyEntry {
    std::vector<std::string> tokens;  // the key and its aliases, e.g. {"a", "=", "+"}
    std::string help;                 // English, one line
    bool available;                   // false: the key is refused with a message naming it
    State (*apply)(const State&);
    std::string (*message)(const State& after);  // the console line, from the new state
    KeyAction action = KeyAction::None;
    std::string feature = {};  // names the feature in the "not available yet" error
};

struct DragEntry {
    std::string token;  // "LMB", "MMB", "RMB" (token "LMB:dx,dy") or "WHEEL" (token "WHEEL:n")
    int values;         // numbers after the colon: 2 for a drag, 1 for the wheel
    std::string help;
    State (*apply)(const State&, double dx, double dy);  // dy is 0 for the wheel
    std::string (*message)(const State& after);
};

const std::vector<KeyEntry>& controlsTable();
const std::vector<DragEntry>& dragTable();

// Throws InputError naming the token for an unknown token, a malformed drag, a non-finite
// number, a result outside the State's ranges (e.g. a drag so large the light position
// overflows float) or a key whose feature is not available yet
// ("key 't' (texture) is not available yet").
InputResult applyInput(const State& s, std::string_view token);
std::vector<std::string> splitInputs(std::string_view keys);  // whitespace separated
// Every token of keys applied in order (quit and reload requests ignored); throws InputError.
State withKeys(State s, std::string_view keys);

// One frame of the SPACE animation (REFERENCE.md): theta += 0.3 (wrapping), phi += animPhiStep
// bouncing at +-90, spotCutoff += animSpotStep bouncing between 5 and 60; frame += 1 always,
// the rest only while animate is set.
State advanceAnimation(const State& s);
// Whether the frames change by themselves, input or not (the animation, a sliding texture).
bool pictureMoves(const State& s);
// Key 0: theta = phi = 0 and the light's position, spotDirection and spotCutoff back to their
// defaults. Nothing else (the other light and material parameters, the model, the projection,
// cameraDistance) changes.
State resetView(const State& s);

// The tables as text, one line per entry, for --help and the window's console.
std::string controlsHelp();

}  // namespace tp3
