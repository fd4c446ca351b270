#include "gpu/frame_commands.h"
#include "gpu/check.h"

namespace tp3 {

void createFrameCommands(Context& ctx, FrameCommands& f, bool signalled) {
    VkCommandBufferAllocateInfo a{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    a.commandPool = ctx.commandPool;  // created with RESET_COMMAND_BUFFER
    a.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    a.commandBufferCount = 1;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device, &a, &f.cmd));
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    if (signalled) fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    const VkResult r = vkCreateFence(ctx.device, &fi, nullptr, &f.done);
    if (r != VK_SUCCESS) {
        destroyFrameCommands(ctx, f);
        throwVulkanError("vkCreateFence", r);
    }
}

void destroyFrameCommands(Context& ctx, FrameCommands& f) {
    if (f.done) vkDestroyFence(ctx.device, f.done, nullptr);
    if (f.cmd) vkFreeCommandBuffers(ctx.device, ctx.commandPool, 1, &f.cmd);
    f = FrameCommands{};
}

VkCommandBuffer beginFrameCommands(FrameCommands& f) {
    VK_CHECK(vkResetCommandBuffer(f.cmd, VK_COMMAND_BUFFER_RESET_RELEASE_RESOURCES_BIT));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(f.cmd, &begin));
    return f.cmd;
}

void submitAndWait(Context& ctx, FrameCommands& f) {
    VK_CHECK(vkEndCommandBuffer(f.cmd));
    VkCommandBufferSubmitInfo c{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    c.commandBuffer = f.cmd;
    VkSubmitInfo2 s{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    s.commandBufferInfoCount = 1;
    s.pCommandBufferInfos = &c;
    VK_CHECK(vkResetFences(ctx.device, 1, &f.done));
    VK_CHECK(vkQueueSubmit2(ctx.queue, 1, &s, f.done));
    VK_CHECK(vkWaitForFences(ctx.device, 1, &f.done, VK_TRUE, UINT64_MAX));
}

}  // namespace tp3
