// Hybrid shading on a driver that compiles at the first draw (llvmpipe): a second device that
// draws each new variant once, off-screen, on the worker thread, so that Mesa's shader cache
// already holds it when the window first draws it.
#pragma once
#include <functional>
#include <memory>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "scene/state.h"

namespace tp3 {

// A function for ModelPipelines::warm; the device is made on first use, on the worker, and
// destroyed with the last copy of the function. Failures are reported once and then ignored:
// warming is an optimisation.
// log: the main device's validation log, so the warm-up device's messages count too.
std::function<void(const State&)> makeWarmup(const ContextOptions& options, VkFormat colourFormat,
                                             std::shared_ptr<ValidationLog> log);

}  // namespace tp3
