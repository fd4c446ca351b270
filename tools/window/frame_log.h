// tp3 --frame-log FILE: one line per presented frame, so that a run (interactive, or scripted
// with --keys and --frames) shows when each frame reached the window and what it cost:
//   frame<TAB>present_ms<TAB>frame_ms<TAB>inputs
// present_ms: when the frame was handed to the window, in ms since the window opened (steady
// clock); frame_ms: the main thread's time drawing it (prepare, record, submit, wait, present);
// inputs: the tokens that frame applied, as --keys writes them, space-separated (empty: none).
// The interval between two present_ms is what the user sees as a freeze.
#pragma once
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace tp3w {

// One line of the log, read back (the bench's key table).
struct LoggedFrame {
    int frame = 0;
    double presentMs = 0, frameMs = 0;
    std::string inputs;
};
// Reads a log written by FrameLog; throws std::runtime_error naming the file and line when it
// cannot be read or a line is malformed.
std::vector<LoggedFrame> readFrameLog(const std::string& path);

class FrameLog {
public:
    using Clock = std::chrono::steady_clock;
    // path "" logs nothing; otherwise the file is created or truncated (throws on failure).
    // opened: when the window opened (present_ms counts from it).
    FrameLog(const std::string& path, Clock::time_point opened);
    FrameLog(const FrameLog&) = delete;
    FrameLog& operator=(const FrameLog&) = delete;
    ~FrameLog();
    bool enabled() const { return file_ != nullptr; }
    // A token the next frame applies.
    void input(const std::string& token);
    // Frame `frame` (1-based) was presented now; drawing it began at drawStart.
    void presented(int frame, Clock::time_point drawStart);

private:
    std::FILE* file_ = nullptr;
    Clock::time_point opened_;
    std::string pending_;
};

}  // namespace tp3w
