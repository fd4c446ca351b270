// What the window's main loop draws through. Two paths, picked once at start (window/app.h):
// a swapchain (window/swapchain_presenter.h: every GPU) or, for a CPU device on X11, an offscreen
// target whose pixels go to the window through MIT-SHM (window/shm_presenter.h), because
// lavapipe's own X11 swapchain makes the X server convert every frame under Xvfb; that one
// hands over to a swapchain when the X server refuses even its last way (window/
// fallback_presenter.h). No GLFW.
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>
#include "render/renderer.h"
#include "scene/state.h"

namespace tp3w {

// Frames the swapchain path records ahead; the renderer has a slot (uniforms) for each.
constexpr uint32_t kFramesInFlight = 2;

struct Capture {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // row 0 at the top
};

enum class FrameResult {
    Presented,
    Retry,     // nothing presented (the swapchain was out of date and is recreated): draw again
    NotReady,  // nothing presented: the surface has no area yet; wait a little, then draw again
};

enum class PresentPath { Auto, Swapchain, Shm };

class Presenter {
public:
    virtual ~Presenter() = default;  // waits for the device, then frees what it made
    // One line for the console: the path and what it uses.
    virtual std::string describe() const = 0;
    // Draws s, its width and height replaced by the target's (the framebuffer's size in
    // pixels), and shows it. With capture, the frame as shown is also read back.
    virtual FrameResult drawFrame(tp3::Renderer& r, const tp3::State& s, VkExtent2D framebuffer,
                                  Capture* capture) = 0;
    // GLFW reported a new framebuffer size (the next frame recreates what depends on it).
    virtual void framebufferResized() {}
};

}  // namespace tp3w
