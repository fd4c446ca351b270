#include "window/app.h"
#include "render/warmup.h"
#include <cstdio>
#include <stdexcept>
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include "gpu/check.h"
#include "gpu/shader_compiler.h"
#include "gpu/swapchain.h"

namespace tp3w {
namespace {

void onGlfwError(int code, const char* description) {
    std::fprintf(stderr, "tp3: GLFW error 0x%x: %s\n", code, description);
}

}  // namespace

void App::close() {
    destroyPresenter(presenter);  // waits for the device, then the swapchain goes
    tp3::destroyRenderer(renderer);
    if (surface) vkDestroySurfaceKHR(ctx.instance, surface, nullptr);  // before the instance
    surface = VK_NULL_HANDLE;
    tp3::destroyContext(ctx);
    if (window) glfwDestroyWindow(window);
    window = nullptr;
    if (glfwStarted) glfwTerminate();
    glfwStarted = false;
}

void openApp(App& app, int width, int height, tp3::ContextOptions options,
             const tp3::RendererOptions& rendererOptions) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit())
        throw std::runtime_error("cannot open a window (no display?); tp3-dump renders without one, "
                                 "or run under xvfb-run");
    app.glfwStarted = true;
    if (!glfwVulkanSupported()) throw std::runtime_error("GLFW found no Vulkan loader");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // Vulkan draws; no OpenGL context
    app.window = glfwCreateWindow(width, height, "tp3", nullptr, nullptr);
    if (!app.window) throw std::runtime_error("cannot create the window");
    installInputCallbacks(app.window, &app.input);

    uint32_t count = 0;
    const char** extensions = glfwGetRequiredInstanceExtensions(&count);
    if (!extensions) throw std::runtime_error("GLFW cannot make Vulkan surfaces on this display");
    options.instanceExtensions.assign(extensions, extensions + count);
    options.swapchain = true;
    tp3::createContext(app.ctx, options);
    VK_CHECK(glfwCreateWindowSurface(app.ctx.instance, app.window, nullptr, &app.surface));
    const VkFormat format = tp3::chooseSwapchainFormat(app.ctx, app.surface);
    tp3::createRenderer(app.renderer, app.ctx, format, kFramesInFlight, rendererOptions);
    if (rendererOptions.shading == tp3::Shading::Hybrid)
        tp3::setWarmup(app.renderer, tp3::makeWarmup(options, format, app.ctx.log));
    createPresenter(app.presenter, app.ctx, app.surface, format);
}

bool reloadShaders(App& app, const std::string& dir) {
    try {
        const auto spirv = tp3::compileShaderSet(dir, tp3::shaderStageNames());
        VK_CHECK(vkDeviceWaitIdle(app.ctx.device));  // no frame in flight uses the old pipelines
        tp3::replaceShaders(app.renderer, spirv);
    } catch (const std::exception& e) {
        // replaceShaders swaps only when everything was built, so the old pipelines still draw.
        std::fprintf(stderr, "%s\nshader reload failed: the previous shaders stay in use\n", e.what());
        std::fflush(stderr);
        return false;
    }
    std::printf("shaders reloaded from %s\n", dir.c_str());
    std::fflush(stdout);
    return true;
}

void setTitle(App& app, const std::string& title) { glfwSetWindowTitle(app.window, title.c_str()); }

}  // namespace tp3w
