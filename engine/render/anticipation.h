// Hybrid in the window: the variants one key away are built and first drawn before the key, in
// the idle time between paced frames, so that the key's frame switches straight to a ready
// pipeline. Without it, a key's first frames are drawn by über (2-3x a variant's frame on
// lavapipe) while a worker, competing with them for the cores, builds the variant.
//
// "One key away": each key of the controls table applied to the current state; the keys whose
// state draws with other variants are the neighbours, in the table's order, as many as the
// variant cache can hold beside the current frame's (they and the frame's own are pinned: the
// eviction passes over them). Their workers run at idle priority; an off-screen first draw
// (llvmpipe compiles there, on the queue thread, and a frame submitted meanwhile waits) starts
// only where the time left before the next frame is due holds what the last ones cost, or
// where nothing on screen moves (the window's judgement: tools/window/pacing.h sceneStill).
#pragma once
#include <vector>
#include "render/renderer.h"
#include "scene/state.h"

namespace tp3 {

// A state one key away, and the variants it draws with (variantKeysOf).
struct Neighbour {
    State state;
    std::vector<PipelineKey> keys;
};
// The states one key away from current whose variants are not all current's, at most room new
// variants in all, in the controls table's order (keys that quit, reload or are not available
// are left out; so are the states whose variants an earlier neighbour already has).
std::vector<Neighbour> neighbourStates(const Renderer& r, const State& current, size_t room);

// One step: starts the workers of the first neighbour whose variants are missing (one
// neighbour at a time, none while another worker runs), or first-draws off-screen the first
// whose variants are all made and whose first draw fits: secondsLeft (until the next frame is
// due) holds what it will cost (render/first_draws.h firstDrawSeconds), or still. Returns whether it did anything. Hybrid with warm
// draws only (elsewhere: false, nothing done).
bool anticipateStep(Renderer& r, const State& current, double secondsLeft, bool still);

}  // namespace tp3
