// How often the window draws. Interactive, at most at the monitor's refresh rate: frames beyond
// it are never seen, and on a CPU device each costs both cores. --max-fps N sets the rate (0:
// unpaced); with --frames N (tests, the bench) it is unpaced unless --max-fps says otherwise.
#pragma once
#include <optional>
#include <string>
#include "scene/state.h"

namespace tp3w {

constexpr int kDefaultRefreshRate = 60;  // when the monitor does not say (Xvfb may report 0)

// Seconds between frames, 0 for unpaced. refreshRate: the monitor's, 0 when unknown.
double frameInterval(std::optional<int> maxFps, int frames, int refreshRate);
// The console line that says which: "pacing: at most 60 frames a second (the monitor's refresh
// rate)", "pacing: none (--frames)", ...
std::string describePacing(std::optional<int> maxFps, int frames, int refreshRate);
// When the frame after one presented at `now` is due: one interval after the previous due time,
// so the rate holds on average, but never before now (a late frame does not make the next
// ones come faster to catch up).
double nextDue(double previousDue, double now, double interval);

// The idle time's off-screen first draws (llvmpipe compiles there, on the queue thread: a frame
// submitted meanwhile waits). Nothing on screen moves when the picture does not change by itself
// (no animation, no sliding texture: tp3::pictureMoves) and no input came for kStillSeconds: a
// late frame of the same picture is not seen. A first draw a frame has asked for is taken now
// when the next frame would wait for it one refresh at most (its cost, tp3::nextVariantDrawSeconds:
// the last first draws' where this machine drew the variant before, else at least
// tp3::kColdFirstDrawSeconds, under max(secondsLeft, interval)), when nothing moves, or when a frame has waited
// kLongestFirstDrawWait or more for a variant (tp3::longestWaitSeconds: since the frame asked,
// not since the last input, so keys pressed faster than that still get their variants); until
// then über draws (Mesa's cache cold: 40-100 ms a first draw). Unpaced (interval 0): always.
constexpr double kStillSeconds = 0.35;
constexpr double kLongestFirstDrawWait = 0.5;  // seconds
bool sceneStill(const tp3::State& s, double sinceInput);
bool firstDrawNow(double cost, double secondsLeft, double interval, bool still, double waited);

// The primary monitor's refresh rate from GLFW's video mode, 0 when unknown. Needs glfwInit.
int monitorRefreshRate();
// Handles events until `due` (glfwWaitEventsTimeout), or once without waiting when due is past.
void waitUntil(double due);

}  // namespace tp3w
