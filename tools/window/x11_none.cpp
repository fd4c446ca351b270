// The X11 side of the window where there is no X11 (Windows): GLFW's window is not on an X
// display, so the shared-memory present path says why it is off and the swapchain presents
// (tools/window/app.cpp tryShm). Built instead of x11_glfw.cpp and x11_shm.cpp.
#include "window/x11_glfw.h"
#include "window/x11_shm.h"

namespace tp3w {

X11Window x11WindowOf(GLFWwindow*) { return {}; }
void installXlibIoErrorHandler() {}
void syncGlfwDisplay() {}

std::string openX11Shm(X11Shm&, const char*, uint32_t, size_t) { return "MIT-SHM is X11's (this is Windows)"; }
void closeX11Shm(X11Shm& x) { x = X11Shm{}; }
// Never reached: no X11Shm is ever opened here.
void resizeSegments(X11Shm&, size_t, size_t) { throw X11Error("no X11 here"); }
void freeSegments(X11Shm&) {}
void dropSegments(X11Shm&) {}
void waitForSegment(X11Shm&, size_t) { throw X11Error("no X11 here"); }
void pollEvents(X11Shm&) {}
void putSegment(X11Shm&, size_t, uint32_t, uint32_t) { throw X11Error("no X11 here"); }
void putPixels(X11Shm&, const uint8_t*, uint32_t, uint32_t) { throw X11Error("no X11 here"); }

}  // namespace tp3w
