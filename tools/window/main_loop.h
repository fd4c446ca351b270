// The window's loop: events, the inputs through the controls table, one frame through the
// presenter, the title. Shared by tp3 and its --bench.
#pragma once
#include <functional>
#include "scene/state.h"
#include "window/app.h"
#include "window/options.h"

namespace tp3w {

// Applies o.keys, then draws until the window closes, q or ESC, or o.frames frames. s: the
// starting state; its width and height become each frame's size in pixels (the framebuffer's),
// never the window's size in screen coordinates. afterFrame (if any) runs after each presented
// frame with the count so far.
void runWindow(App& app, const Options& o, tp3::State s,
               const std::function<void(int presented)>& afterFrame = {});

}  // namespace tp3w
