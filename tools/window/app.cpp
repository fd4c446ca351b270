#include "window/app.h"
#include <cstdio>
#include <stdexcept>
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include "cli_args.h"
#include "gpu/check.h"
#include "gpu/shader_compiler.h"
#include "gpu/swapchain.h"
#include "render/shader_sets.h"
#include "window/fallback_presenter.h"
#include "window/faults.h"
#include "window/shm_presenter.h"
#include "window/swapchain_presenter.h"
#include "window/x11_glfw.h"

namespace tp3w {
namespace {

void onGlfwError(int code, const char* description) {
    std::fprintf(stderr, "tp3: GLFW error 0x%x: %s\n", code, description);
}

// The shared-memory path's X side when it is to be used, or why not ("" and an open x: use it).
std::string tryShm(App& app, PresentPath path, X11Shm& x) {
    if (path == PresentPath::Swapchain) return "not asked for";
    if (path == PresentPath::Auto && app.ctx.properties.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU)
        return "not a CPU device";
    const X11Window w = x11WindowOf(app.window);
    if (w.display.empty()) return "the window is not on an X11 display";
    int width = 0, height = 0;
    glfwGetFramebufferSize(app.window, &width, &height);
    std::string why = openX11Shm(x, w.display.c_str(), w.window, size_t(width) * size_t(height) * 4);
    x.lost = syncGlfwDisplay;
    return why;
}

}  // namespace

void App::close() {
    if (reload) {
        if (reload->building.valid()) {
            try {
                reload->set = reload->building.get();
            } catch (...) {  // nothing was made
            }
        }
        if (reload->set) tp3::destroyShaderSet(ctx, *reload->set);
        reload.reset();
    }
    presenter.reset();  // waits for the device, then the swapchain or the segments go
    (void)tp3::raiseIdleWork(renderer.modelPipelines);  // the teardown waits for them
    tp3::destroyRenderer(renderer);
    if (surface) vkDestroySurfaceKHR(ctx.instance, surface, nullptr);  // before the instance
    surface = VK_NULL_HANDLE;
    tp3::destroyContext(ctx);
    if (window) glfwDestroyWindow(window);
    window = nullptr;
    if (glfwStarted) glfwTerminate();
    glfwStarted = false;
}

void App::hide() {
    if (!window) return;
    glfwHideWindow(window);
    glfwPollEvents();  // sends the request to the X server now
}

void openApp(App& app, int width, int height, tp3::ContextOptions options,
             const tp3::RendererOptions& rendererOptions, PresentPath path) {
    const Faults faults = faultsFromEnvironment();  // a bad test seam fails before any window
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit())
        throw std::runtime_error("cannot open a window (no display?); tp3-dump renders without one, "
                                 "or run under xvfb-run");
    app.glfwStarted = true;
    installXlibIoErrorHandler();
    if (!glfwVulkanSupported()) throw std::runtime_error("GLFW found no Vulkan loader");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);  // Vulkan draws; no OpenGL context
    app.window = glfwCreateWindow(width, height, "tp3", nullptr, nullptr);
    if (!app.window) throw std::runtime_error("cannot create the window");
    app.opened = std::chrono::steady_clock::now();
    installInputCallbacks(app.window, &app.input);

    uint32_t count = 0;
    const char** extensions = glfwGetRequiredInstanceExtensions(&count);
    if (!extensions) throw std::runtime_error("GLFW cannot make Vulkan surfaces on this display");
    options.instanceExtensions.assign(extensions, extensions + count);
    options.swapchain = true;
    options.externalMemoryHost = true;  // used by the shared-memory path where offered
    tp3::createContext(app.ctx, options);

    X11Shm x;
    x.faults = faults;
    const std::string noShm = tryShm(app, path, x);
    if (!noShm.empty() && path == PresentPath::Shm) throw tp3cli::UsageError("--present shm: " + noShm);
    const bool shm = noShm.empty();
    VkFormat format = VK_FORMAT_UNDEFINED;
    if (shm) {
        format = shmColourFormat(x.order);
    } else {
        VK_CHECK(glfwCreateWindowSurface(app.ctx.instance, app.window, nullptr, &app.surface));
        format = tp3::chooseSwapchainFormat(app.ctx, app.surface);
    }
    try {
        tp3::createRenderer(app.renderer, app.ctx, format, kFramesInFlight, rendererOptions);
    } catch (...) {
        closeX11Shm(x);
        throw;
    }
    if (shm) {
        // An X error on its last way, core PutImage, hands the window to a swapchain.
        auto makeSurface = [&app] {
            VK_CHECK(glfwCreateWindowSurface(app.ctx.instance, app.window, nullptr, &app.surface));
            return app.surface;
        };
        app.presenter = std::make_unique<FallbackPresenter>(
            app.ctx, std::make_unique<ShmPresenter>(app.ctx, std::move(x)), makeSurface, format, faults);
    } else {
        app.presenter = std::make_unique<SwapchainPresenter>(app.ctx, app.surface, format, faults);
    }
    std::string line = "present: " + app.presenter->describe();
    // Auto on a CPU device that could not have shared memory says why, in the same line.
    if (!shm && path == PresentPath::Auto && noShm != "not a CPU device") line += "; no shm: " + noShm;
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

bool reloadShaders(App& app, const std::string& dir) {
    try {
        // At the normal priority, not the anticipation's idle one: asked for, it must finish on
        // a machine busy with other work too (at SCHED_IDLE the hybrid soak's reload, beside a
        // build, waited 30 s for a free core).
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

void startShaderReload(App& app, const std::string& dir, const tp3::State& s) {
    if (app.reload) {
        std::printf("a shader reload is under way: this v is ignored\n");
        std::fflush(stdout);
        return;
    }
    auto reload = std::make_unique<App::Reload>();
    reload->dir = dir;
    // By value: the worker reads the renderer's immutable parts only (render/shader_sets.h).
    reload->building = std::async(std::launch::async, [&r = app.renderer, recipe = tp3::shaderSetRecipe(app.renderer, &s), dir] {
        // At the normal priority, not the anticipation's idle one: asked for, it must finish on
        // a machine busy with other work too (at SCHED_IDLE the hybrid soak's reload, beside a
        // build, waited 30 s for a free core).
        const auto spirv = tp3::compileShaderSet(dir, tp3::shaderStageNames());
        return tp3::buildShaderSet(r, recipe, spirv);
    });
    app.reload = std::move(reload);
}

bool stepShaderReload(App& app, const tp3::State& s) {
    if (!app.reload) return false;
    App::Reload& reload = *app.reload;
    if (!reload.set) {
        if (reload.building.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
        try {
            reload.set = reload.building.get();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s\nshader reload failed: the previous shaders stay in use\n", e.what());
            std::fflush(stderr);
            app.reload.reset();
            return true;
        }
    }
    try {
        if (tp3::warmShaderSetStep(app.renderer, *reload.set, s)) return true;
        VK_CHECK(vkDeviceWaitIdle(app.ctx.device));  // no frame in flight uses the old pipelines
        tp3::installShaderSet(app.renderer, *reload.set);
    } catch (const std::exception& e) {
        tp3::destroyShaderSet(app.ctx, *reload.set);
        std::fprintf(stderr, "%s\nshader reload failed: the previous shaders stay in use\n", e.what());
        std::fflush(stderr);
        app.reload.reset();
        return true;
    }
    std::printf("shaders reloaded from %s\n", reload.dir.c_str());
    std::fflush(stdout);
    app.reload.reset();
    return true;
}

void finishShaderReload(App& app, const tp3::State& s) {
    while (app.reload) {
        if (!app.reload->set) app.reload->building.wait();
        stepShaderReload(app, s);
    }
}

void setTitle(App& app, const std::string& title) { glfwSetWindowTitle(app.window, title.c_str()); }

}  // namespace tp3w
