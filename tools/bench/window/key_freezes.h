// Whether a key froze the window, from a run's frame log (tp3 --frame-log): the rule of
// tools/bench/measure/freezes.py, with its definitions, so the bench and the script agree.
//
// A key is a frame that applied inputs, other than the first frame (whose inputs are --keys'),
// presented more than 0.5 s after the first. For the key presented at t:
//   worst:  the longest present interval ending at a frame presented from the key's frame
//           (its own interval included) to t + 300 ms;
//   steady: the median frame_ms of the frames after it presented from t + 350 ms to the next
//           key (to the last frame for the last key); 0 when there are none;
//   before: the median frame_ms of the frames before the key's frame presented in the 350 ms
//           up to the last of them (the key's frame may itself be the freeze, so the span
//           ends where the key's frame began, not at t);
//   froze:  worst > 33 ms and worst > 2 x steady (a heavier state alone is no freeze).
// Medians of an even count are the mean of the middle two, as Python's statistics.median.
#pragma once
#include <string>
#include <vector>
#include "window/frame_log.h"

namespace tp3w {

struct KeyFreeze {
    std::string key;          // the frame's inputs
    double presentMs = 0;     // when the key's frame was presented
    double worstMs = 0;
    double steadyMs = 0;
    double beforeMs = 0;
    bool froze = false;
};

constexpr double kFreezeMs = 33.0;        // two frames at 60 Hz
constexpr double kFreezeFactor = 2.0;     // times the steady frame
constexpr double kFreezeWindowMs = 300.0;
constexpr double kSteadyFromMs = 350.0;   // also the span of "before"
constexpr double kFirstKeyAfterMs = 500.0;

std::vector<KeyFreeze> keyFreezes(const std::vector<LoggedFrame>& frames);

// The median as Python's statistics.median; 0 for none.
double medianOf(std::vector<double> v);

}  // namespace tp3w
