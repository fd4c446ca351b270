// Every VkResult is checked; a failure becomes an exception naming the call.
#pragma once
#include <stdexcept>
#include <string>
#include <vulkan/vulkan.h>

namespace tp3 {

struct VulkanError : std::runtime_error {
    VkResult result;
    VulkanError(const std::string& what, VkResult r) : std::runtime_error(what), result(r) {}
};

const char* vkResultName(VkResult r);
[[noreturn]] void throwVulkanError(const char* call, VkResult r);

}  // namespace tp3

// Kept in release builds (unlike an assert): a failed call must never pass silently.
#define VK_CHECK(call)                                                   \
    do {                                                                 \
        VkResult tp3_vk_result_ = (call);                                \
        if (tp3_vk_result_ != VK_SUCCESS) ::tp3::throwVulkanError(#call, tp3_vk_result_); \
    } while (0)
