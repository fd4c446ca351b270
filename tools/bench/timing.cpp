#include "bench/timing.h"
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
    // Releasing on reset: lavapipe (Mesa 22.3) otherwise keeps about 300 KB a frame, which
    // grew a default run past 10 GB.
    VK_CHECK(vkResetCommandBuffer(t.cmd, VK_COMMAND_BUFFER_RESET_RELEASE_RESOURCES_BIT));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(t.cmd, &begin));
    // ALL_COMMANDS on both sides: the first stamp waits for nothing before it, the second for
    // every stage of the frame, so their difference is the whole frame's execution.
    if (t.timestamps) {
        vkCmdResetQueryPool(t.cmd, t.queries, 0, 2);
        vkCmdWriteTimestamp2(t.cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, t.queries, 0);
    }
    recordFrame(t.headless->renderer, t.cmd, s, renderTargetOf(t.headless->target), 0);
    if (t.timestamps) vkCmdWriteTimestamp2(t.cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, t.queries, 1);
    VK_CHECK(vkEndCommandBuffer(t.cmd));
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
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = ctx.queueFamily;
    VK_CHECK(vkCreateCommandPool(ctx.device, &pool, nullptr, &t.pool));
    VkCommandBufferAllocateInfo a{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    a.commandPool = t.pool;
    a.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    a.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device, &a, &t.cmd));
    VkQueryPoolCreateInfo q{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    q.queryType = VK_QUERY_TYPE_TIMESTAMP;
    q.queryCount = 2;
    VK_CHECK(vkCreateQueryPool(ctx.device, &q, nullptr, &t.queries));
    VkFenceCreateInfo f{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_CHECK(vkCreateFence(ctx.device, &f, nullptr, &t.fence));
}

void destroyFrameTimer(FrameTimer& t) {
    if (!t.headless) return;
    VkDevice dev = t.headless->ctx.device;
    vkDeviceWaitIdle(dev);
    if (t.fence) vkDestroyFence(dev, t.fence, nullptr);
    if (t.queries) vkDestroyQueryPool(dev, t.queries, nullptr);
    if (t.pool) vkDestroyCommandPool(dev, t.pool, nullptr);  // frees the command buffer
    t = FrameTimer{};
}

FrameTime timeFrame(FrameTimer& t, const State& s) {
    Context& ctx = t.headless->ctx;
    record(t, s);
    VkCommandBufferSubmitInfo c{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    c.commandBuffer = t.cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &c;
    VK_CHECK(vkResetFences(ctx.device, 1, &t.fence));
    const auto start = std::chrono::steady_clock::now();
    VK_CHECK(vkQueueSubmit2(ctx.queue, 1, &submit, t.fence));
    VK_CHECK(vkWaitForFences(ctx.device, 1, &t.fence, VK_TRUE, UINT64_MAX));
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
