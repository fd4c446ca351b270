#include "gpu/host_import.h"
#include <cstdint>
#include <stdexcept>
#include <string>
#include "gpu/check.h"

namespace tp3 {
namespace {

constexpr VkExternalMemoryHandleTypeFlagBits kHostAllocation =
    VK_EXTERNAL_MEMORY_HANDLE_TYPE_HOST_ALLOCATION_BIT_EXT;

}  // namespace

VkDeviceSize hostImportAlignment(Context& ctx) {
    if (!ctx.externalMemoryHost) return 0;
    VkPhysicalDeviceExternalBufferInfo info{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTERNAL_BUFFER_INFO};
    info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    info.handleType = kHostAllocation;
    VkExternalBufferProperties props{VK_STRUCTURE_TYPE_EXTERNAL_BUFFER_PROPERTIES};
    vkGetPhysicalDeviceExternalBufferProperties(ctx.physical, &info, &props);
    if (!(props.externalMemoryProperties.externalMemoryFeatures &
          VK_EXTERNAL_MEMORY_FEATURE_IMPORTABLE_BIT))
        return 0;
    VkPhysicalDeviceExternalMemoryHostPropertiesEXT host{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTERNAL_MEMORY_HOST_PROPERTIES_EXT};
    VkPhysicalDeviceProperties2 p{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    p.pNext = &host;
    vkGetPhysicalDeviceProperties2(ctx.physical, &p);
    return host.minImportedHostPointerAlignment;
}

Buffer importHostBuffer(Context& ctx, void* pointer, VkDeviceSize size) {
    // Checked here, not left to the driver: an unaligned pointer is invalid usage (the
    // validation layer's error, undefined behaviour without it), not a VkResult.
    const VkDeviceSize alignment = hostImportAlignment(ctx);
    if (alignment == 0) throw std::runtime_error("this device cannot import host memory");
    if (reinterpret_cast<uintptr_t>(pointer) % alignment != 0 || size % alignment != 0)
        throw std::runtime_error("the host memory is not aligned to the device's " +
                                 std::to_string(alignment) + " bytes");
    auto hostPointerProperties = reinterpret_cast<PFN_vkGetMemoryHostPointerPropertiesEXT>(
        vkGetDeviceProcAddr(ctx.device, "vkGetMemoryHostPointerPropertiesEXT"));
    if (!hostPointerProperties) throw std::runtime_error("vkGetMemoryHostPointerPropertiesEXT is missing");
    VkMemoryHostPointerPropertiesEXT pointerProps{VK_STRUCTURE_TYPE_MEMORY_HOST_POINTER_PROPERTIES_EXT};
    VK_CHECK(hostPointerProperties(ctx.device, kHostAllocation, pointer, &pointerProps));

    Buffer b;
    b.size = size;
    VkExternalMemoryBufferCreateInfo external{VK_STRUCTURE_TYPE_EXTERNAL_MEMORY_BUFFER_CREATE_INFO};
    external.handleTypes = kHostAllocation;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.pNext = &external;
    info.size = size;
    info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VK_CHECK(vkCreateBuffer(ctx.device, &info, nullptr, &b.buffer));
    try {
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(ctx.device, b.buffer, &req);
        // The host reads the copy through its own pointer, never through vkMapMemory, so the
        // memory must be coherent (no vkInvalidateMappedMemoryRanges is possible on it).
        VkPhysicalDeviceMemoryProperties mem;
        vkGetPhysicalDeviceMemoryProperties(ctx.physical, &mem);
        const uint32_t bits = req.memoryTypeBits & pointerProps.memoryTypeBits;
        const VkMemoryPropertyFlags wanted =
            VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        uint32_t type = UINT32_MAX;
        for (uint32_t i = 0; i < mem.memoryTypeCount && type == UINT32_MAX; ++i)
            if ((bits & (1u << i)) && (mem.memoryTypes[i].propertyFlags & wanted) == wanted) type = i;
        if (type == UINT32_MAX || req.size > size)
            throw std::runtime_error("no coherent memory type can import this host memory");
        VkImportMemoryHostPointerInfoEXT import{VK_STRUCTURE_TYPE_IMPORT_MEMORY_HOST_POINTER_INFO_EXT};
        import.handleType = kHostAllocation;
        import.pHostPointer = pointer;
        VkMemoryAllocateInfo a{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        a.pNext = &import;
        a.allocationSize = size;
        a.memoryTypeIndex = type;
        VK_CHECK(vkAllocateMemory(ctx.device, &a, nullptr, &b.memory));
        VK_CHECK(vkBindBufferMemory(ctx.device, b.buffer, b.memory, 0));
    } catch (...) {
        destroyBuffer(ctx, b);
        throw;
    }
    b.mapped = pointer;
    return b;
}

}  // namespace tp3
