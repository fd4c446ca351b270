// Hybrid renderers for the tests of variants, anticipation and eviction (effects_test.cpp,
// hybrid_cache_test.cpp, idle_work_test.cpp): made, drawn and anticipated step by step.
#pragma once
#include "gpu_fixture.h"
#include "render/headless.h"
#include "scene/state.h"

namespace tp3::test {

// The specialized and hybrid pipelines against über (effects_test.cpp, hybrid_cache_test.cpp).
class SpecializedVsUber : public GpuTest {};

// A hybrid renderer (no off-screen first draws, no bound); returns its context options.
ContextOptions createHybrid(Headless& h);
// A hybrid renderer that first-draws its variants off-screen and keeps at most maxVariants.
void createBoundedHybrid(Headless& h, size_t maxVariants);
// 96x64, Gouraud: a small frame with a variant of its own.
State smallGouraud();
// Draws s until its variant is in use: the über frame, the worker, the off-screen first draw.
void drawUntilSwitched(Headless& h, const State& s);
// Anticipation, step by step until it has nothing left to do (each worker waited for), with
// secondsLeft before the next frame and the scene still or not. Returns the steps taken.
int anticipateAll(Headless& h, const State& s, double secondsLeft, bool still);

}  // namespace tp3::test
