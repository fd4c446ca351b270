// Everything the window program holds, created in order and destroyed in reverse: the GLFW
// window, the Vulkan context, the surface (swapchain path only), the renderer and the presenter.
#pragma once
#include <chrono>
#include <future>
#include <memory>
#include <string>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "render/renderer.h"
#include "render/shader_sets.h"
#include "window/input.h"
#include "window/presenter.h"

struct GLFWwindow;

namespace tp3w {

struct App {
    bool glfwStarted = false;
    GLFWwindow* window = nullptr;
    tp3::Context ctx;  // the renderer and presenter point at it: App never moves
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    tp3::Renderer renderer;
    std::unique_ptr<Presenter> presenter;
    InputQueue input;
    std::chrono::steady_clock::time_point opened;  // when the window was created (--frame-log)
    // Key v in the window: the shaders compiled and the pipelines built on a worker, then
    // first drawn off-screen in idle time, then swapped in (stepShaderReload).
    struct Reload {
        std::string dir;
        std::future<std::unique_ptr<tp3::ShaderSet>> building;
        std::unique_ptr<tp3::ShaderSet> set;  // built: being first drawn
    };
    std::unique_ptr<Reload> reload;

    App() = default;
    App(const App&) = delete;
    App& operator=(const App&) = delete;
    ~App() { close(); }
    void close();
    // Takes the window off the screen now (the process may outlive it: tp3_window.cpp's exit).
    void hide();
};

// Opens a width x height window (screen coordinates) and everything that draws into it, on the
// present path asked for: Auto takes the shared-memory path on a CPU device on X11 when MIT-SHM
// works there, else the swapchain, saying why in the one "present: ..." line it prints.
// Throws tp3cli::UsageError when Shm was asked for and cannot work (naming why),
// std::runtime_error when there is no display, tp3::VulkanError for Vulkan failures.
void openApp(App& app, int width, int height, tp3::ContextOptions options,
             const tp3::RendererOptions& rendererOptions, PresentPath path = PresentPath::Auto);

// Key v: recompiles the GLSL in dir at run time and swaps the pipelines. On a compile (or
// pipeline) error it prints glslang's log and keeps the previous pipelines; never throws for a
// broken shader. Returns whether the new shaders are in use.
bool reloadShaders(App& app, const std::string& dir);
// Key v while the window runs: starts the same in the background (the previous pipelines keep
// drawing); a second v while one is under way is refused with a line. s: the frame on screen
// (hybrid: its variants are made again with the set, render/shader_sets.h shaderSetRecipe).
void startShaderReload(App& app, const std::string& dir, const tp3::State& s);
// In the idle time between frames: takes the built set (or prints the compile error and drops
// it), first-draws one of its pipelines off-screen, or swaps it in when all are drawn and prints
// "shaders reloaded from DIR". Returns whether it did anything.
bool stepShaderReload(App& app, const tp3::State& s);
// Waits for a reload under way and completes it (the soak's memory readings).
void finishShaderReload(App& app, const tp3::State& s);

void setTitle(App& app, const std::string& title);

}  // namespace tp3w
