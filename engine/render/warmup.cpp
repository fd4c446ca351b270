#include "render/warmup.h"
#include <cstdio>
#include <mutex>
#include "render/headless.h"

namespace tp3 {

struct Warmup {
    std::mutex mutex;  // workers may warm two variants at once; one device draws at a time
    ContextOptions options;
    VkFormat format = VK_FORMAT_UNDEFINED;
    Headless headless;
    bool made = false, failed = false;
    std::vector<std::vector<uint32_t>> pendingShaders;  // to install before the next draw
    int shaderGeneration = 0;

    ~Warmup() {
        if (made) destroyHeadless(headless);
    }
};

std::shared_ptr<Warmup> makeWarmup(const ContextOptions& options, VkFormat colourFormat,
                                   std::shared_ptr<ValidationLog> log) {
    auto w = std::make_shared<Warmup>();
    w->headless.ctx.log = std::move(log);
    w->options = options;
    w->options.instanceExtensions.clear();  // no surface on the warm-up device
    w->options.swapchain = false;
    w->format = colourFormat;
    return w;
}

void warmDraw(Warmup& w, const State& s) {
    std::lock_guard<std::mutex> lock(w.mutex);
    if (w.failed) return;
    try {
        if (!w.made) {
            RendererOptions ro;  // specialized, in-memory cache: only Mesa's cache matters
            createHeadless(w.headless, w.options, w.format, ro);
            w.made = true;
        }
        if (!w.pendingShaders.empty()) {
            replaceShaders(w.headless.renderer, w.pendingShaders);
            w.pendingShaders.clear();
            ++w.shaderGeneration;
        }
        State small = s;
        small.width = 64;
        small.height = 48;
        drawFrame(w.headless, small);
    } catch (const std::exception& e) {
        w.failed = true;
        std::fprintf(stderr, "tp3: warning: pipeline warm-up off: %s\n", e.what());
    }
}

void warmShaders(Warmup& w, const std::vector<std::vector<uint32_t>>& spirv) {
    std::lock_guard<std::mutex> lock(w.mutex);
    w.pendingShaders = spirv;
}

int warmShaderGeneration(Warmup& w) {
    std::lock_guard<std::mutex> lock(w.mutex);
    return w.shaderGeneration;
}

}  // namespace tp3
