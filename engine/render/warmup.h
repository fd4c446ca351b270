// Hybrid shading on a driver that compiles at the first draw (llvmpipe): a second device that
// draws each new variant once, off-screen, on the worker thread, so that Mesa's shader cache
// already holds it when the main device first draws it.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "scene/state.h"

namespace tp3 {

struct Warmup;

// The device is made on first use, on a worker, and destroyed with the last reference.
// Failures are reported once and then ignored: warming is an optimisation.
// log: the main device's validation log, so the warm-up device's messages count too.
std::shared_ptr<Warmup> makeWarmup(const ContextOptions& options, VkFormat colourFormat,
                                   std::shared_ptr<ValidationLog> log);
// Draws s once (at a small size: the variant does not depend on it). Thread-safe.
void warmDraw(Warmup& w, const State& s);
// The shaders the main renderer now uses (key v): later draws compile these, not the build's.
void warmShaders(Warmup& w, const std::vector<std::vector<uint32_t>>& spirv);
// How many shader sets from warmShaders the warm-up device has installed (for tests).
int warmShaderGeneration(Warmup& w);

}  // namespace tp3
