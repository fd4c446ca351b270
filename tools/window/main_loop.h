// The window's loop: events, the inputs through the controls table, one frame through the
// presenter, the title. Shared by tp3 and its --bench, which watch it through a FrameObserver.
#pragma once
#include "scene/state.h"
#include "window/app.h"
#include "window/frame_observer.h"
#include "window/options.h"

namespace tp3w {

// Applies o.keys, then draws until the window closes, q or ESC, or o.frames frames. s: the
// starting state; its width and height become each frame's size in pixels (the framebuffer's),
// never the window's size in screen coordinates. observer (if any) is told of each loop turn
// and presented frame (window/frame_observer.h).
void runWindow(App& app, const Options& o, tp3::State s, FrameObserver* observer = nullptr);

}  // namespace tp3w
