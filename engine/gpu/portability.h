// Vulkan through a portability layer (MoltenVK on macOS): the loader lists such a driver only
// to an instance that enables VK_KHR_portability_enumeration with its create flag, and a device
// that offers VK_KHR_portability_subset must have it enabled. Both are asked for only where
// offered, so a conformant driver (lavapipe, a GPU's) sees the same instance and device as before.
#pragma once
#include <vector>
#include <vulkan/vulkan.h>

namespace tp3 {

// VK_KHR_portability_subset is a provisional extension: its name macro is behind
// VK_ENABLE_BETA_EXTENSIONS, which this program does not otherwise need.
inline constexpr const char* kPortabilitySubset = "VK_KHR_portability_subset";

bool offered(const std::vector<VkExtensionProperties>& extensions, const char* name);

// Adds VK_KHR_portability_enumeration and its flag when the loader offers it.
void askPortabilityEnumeration(const std::vector<VkExtensionProperties>& instanceOffers,
                               std::vector<const char*>& extensions, VkInstanceCreateFlags& flags);

// Adds VK_KHR_portability_subset when the device offers it (the spec requires it then).
void askPortabilitySubset(const std::vector<VkExtensionProperties>& deviceOffers,
                          std::vector<const char*>& extensions);

std::vector<VkExtensionProperties> instanceExtensions();
std::vector<VkExtensionProperties> deviceExtensions(VkPhysicalDevice pd);

}  // namespace tp3
