#include "bench/window/key_script.h"
#include <utility>
#include "window/input.h"

namespace tp3w {

const std::vector<std::string>& keySequence() {
    static const std::vector<std::string> keys = {
        "i", "i", "r", "s", "a", "z", "d", "e", "j", "u", "x", "p", "LEFT", "UP", "RIGHT", "DOWN",
        "t", "c", "k", "o", "o",                 // dice, no colour, sliding; black texels transparent
        "i", "r", "g", "n", "n", "t", "o",        // there; then opaque again
        "SPACE", "0", "v", "m"};
    return keys;
}

std::string keySequenceLine() {
    std::string line;
    for (const std::string& k : keySequence()) line += (line.empty() ? "" : " ") + k;
    return line;
}

KeyScript::KeyScript(std::vector<std::string> keys, double gapS) : keys_(std::move(keys)), gapS_(gapS) {}

void KeyScript::afterFrame(App& app, int, const tp3::State&) {
    InputQueue& queue = app.input;
    const Clock::time_point now = Clock::now();
    if (!started_) {
        due_ = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kFirstKeyS));
        started_ = true;
        return;
    }
    if (quit_ || now < due_) return;
    if (next_ < keys_.size()) {
        queue.token(keys_[next_++]);
    } else {
        queue.token("q");
        quit_ = true;
    }
    due_ = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(gapS_));
}

}  // namespace tp3w
