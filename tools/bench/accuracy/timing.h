// Frame timing of the renderer: GPU timestamps around recordFrame, CPU wall time of the
// submit and the wait, in one command buffer reused frame after frame.
#pragma once
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/frame_commands.h"
#include "render/headless.h"
#include "scene/state.h"

namespace tp3::bench {

struct FrameTimer {
    Headless* headless = nullptr;
    FrameCommands commands;
    VkQueryPool queries = VK_NULL_HANDLE;
    double nsPerTick = 1.0;    // timestampPeriod
    bool timestamps = false;   // the queue family has valid timestamp bits
};

void createFrameTimer(FrameTimer& t, Headless& h);
void destroyFrameTimer(FrameTimer& t);

struct FrameTime {
    double gpuMs = 0.0;  // NaN when the queue has no timestamps
    double cpuMs = 0.0;
};

// One frame of s into the headless target, which must already have s's size (renderFrame
// before makes sure of it, and creates the mesh and pipeline, so nothing here is first use).
FrameTime timeFrame(FrameTimer& t, const State& s);

// Median and spread of a sample.
struct Summary {
    double median = 0, q1 = 0, q3 = 0, min = 0, max = 0;
};
Summary summarize(std::vector<double> values);

}  // namespace tp3::bench
