// tp3-dump --bench: what the specialized pipelines buy on this device, measured.
#pragma once
#include "gpu/context.h"

namespace tp3cli {

// Prints, per effect set, the first frame (pipeline build and shader compile included) and
// the median steady frame for the über and the specialized pipelines, then the worst frame
// around a mode change with and without the hybrid fallback. Returns the exit status.
int runShadingBench(const tp3::ContextOptions& options, int frames);

}  // namespace tp3cli
