// The soak's frame times (it exists to catch frames that stall the window): each presented frame's wall time, the inputs given since the
// previous frame, and the stall check.
//
// A frame's time runs from the end of the previous frame (after it was presented) to the end of
// this one, so it holds the inputs' own cost (key v's recompile, a resize) as well as the
// drawing. With a log file, each frame is one line, written and flushed as it ends, so a run
// that slows down shows where while it is still slow:
//   <frame> <ms> <inputs since the previous frame, or ->
// After the warm-up a stall is a frame over kStallMs and over kStallFactor times the median of
// the checked frames before it (from kMedianFrames of them on): the larger of the two is the
// limit, so that it grows on a slower machine (the sanitizers' build) but a heavy scene is no
// stall (the teapot in wireframe through the geometry stage takes 100-260 ms here against a
// median frame of 5 ms). It is reported at once, with the frames before it and their inputs.
// A frame in which key v recompiled the shaders is the user's request to wait (a second or so
// here: glslang, then the pipelines built again); it has its own limit, kReloadStallMs, so a
// reload that hangs still fails, and is left out of the median. The summary gives the median
// and the worst checked frame, and the worst reload frame.
#pragma once
#include <cstdio>
#include <deque>
#include <functional>
#include <optional>
#include <queue>
#include <string>
#include <vector>
#include "scene/state.h"

namespace tp3w {

class FrameTimes {
public:
    static constexpr double kStallMs = 1000.0;
    static constexpr double kStallFactor = 50.0;
    static constexpr double kReloadStallMs = 10000.0;
    static constexpr int kMedianFrames = 100;  // the median of fewer is not a baseline yet
    static constexpr int kHistory = 8;         // frames shown before a stall

    // logPath: the per-frame log ("" for none); it is created or truncated (throws on failure).
    explicit FrameTimes(const std::string& logPath);
    FrameTimes(const FrameTimes&) = delete;
    FrameTimes& operator=(const FrameTimes&) = delete;
    ~FrameTimes();

    // Restarts the clock: the next frame is timed from now (before the first frame).
    void start();
    // The same mid-run, after a wait that is not the frame's (the soak's memory readings).
    void restartFrame() { start(); }
    // An input given before the next frame ("t", "LMB:3,-2", "resize 300x200").
    void input(const std::string& what);
    enum class Check {
        None,    // the warm-up: logged only
        Frame,   // counts for the median, the worst frame and the stall check
        Reload,  // key v was pressed before it: its own limit (kReloadStallMs)
    };
    // Frame `frame` (1-based) has been presented; s is the state it drew. Returns the stall
    // report (several lines) if this frame is a stall.
    std::optional<std::string> presented(int frame, const tp3::State& s, Check check);
    // The states of the last frames (oldest first), for reproducing a stall with tp3-dump.
    const std::deque<std::pair<int, tp3::State>>& recentStates() const { return states_; }

    // "median frame X ms, worst frame N: Y ms (K frames after the warm-up)"; or a note when
    // no frame was checked.
    std::string summary() const;
    int checkedFrames() const { return checked_; }

private:
    double median() const;
    void push(double ms);

    std::FILE* log_ = nullptr;
    double lastEnd_ = 0.0;  // seconds on the steady clock
    std::string pending_;   // inputs since the last frame
    struct Line {
        int frame;
        double ms;
        std::string inputs;
    };
    std::deque<Line> history_;
    std::deque<std::pair<int, tp3::State>> states_;
    // Running median: the lower half in a max-heap, the upper half in a min-heap.
    std::priority_queue<double> low_;
    std::priority_queue<double, std::vector<double>, std::greater<double>> high_;
    int checked_ = 0;
    int worstFrame_ = 0;
    double worstMs_ = -1.0;
    int worstReloadFrame_ = 0;
    double worstReloadMs_ = -1.0;
};

}  // namespace tp3w
