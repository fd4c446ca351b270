// The key table's scripted keys (tp3 --bench): the sequence, and what presses it in a running
// window. The keys go into the window's own InputQueue (InputQueue::token), which the main loop
// drains through the controls table exactly as it does the GLFW callbacks' tokens; they are not
// sent through the X server (tools/bench/measure/key_run.sh does that, with xdotool).
#pragma once
#include <chrono>
#include <string>
#include <vector>
#include "window/frame_observer.h"

namespace tp3w {

// Every key of the controls table that changes what is drawn, each pressed where it does: the
// illumination models, Blinn, the spot, shininess, axes, projection and the light first; then a
// texture (t) so that c, k and o show, o twice to make black texels transparent (the costliest
// state), and i, r, g and n (twice: normals as colours hide the texture) pressed there, t and o
// again; SPACE starts the animation so that 0 has a rotation to reset; v reloads the shaders;
// m last, since it leaves the model. Not in it: q and ESC (they quit), l, 1 and 2 (not the
// course's), the aliases (=, +, -, _, /, ., ], [: the same keys) and the mouse.
const std::vector<std::string>& keySequence();
// The sequence as one line, space-separated (as --keys takes it).
std::string keySequenceLine();

constexpr double kFirstKeyS = 1.5;  // after the first frame
constexpr double kKeyGapS = 0.7;    // between two keys, and from the last key to the end

// Presses `keys` in a window, as the loop's observer (window/frame_observer.h), after each
// presented frame: the first key kFirstKeyS after the first frame, each next one gap seconds
// after the one before (as key_run.sh's sleeps: a slow frame delays the keys after it rather
// than bunching them, so each key has frames of its own, as the table needs); then, gap
// seconds after the last, q.
class KeyScript final : public FrameObserver {
public:
    KeyScript(std::vector<std::string> keys, double gapS);
    void afterFrame(App& app, int presented, const tp3::State& s) override;

private:
    using Clock = std::chrono::steady_clock;
    std::vector<std::string> keys_;
    double gapS_;
    Clock::time_point due_{};
    bool started_ = false;
    size_t next_ = 0;
    bool quit_ = false;
};

}  // namespace tp3w
