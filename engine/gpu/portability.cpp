#include "gpu/portability.h"

#include <cstring>

#include "gpu/check.h"

namespace tp3 {

bool offered(const std::vector<VkExtensionProperties>& extensions, const char* name) {
    for (const VkExtensionProperties& e : extensions)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

void askPortabilityEnumeration(const std::vector<VkExtensionProperties>& instanceOffers,
                               std::vector<const char*>& extensions, VkInstanceCreateFlags& flags) {
    if (!offered(instanceOffers, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) return;
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
}

void askPortabilitySubset(const std::vector<VkExtensionProperties>& deviceOffers,
                          std::vector<const char*>& extensions) {
    if (offered(deviceOffers, kPortabilitySubset)) extensions.push_back(kPortabilitySubset);
}

std::vector<VkExtensionProperties> instanceExtensions() {
    uint32_t n = 0;
    VK_CHECK(vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr));
    std::vector<VkExtensionProperties> all(n);
    VK_CHECK(vkEnumerateInstanceExtensionProperties(nullptr, &n, all.data()));
    all.resize(n);
    return all;
}

std::vector<VkExtensionProperties> deviceExtensions(VkPhysicalDevice pd) {
    uint32_t n = 0;
    VK_CHECK(vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr));
    std::vector<VkExtensionProperties> all(n);
    VK_CHECK(vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, all.data()));
    all.resize(n);
    return all;
}

}  // namespace tp3
