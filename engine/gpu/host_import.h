// Buffers over host memory the program already owns (VK_EXT_external_memory_host): a copy
// into such a buffer lands in that memory, with no second copy on the CPU. The window's
// shared-memory present path imports its X segments this way.
#pragma once
#include <vulkan/vulkan.h>
#include "gpu/context.h"
#include "gpu/memory.h"

namespace tp3 {

// The alignment a host pointer (and the size) must have to be imported as a transfer
// destination, or 0 when ctx cannot import (extension not enabled, or not for such buffers).
VkDeviceSize hostImportAlignment(Context& ctx);

// A TRANSFER_DST buffer over [pointer, pointer + size), which must outlive the buffer.
// Buffer::mapped is pointer. Throws std::runtime_error when pointer or size is not a multiple of
// hostImportAlignment(ctx) or no coherent memory type can hold it (the caller can copy through
// a mapped buffer instead), VulkanError for a Vulkan failure.
Buffer importHostBuffer(Context& ctx, void* pointer, VkDeviceSize size);

}  // namespace tp3
