// The portability extensions (engine/gpu/portability.h) are asked for exactly where offered:
// MoltenVK needs both, a conformant driver gets neither.
#include "gpu/portability.h"

#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace tp3 {
namespace {

std::vector<VkExtensionProperties> offers(const std::vector<std::string>& names) {
    std::vector<VkExtensionProperties> out;
    for (const std::string& n : names) {
        VkExtensionProperties e{};
        std::strncpy(e.extensionName, n.c_str(), VK_MAX_EXTENSION_NAME_SIZE - 1);
        e.specVersion = 1;
        out.push_back(e);
    }
    return out;
}

std::vector<std::string> names(const std::vector<const char*>& extensions) {
    return {extensions.begin(), extensions.end()};
}

TEST(Portability, EnumerationAskedWithItsFlagWhereTheLoaderOffersIt) {
    std::vector<const char*> extensions{VK_EXT_DEBUG_UTILS_EXTENSION_NAME};
    VkInstanceCreateFlags flags = 0;
    askPortabilityEnumeration(offers({"VK_KHR_surface", "VK_KHR_portability_enumeration"}), extensions, flags);
    EXPECT_EQ(names(extensions),
              (std::vector<std::string>{"VK_EXT_debug_utils", "VK_KHR_portability_enumeration"}));
    EXPECT_EQ(flags, VkInstanceCreateFlags(VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR));
}

TEST(Portability, NeitherExtensionNorFlagWhereNotOffered) {
    std::vector<const char*> extensions;
    VkInstanceCreateFlags flags = 0;
    askPortabilityEnumeration(offers({"VK_KHR_surface", "VK_KHR_portability_enumeration_x"}), extensions, flags);
    EXPECT_TRUE(extensions.empty());
    EXPECT_EQ(flags, 0u);
}

TEST(Portability, SubsetEnabledWhereTheDeviceOffersIt) {
    std::vector<const char*> extensions{VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    askPortabilitySubset(offers({"VK_KHR_swapchain", "VK_KHR_portability_subset"}), extensions);
    EXPECT_EQ(names(extensions), (std::vector<std::string>{"VK_KHR_swapchain", "VK_KHR_portability_subset"}));
    std::vector<const char*> none;
    askPortabilitySubset(offers({"VK_KHR_swapchain"}), none);
    EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace tp3
