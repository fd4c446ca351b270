#include "bench/accuracy/timing.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include "gpu/check.h"
#include "render/renderer.h"

namespace tp3::bench {
namespace {

bool queueHasTimestamps(const Context& ctx) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(ctx.physical, &count, families.data());
    return ctx.queueFamily < count && families[ctx.queueFamily].timestampValidBits > 0;
}

void record(FrameTimer& t, const State& s) {
    Renderer& r = t.headless->renderer;
    const FramePlan plan = prepareFrame(r, s);
    VkCommandBuffer cmd = beginFrameCommands(t.commands);
    // ALL_COMMANDS on both sides: the first stamp waits for nothing before it, the second for
    // every stage of the frame, so their difference is the whole frame's execution.
    if (t.timestamps) {
        vkCmdResetQueryPool(cmd, t.queries, 0, 2);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, t.queries, 0);
    }
    recordFrame(r, cmd, s, plan, renderTargetOf(t.headless->target), 0);
    if (t.timestamps) vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, t.queries, 1);
}

double quantile(const std::vector<double>& sorted, double q) {
    const double pos = q * double(sorted.size() - 1);
    const size_t lo = size_t(std::floor(pos)), hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (pos - double(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

void createFrameTimer(FrameTimer& t, Headless& h) {
    Context& ctx = h.ctx;
    t.headless = &h;
    t.nsPerTick = ctx.properties.limits.timestampPeriod;
    t.timestamps = queueHasTimestamps(ctx);
    createFrameCommands(ctx, t.commands);
    VkQueryPoolCreateInfo q{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    q.queryType = VK_QUERY_TYPE_TIMESTAMP;
    q.queryCount = 2;
    VK_CHECK(vkCreateQueryPool(ctx.device, &q, nullptr, &t.queries));
}

void destroyFrameTimer(FrameTimer& t) {
    if (!t.headless) return;
    VkDevice dev = t.headless->ctx.device;
    vkDeviceWaitIdle(dev);
    if (t.queries) vkDestroyQueryPool(dev, t.queries, nullptr);
    destroyFrameCommands(t.headless->ctx, t.commands);
    t = FrameTimer{};
}

FrameTime timeFrame(FrameTimer& t, const State& s) {
    Context& ctx = t.headless->ctx;
    record(t, s);
    const auto start = std::chrono::steady_clock::now();
    submitAndWait(ctx, t.commands);
    FrameTime out;
    out.cpuMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    out.gpuMs = std::numeric_limits<double>::quiet_NaN();
    if (t.timestamps) {
        uint64_t stamps[2] = {0, 0};
        VK_CHECK(vkGetQueryPoolResults(ctx.device, t.queries, 0, 2, sizeof stamps, stamps, sizeof(uint64_t),
                                       VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
        out.gpuMs = double(stamps[1] - stamps[0]) * t.nsPerTick * 1e-6;
    }
    return out;
}

Summary summarize(std::vector<double> values) {
    Summary s;
    if (values.empty()) return s;
    std::sort(values.begin(), values.end());
    s.median = quantile(values, 0.5);
    s.q1 = quantile(values, 0.25);
    s.q3 = quantile(values, 0.75);
    s.min = values.front();
    s.max = values.back();
    return s;
}

}  // namespace tp3::bench
