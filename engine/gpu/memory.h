// Buffers and images, one allocation each (lavapipe has one memory type and we have few resources).
#pragma once
#include <vulkan/vulkan.h>
#include "gpu/context.h"

namespace tp3 {

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    void* mapped = nullptr;  // host-visible buffers stay mapped
};

struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    uint32_t mipLevels = 1;
};

Buffer createBuffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible);
// A device-local buffer filled through a staging copy.
Buffer createBufferWithData(Context& ctx, const void* data, VkDeviceSize size, VkBufferUsageFlags usage);
void destroyBuffer(Context& ctx, Buffer& b);

Image createImage(Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                  VkImageAspectFlags aspect, uint32_t mipLevels = 1);
void destroyImage(Context& ctx, Image& img);

// One side of a synchronization2 barrier: the stages, and the accesses in them, that it orders.
struct Sync {
    VkPipelineStageFlags2 stages = 0;
    VkAccessFlags2 access = 0;
};

// A layout transition of the whole image: what before did is done and visible to after.
void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, Sync before, Sync after, uint32_t mipLevels = 1);

// A global memory barrier (buffers written by one pass and read by the next).
void memoryBarrier(VkCommandBuffer cmd, Sync before, Sync after);

// Makes a transfer's writes to the buffer visible to the host (before mapping it to read).
void hostReadBarrier(VkCommandBuffer cmd, VkBuffer buffer);

}  // namespace tp3
