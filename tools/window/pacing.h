// How often the window draws. Interactive, at most at the monitor's refresh rate: frames beyond
// it are never seen, and on a CPU device each costs both cores. --max-fps N sets the rate (0:
// unpaced); with --frames N (tests, the bench) it is unpaced unless --max-fps says otherwise.
#pragma once
#include <optional>
#include <string>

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

// The primary monitor's refresh rate from GLFW's video mode, 0 when unknown. Needs glfwInit.
int monitorRefreshRate();
// Handles events until `due` (glfwWaitEventsTimeout), or once without waiting when due is past.
void waitUntil(double due);

}  // namespace tp3w
