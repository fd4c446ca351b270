#include "hybrid_fixture.h"
#include "render/anticipation.h"
#include "render/first_draws.h"

namespace tp3::test {

ContextOptions createHybrid(Headless& h) {
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    RendererOptions ro;
    ro.shading = Shading::Hybrid;
    createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    return o;
}

State smallGouraud() {
    State s;
    s.width = 96;
    s.height = 64;
    s.varsUnif.typeIllumination = Gouraud;
    return s;
}

void createBoundedHybrid(Headless& h, size_t maxVariants) {
    RendererOptions ro;
    ro.shading = Shading::Hybrid;
    ro.warmDraws = true;
    ro.maxVariants = maxVariants;
    ContextOptions o = contextOptionsFromEnvironment({});
    o.validate = true;
    createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
}

void drawUntilSwitched(Headless& h, const State& s) {
    renderFrame(h, s);
    finishBuilding(h.ctx, h.renderer.modelPipelines);
    while (warmNextVariant(h.renderer)) {}
    renderFrame(h, s);
}

int anticipateAll(Headless& h, const State& s, double secondsLeft, bool still) {
    ModelPipelines& m = h.renderer.modelPipelines;
    int steps = 0;
    for (; steps < 200; ++steps) {
        finishBuilding(h.ctx, m);
        if (!anticipateStep(h.renderer, s, secondsLeft, still) && m.building.empty()) break;
    }
    return steps;
}

}  // namespace tp3::test
