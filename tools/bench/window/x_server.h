// An X server of the bench's own (Xvfb), so that it runs without a display and can read the
// server's CPU time: the X server's share of a frame is half of what the present path costs.
#pragma once
#include <string>
#include <sys/types.h>

namespace tp3w {

struct XServer {
    pid_t pid = -1;
    std::string display;  // ":N"
};

// Starts Xvfb with one width x height x 24 screen on a display it picks itself (-displayfd, so
// two at once cannot collide), and -noreset: the bench opens one window after another, and a
// server that resets when its last client leaves refuses connections meanwhile. Throws
// std::runtime_error if it is missing or not up in 10 s.
XServer startXvfb(int width, int height);
// Ends it (SIGTERM, then waits). Safe on a server that was never started.
void stopXServer(XServer& x);
// CPU time (user + system) that process pid has used, in seconds, from /proc/pid/stat; -1 if
// it cannot be read. Clock ticks: 10 ms each at the usual 100 Hz, so measure many frames.
double processCpuSeconds(pid_t pid);

}  // namespace tp3w
