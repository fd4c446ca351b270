#include "gpu/memory.h"
#include <cstring>
#include <stdexcept>
#include "gpu/check.h"

namespace tp3 {
namespace {

uint32_t findMemoryType(Context& ctx, uint32_t typeBits, VkMemoryPropertyFlags wanted) {
    VkPhysicalDeviceMemoryProperties props;
    vkGetPhysicalDeviceMemoryProperties(ctx.physical, &props);
    for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & wanted) == wanted) return i;
    throw std::runtime_error("no Vulkan memory type with the required properties");
}

VkDeviceMemory allocate(Context& ctx, VkMemoryRequirements req, VkMemoryPropertyFlags wanted) {
    VkMemoryAllocateInfo a{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    a.allocationSize = req.size;
    a.memoryTypeIndex = findMemoryType(ctx, req.memoryTypeBits, wanted);
    VkDeviceMemory mem;
    VK_CHECK(vkAllocateMemory(ctx.device, &a, nullptr, &mem));
    return mem;
}

// A barrier struct of synchronization2 with its two sides filled (the rest zeroed).
template <class Barrier>
Barrier barrierOf(VkStructureType type, Sync before, Sync after) {
    Barrier b{type};
    b.srcStageMask = before.stages;
    b.srcAccessMask = before.access;
    b.dstStageMask = after.stages;
    b.dstAccessMask = after.access;
    return b;
}

// The one vkCmdPipelineBarrier2 call: one barrier of whichever kind is given.
void recordBarrier(VkCommandBuffer cmd, const VkMemoryBarrier2* memory, const VkBufferMemoryBarrier2* buffer,
                   const VkImageMemoryBarrier2* image) {
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = memory ? 1 : 0;
    dep.pMemoryBarriers = memory;
    dep.bufferMemoryBarrierCount = buffer ? 1 : 0;
    dep.pBufferMemoryBarriers = buffer;
    dep.imageMemoryBarrierCount = image ? 1 : 0;
    dep.pImageMemoryBarriers = image;
    vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace

Buffer createBuffer(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible) {
    Buffer b;
    b.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(ctx.device, &info, nullptr, &b.buffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device, b.buffer, &req);
    const VkMemoryPropertyFlags wanted =
        hostVisible ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                    : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    try {
        b.memory = allocate(ctx, req, wanted);
        VK_CHECK(vkBindBufferMemory(ctx.device, b.buffer, b.memory, 0));
        if (hostVisible) VK_CHECK(vkMapMemory(ctx.device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
    } catch (...) {
        destroyBuffer(ctx, b);
        throw;
    }
    return b;
}

Buffer createBufferWithData(Context& ctx, const void* data, VkDeviceSize size, VkBufferUsageFlags usage) {
    Buffer staging = createBuffer(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true);
    std::memcpy(staging.mapped, data, size_t(size));
    Buffer b;
    try {
        b = createBuffer(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
        submitOnce(ctx, [&](VkCommandBuffer cmd) {
            VkBufferCopy region{0, 0, size};
            vkCmdCopyBuffer(cmd, staging.buffer, b.buffer, 1, &region);
        });
    } catch (...) {
        destroyBuffer(ctx, staging);
        destroyBuffer(ctx, b);
        throw;
    }
    destroyBuffer(ctx, staging);
    return b;
}

void destroyBuffer(Context& ctx, Buffer& b) {
    if (b.buffer) vkDestroyBuffer(ctx.device, b.buffer, nullptr);
    if (b.memory) vkFreeMemory(ctx.device, b.memory, nullptr);
    b = Buffer{};
}

Image createImage(Context& ctx, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
                  VkImageAspectFlags aspect, uint32_t mipLevels) {
    Image img;
    img.format = format;
    img.extent = extent;
    img.mipLevels = mipLevels;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {extent.width, extent.height, 1};
    info.mipLevels = mipLevels;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_CHECK(vkCreateImage(ctx.device, &info, nullptr, &img.image));
    try {
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(ctx.device, img.image, &req);
        img.memory = allocate(ctx, req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        VK_CHECK(vkBindImageMemory(ctx.device, img.image, img.memory, 0));
        VkImageViewCreateInfo v{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        v.image = img.image;
        v.viewType = VK_IMAGE_VIEW_TYPE_2D;
        v.format = format;
        v.subresourceRange = {aspect, 0, mipLevels, 0, 1};
        VK_CHECK(vkCreateImageView(ctx.device, &v, nullptr, &img.view));
    } catch (...) {
        destroyImage(ctx, img);
        throw;
    }
    return img;
}

void destroyImage(Context& ctx, Image& img) {
    if (img.view) vkDestroyImageView(ctx.device, img.view, nullptr);
    if (img.image) vkDestroyImage(ctx.device, img.image, nullptr);
    if (img.memory) vkFreeMemory(ctx.device, img.memory, nullptr);
    img = Image{};
}

void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, Sync before, Sync after, uint32_t mipLevels) {
    VkImageMemoryBarrier2 b = barrierOf<VkImageMemoryBarrier2>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2, before, after);
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {aspect, 0, mipLevels, 0, 1};
    recordBarrier(cmd, nullptr, nullptr, &b);
}

void hostReadBarrier(VkCommandBuffer cmd, VkBuffer buffer) {
    VkBufferMemoryBarrier2 b = barrierOf<VkBufferMemoryBarrier2>(
        VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2, {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT},
        {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT});
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.buffer = buffer;
    b.size = VK_WHOLE_SIZE;
    recordBarrier(cmd, nullptr, &b, nullptr);
}

void memoryBarrier(VkCommandBuffer cmd, Sync before, Sync after) {
    const VkMemoryBarrier2 b = barrierOf<VkMemoryBarrier2>(VK_STRUCTURE_TYPE_MEMORY_BARRIER_2, before, after);
    recordBarrier(cmd, &b, nullptr, nullptr);
}

}  // namespace tp3
