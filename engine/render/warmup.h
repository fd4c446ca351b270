// Hybrid shading on a driver that compiles at the first draw (llvmpipe): a second device that
// draws each new variant once, off-screen, on the worker thread, so that Mesa's shader cache
// already holds it when the main device first draws it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "render/model_pipelines.h"
#include "scene/state.h"

namespace tp3 {

struct Warmup;

// The device is made on first use, on a worker, and destroyed with the last reference.
// Failures are reported once and then ignored: warming is an optimisation. main: the main
// device (its validation log counts the warm-up device's messages; its driver names the record's
// lines). recordPath: the file that lists, between runs, the variants already warmed (a cache,
// next to the pipeline cache: warmupRecordPath); empty: none.
//
// A warm-up draw only fills Mesa's on-disk shader cache, and costs the window's frames the CPU
// it takes, so nothing is drawn for a variant the record lists for this driver, these shaders
// and this Mesa cache folder while that cache exists, nor at all while Mesa's cache is off
// (MESA_SHADER_CACHE_DISABLE).
std::shared_ptr<Warmup> makeWarmup(const Context& main, const ContextOptions& options, VkFormat colourFormat,
                                   std::string recordPath = {});
// The record beside a pipeline cache file; empty for an empty path (no cache on disk).
std::string warmupRecordPath(const std::string& pipelineCachePath);
// Draws s once for the variant key (at a small size: the variant does not depend on it)
// unless there is nothing to gain; returns whether it drew. Thread-safe.
bool warmDraw(Warmup& w, const State& s, const PipelineKey& key);
// The shaders the main renderer now uses (key v): later draws compile these, not the build's.
void warmShaders(Warmup& w, const std::vector<std::vector<uint32_t>>& spirv);
// How many shader sets from warmShaders the warm-up device has installed (for tests).
int warmShaderGeneration(Warmup& w);
// How many frames the warm-up device has drawn (for tests and the benchmark).
int warmDrawCount(Warmup& w);

}  // namespace tp3
