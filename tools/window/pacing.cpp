#include "window/pacing.h"
#include <algorithm>
#include <GLFW/glfw3.h>
#include "controls/controls.h"

namespace tp3w {

double frameInterval(std::optional<int> maxFps, int frames, int refreshRate) {
    const int rate = maxFps ? *maxFps : frames > 0 ? 0 : refreshRate > 0 ? refreshRate : kDefaultRefreshRate;
    return rate > 0 ? 1.0 / rate : 0.0;
}

std::string describePacing(std::optional<int> maxFps, int frames, int refreshRate) {
    if (maxFps && *maxFps == 0) return "pacing: none (--max-fps 0)";
    if (maxFps) return "pacing: at most " + std::to_string(*maxFps) + " frames a second (--max-fps)";
    if (frames > 0) return "pacing: none (--frames)";
    if (refreshRate > 0)
        return "pacing: at most " + std::to_string(refreshRate) + " frames a second (the monitor's refresh rate)";
    return "pacing: at most " + std::to_string(kDefaultRefreshRate) +
           " frames a second (the monitor does not say its refresh rate)";
}

double nextDue(double previousDue, double now, double interval) {
    return std::max(previousDue + interval, now);
}

int monitorRefreshRate() {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    return mode ? std::max(mode->refreshRate, 0) : 0;
}

void waitUntil(double due) {
    double now = glfwGetTime();
    if (now >= due) {
        glfwPollEvents();
        return;
    }
    while (now < due) {
        glfwWaitEventsTimeout(due - now);
        now = glfwGetTime();
    }
}

bool sceneStill(const tp3::State& s, double sinceInput) { return !tp3::pictureMoves(s) && sinceInput >= kStillSeconds; }

bool firstDrawNow(double cost, double secondsLeft, double interval, bool still, double waited) {
    return interval <= 0.0 || cost < std::max(secondsLeft, interval) || still || waited >= kLongestFirstDrawWait;
}

}  // namespace tp3w
