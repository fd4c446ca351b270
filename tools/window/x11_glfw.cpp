#include "window/x11_glfw.h"
#include <cstdio>
#include <cstdlib>
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>

namespace tp3w {

X11Window x11WindowOf(GLFWwindow* window) {
    Display* display = glfwGetX11Display();
    if (!display) return {};
    const char* name = DisplayString(display);
    return {name ? name : "", uint32_t(glfwGetX11Window(window))};
}

namespace {

int onIoError(Display* display) {
    std::fprintf(stderr, "tp3: X connection to %s broken (the X server went away)\n",
                 DisplayString(display));
    std::fflush(stderr);
    std::exit(1);  // as Xlib's own handler: nothing of the window can be used any more
}

}  // namespace

void installXlibIoErrorHandler() { XSetIOErrorHandler(onIoError); }

void syncGlfwDisplay() {
    if (Display* display = glfwGetX11Display()) XSync(display, False);
}

}  // namespace tp3w
