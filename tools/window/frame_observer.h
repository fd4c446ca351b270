// What the window's loop (window/main_loop.h) tells, and asks, whatever watches or drives it
// from outside: the soak, the key table's scripted keys and the bench's stopwatch
// (tools/bench/window/) are observers, so the window itself knows nothing of them. Every hook
// does nothing by default.
#pragma once
#include "scene/state.h"
#include "window/app.h"
#include "window/presenter.h"

namespace tp3w {

class FrameObserver {
public:
    virtual ~FrameObserver() = default;

    // Once the --keys are applied, before the first frame; paced: the loop waits for each
    // frame's due time (window/pacing.h).
    virtual void loopStarts(bool /*paced*/) {}
    // Once per loop turn, before the window's input is drained, with the frames presented so
    // far (a frame that is retried comes again with the same count): may queue inputs
    // (app.input), resize the window or change the state s.
    virtual void beforeFrame(App& /*app*/, tp3::State& /*s*/, int /*presented*/) {}
    // After each presented frame (s: the state it drew), with the count so far.
    virtual void afterFrame(App& /*app*/, int /*presented*/, const tp3::State& /*s*/) {}
    // Whether frame (1 for the first presented) is to be read back, and that frame as shown.
    virtual bool wantsCapture(int /*frame*/) const { return false; }
    virtual void captured(int /*frame*/, const tp3::State& /*s*/, const Capture& /*c*/) {}
    // However the loop ended (returned, or threw: a hook's own exception included), once it
    // had started.
    virtual void loopEnded() {}
};

}  // namespace tp3w
