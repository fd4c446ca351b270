#include "gpu/check.h"

namespace tp3 {

const char* vkResultName(VkResult r) {
    switch (r) {
#define TP3_CASE(x) case x: return #x;
        TP3_CASE(VK_SUCCESS) TP3_CASE(VK_NOT_READY) TP3_CASE(VK_TIMEOUT)
        TP3_CASE(VK_EVENT_SET) TP3_CASE(VK_EVENT_RESET) TP3_CASE(VK_INCOMPLETE)
        TP3_CASE(VK_ERROR_OUT_OF_HOST_MEMORY) TP3_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        TP3_CASE(VK_ERROR_INITIALIZATION_FAILED) TP3_CASE(VK_ERROR_DEVICE_LOST)
        TP3_CASE(VK_ERROR_MEMORY_MAP_FAILED) TP3_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        TP3_CASE(VK_ERROR_EXTENSION_NOT_PRESENT) TP3_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        TP3_CASE(VK_ERROR_INCOMPATIBLE_DRIVER) TP3_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        TP3_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED) TP3_CASE(VK_ERROR_FRAGMENTED_POOL)
        TP3_CASE(VK_ERROR_OUT_OF_POOL_MEMORY) TP3_CASE(VK_ERROR_SURFACE_LOST_KHR)
        TP3_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR) TP3_CASE(VK_SUBOPTIMAL_KHR)
        TP3_CASE(VK_ERROR_OUT_OF_DATE_KHR) TP3_CASE(VK_PIPELINE_COMPILE_REQUIRED)
#undef TP3_CASE
        default: return "VkResult(unknown)";
    }
}

void throwVulkanError(const char* call, VkResult r) {
    throw VulkanError(std::string(call) + " failed: " + vkResultName(r) + " (" +
                          std::to_string(int(r)) + ")",
                      r);
}

}  // namespace tp3
