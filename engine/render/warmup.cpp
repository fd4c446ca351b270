#include "render/warmup.h"
#include <cstdio>
#include <mutex>
#include "render/headless.h"

namespace tp3 {
namespace {

struct Warmup {
    std::mutex mutex;  // workers may warm two variants at once; one device draws at a time
    ContextOptions options;
    VkFormat format;
    Headless headless;
    bool made = false, failed = false;

    ~Warmup() {
        if (made) destroyHeadless(headless);
    }

    void draw(const State& s) {
        std::lock_guard<std::mutex> lock(mutex);
        if (failed) return;
        try {
            if (!made) {
                RendererOptions ro;  // specialized, in-memory cache: only Mesa's cache matters
                createHeadless(headless, options, format, ro);
                made = true;
            }
            State small = s;  // the variant does not depend on the size
            small.width = 64;
            small.height = 48;
            drawFrame(headless, small);
        } catch (const std::exception& e) {
            failed = true;
            std::fprintf(stderr, "tp3: warning: pipeline warm-up off: %s\n", e.what());
        }
    }
};

}  // namespace

std::function<void(const State&)> makeWarmup(const ContextOptions& options, VkFormat colourFormat,
                                             std::shared_ptr<ValidationLog> log) {
    auto w = std::make_shared<Warmup>();
    w->headless.ctx.log = std::move(log);
    w->options = options;
    w->options.instanceExtensions.clear();  // no surface on the warm-up device
    w->options.swapchain = false;
    w->format = colourFormat;
    return [w](const State& s) { w->draw(s); };
}

}  // namespace tp3
