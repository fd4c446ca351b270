// A one-line progress bar on the terminal (stderr), silent when stderr is not a terminal so
// that logs and ctest output stay clean.
#pragma once
#include <chrono>
#include <string>

namespace tp3::bench {

class Progress {
public:
    explicit Progress(size_t total);
    // Redraws the bar before case `done` (0-based) starts; label says what it is.
    void update(size_t done, const std::string& label);
    // A line of its own above the bar (the reference's slow steps).
    void note(const std::string& line);
    void finish();

private:
    size_t total_;
    bool tty_;
    std::chrono::steady_clock::time_point start_;
    size_t lastWidth_ = 0;
};

}  // namespace tp3::bench
