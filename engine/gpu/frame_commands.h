// One primary command buffer recorded again for every frame, and the fence of its last submit:
// what a frame costs the floor (no allocation, no fence creation per frame).
#pragma once
#include <vulkan/vulkan.h>
#include "gpu/context.h"

namespace tp3 {

struct FrameCommands {
    VkCommandBuffer cmd = VK_NULL_HANDLE;  // from ctx.commandPool
    VkFence done = VK_NULL_HANDLE;
};

// signalled: the fence starts signalled (the first wait before reuse must not block).
void createFrameCommands(Context& ctx, FrameCommands& f, bool signalled = false);
void destroyFrameCommands(Context& ctx, FrameCommands& f);
// Resets the buffer, releasing what it held (lavapipe otherwise keeps about 300 KB a frame),
// and begins it for one submit. Its previous submit must be finished.
VkCommandBuffer beginFrameCommands(FrameCommands& f);
// Ends the buffer, submits it on ctx.queue signalling f.done, and waits for it.
void submitAndWait(Context& ctx, FrameCommands& f);

}  // namespace tp3
