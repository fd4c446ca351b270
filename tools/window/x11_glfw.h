// GLFW's X11 handles for the shared-memory present path. Apart so that Xlib's macros (None,
// Status, Bool...) stay out of every other file.
#pragma once
#include <cstdint>
#include <string>

struct GLFWwindow;

namespace tp3w {

struct X11Window {
    std::string display;  // the display GLFW opened, e.g. ":1" (empty: not X11)
    uint32_t window = 0;  // the X window under the GLFW window
};
X11Window x11WindowOf(GLFWwindow* window);

// Xlib's I/O error handler, which ends the program when the display goes away, whoever notices
// first (GLFW's event loop, or the shared-memory path's own connection through syncGlfwDisplay):
// one line, "tp3: X connection to :N broken (...)", then exit 1. Xlib's default says that only
// when errno is EPIPE, and "XIO: fatal IO error 11" after a non-blocking read left EAGAIN.
void installXlibIoErrorHandler();
// A round trip on GLFW's own connection: when the display has gone, the handler above ends the
// program.
void syncGlfwDisplay();

}  // namespace tp3w
