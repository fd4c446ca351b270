#include "gpu/context.h"
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include "gpu/check.h"
#include "gpu/driver_quirks.h"
#include "gpu/portability.h"

namespace tp3 {
namespace {

const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* log = static_cast<ValidationLog*>(user);
    const char* tag = "info";
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
        ++log->errors;
        tag = "error";
    } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
        ++log->warnings;
        tag = "warning";
    }
    std::fprintf(stderr, "[validation %s] %s\n", tag, data->pMessage);
    return VK_FALSE;
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(ValidationLog* log) {
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onValidationMessage;
    info.pUserData = log;
    return info;
}

// Whether the validation layer is inserted by a loader the application cannot ask: under Wine
// the application sees no layer (winevulkan lists none), but the host's loader, which winevulkan
// calls, inserts the layers VK_INSTANCE_LAYERS names, and the validation layer then reports to
// this program's messenger all the same. Wine hides VK_* variables from Windows programs, so
// TP3_HOST_VALIDATION=1 says so (the Windows build's tests set both: CMakeLists.txt).
bool validationByTheHost() {
    const char* v = std::getenv("TP3_HOST_VALIDATION");
    return v && std::strcmp(v, "1") == 0;
}

bool layerAvailable(const char* name) {
    uint32_t n = 0;
    VK_CHECK(vkEnumerateInstanceLayerProperties(&n, nullptr));
    std::vector<VkLayerProperties> layers(n);
    VK_CHECK(vkEnumerateInstanceLayerProperties(&n, layers.data()));
    for (auto& l : layers)
        if (std::strcmp(l.layerName, name) == 0) return true;
    return false;
}

void createInstance(Context& ctx, const ContextOptions& o) {
    // The loader's version is only what it says: Wine 8.0's vulkan-1.dll says 1.0 (it cannot ask
    // the host's loader) and creates 1.3 instances. A loader that really is 1.0 refuses the
    // instance below, and the device's own version is checked when it is chosen.
    uint32_t version = 0;
    VK_CHECK(vkEnumerateInstanceVersion(&version));
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "tp3";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> extensions = o.instanceExtensions;
    std::vector<const char*> layers;
    if (o.validate) {
        const bool listed = layerAvailable(kValidationLayer);
        if (!listed && !validationByTheHost())
            throw std::runtime_error(
                "validation was asked for but VK_LAYER_KHRONOS_validation is not installed "
                "(Debian: apt-get install vulkan-validationlayers)");
        if (listed) layers.push_back(kValidationLayer);
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    // MoltenVK's driver is listed only to an instance that asks for portability drivers.
    VkInstanceCreateFlags flags = 0;
    askPortabilityEnumeration(instanceExtensions(), extensions, flags);
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.flags = flags;
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();

    // Chained so instance creation and destruction are validated too.
    VkDebugUtilsMessengerCreateInfoEXT debug = messengerInfo(ctx.log.get());
    VkValidationFeatureEnableEXT syncFeature =
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    if (o.validate) {
        info.pNext = &debug;
        if (o.syncValidation) {
            features.enabledValidationFeatureCount = 1;
            features.pEnabledValidationFeatures = &syncFeature;
            debug.pNext = &features;
        }
    }
    const VkResult created = vkCreateInstance(&info, nullptr, &ctx.instance);
    if (created == VK_ERROR_INCOMPATIBLE_DRIVER && version < VK_API_VERSION_1_3)
        throw std::runtime_error("the Vulkan loader supports only " +
                                 std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
                                 std::to_string(VK_API_VERSION_MINOR(version)) +
                                 "; Vulkan 1.3 is needed");
    if (created != VK_SUCCESS) throwVulkanError("vkCreateInstance(&info, nullptr, &ctx.instance)", created);

    if (o.validate) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(ctx.instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!create) throw std::runtime_error("vkCreateDebugUtilsMessengerEXT is not available");
        VkDebugUtilsMessengerCreateInfoEXT m = messengerInfo(ctx.log.get());
        VK_CHECK(create(ctx.instance, &m, nullptr, &ctx.messenger));
    }
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
    uint32_t n = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, nullptr));
    std::vector<VkPhysicalDevice> devices(n);
    VK_CHECK(vkEnumeratePhysicalDevices(instance, &n, devices.data()));
    return devices;
}

const char* typeName(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
        default: return "other";
    }
}

// Why a device cannot run the program, or empty when it can.
std::string unsuitability(VkPhysicalDevice pd, uint32_t* family) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(pd, &p);
    if (p.apiVersion < VK_API_VERSION_1_3) return "no Vulkan 1.3";
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    f.pNext = &f13;
    vkGetPhysicalDeviceFeatures2(pd, &f);
    if (!f13.dynamicRendering) return "no dynamicRendering";
    if (!f13.synchronization2) return "no synchronization2";
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
    std::vector<VkQueueFamilyProperties> q(n);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, q.data());
    for (uint32_t i = 0; i < n; ++i)
        if (q[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
            *family = i;
            return {};
        }
    return "no graphics queue";
}

// CPU devices (lavapipe) are accepted; real GPUs are preferred when nothing is asked for.
int preference(VkPhysicalDeviceType t) {
    switch (t) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
        default: return 0;
    }
}

bool matchesRequest(const std::string& request, size_t index, const char* name) {
    if (request.empty()) return true;
    char* end = nullptr;
    unsigned long asIndex = std::strtoul(request.c_str(), &end, 10);
    if (end && *end == '\0') return asIndex == index;
    return std::strstr(name, request.c_str()) != nullptr;
}

void pickPhysicalDevice(Context& ctx, const ContextOptions& o) {
    auto devices = physicalDevices(ctx.instance);
    if (devices.empty()) throw std::runtime_error("no Vulkan device found (is mesa-vulkan-drivers installed?)");
    int best = -1, bestScore = -1;
    std::string reasons;
    for (size_t i = 0; i < devices.size(); ++i) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(devices[i], &p);
        if (!matchesRequest(o.device, i, p.deviceName)) continue;
        uint32_t family = 0;
        std::string why = unsuitability(devices[i], &family);
        if (!why.empty()) {
            reasons += "\n  " + std::to_string(i) + ": " + p.deviceName + ": " + why;
            continue;
        }
        if (preference(p.deviceType) > bestScore) {
            best = int(i);
            bestScore = preference(p.deviceType);
            ctx.queueFamily = family;
        }
    }
    if (best < 0)
        throw std::runtime_error(o.device.empty()
                                     ? "no suitable Vulkan device:" + reasons
                                     : "no suitable Vulkan device matches '" + o.device + "'" + reasons);
    ctx.physical = devices[size_t(best)];
    vkGetPhysicalDeviceProperties(ctx.physical, &ctx.properties);
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties.pNext = &driver;
    vkGetPhysicalDeviceProperties2(ctx.physical, &properties);
    ctx.driverId = driver.driverID;
}

void createDevice(Context& ctx, const ContextOptions& o) {
    VkPhysicalDeviceFeatures supported;
    vkGetPhysicalDeviceFeatures(ctx.physical, &supported);
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    // Without it, Lambert takes its face normal from derivatives (render/pass_shape.cpp asDrawnHere).
    features.features.geometryShader = supported.geometryShader && !o.withoutGeometryShader;
    features.features.fillModeNonSolid = supported.fillModeNonSolid;
    features.features.wideLines = supported.wideLines;
    // Off where the driver cannot bound it: its cost has no ceiling (gpu/driver_quirks.h).
    features.features.samplerAnisotropy = supported.samplerAnisotropy && boundsAnisotropy(ctx.driverId);
    // The transparent layers' lists (render/layers.h); without it, two blended passes.
    features.features.fragmentStoresAndAtomics = supported.fragmentStoresAndAtomics;
    ctx.features = features.features;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    features.pNext = &f13;

    float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = ctx.queueFamily;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;

    const std::vector<VkExtensionProperties> offers = deviceExtensions(ctx.physical);
    std::vector<const char*> extensions;
    if (o.swapchain) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    askPortabilitySubset(offers, extensions);
    if (o.externalMemoryHost && offered(offers, VK_EXT_EXTERNAL_MEMORY_HOST_EXTENSION_NAME)) {
        extensions.push_back(VK_EXT_EXTERNAL_MEMORY_HOST_EXTENSION_NAME);
        ctx.externalMemoryHost = true;
    }
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &features;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VK_CHECK(vkCreateDevice(ctx.physical, &info, nullptr, &ctx.device));
    vkGetDeviceQueue(ctx.device, ctx.queueFamily, 0, &ctx.queue);

    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = ctx.queueFamily;
    VK_CHECK(vkCreateCommandPool(ctx.device, &pool, nullptr, &ctx.commandPool));
}

}  // namespace

int validationExitCode(const ValidationLog& log, bool validated, const char* program) {
    if (!validated || (log.warnings == 0 && log.errors == 0)) return 0;
    std::fprintf(stderr, "%s: the validation layer reported %d error(s) and %d warning(s)\n", program,
                 log.errors.load(), log.warnings.load());
    return 3;
}

ContextOptions contextOptionsFromEnvironment(ContextOptions o) {
    if (const char* v = std::getenv("TP3_VALIDATE"); v && *v && std::strcmp(v, "0") != 0)
        o.validate = true;
    if (const char* v = std::getenv("TP3_SYNC_VALIDATION"); v && *v && std::strcmp(v, "0") != 0)
        o.syncValidation = true;
    if (const char* d = std::getenv("TP3_DEVICE"); d && *d && o.device.empty()) o.device = d;
    if (const char* v = std::getenv("TP3_NO_GEOMETRY_SHADER"); v && *v && std::strcmp(v, "0") != 0)
        o.withoutGeometryShader = true;
    return o;
}

void createContext(Context& ctx, const ContextOptions& o) {
    if (!ctx.log) ctx.log = std::make_shared<ValidationLog>();
    try {
        createInstance(ctx, o);
        pickPhysicalDevice(ctx, o);
        createDevice(ctx, o);
    } catch (...) {
        destroyContext(ctx);
        throw;
    }
}

void destroyContext(Context& ctx) {
    if (ctx.device) {
        vkDeviceWaitIdle(ctx.device);
        if (ctx.commandPool) vkDestroyCommandPool(ctx.device, ctx.commandPool, nullptr);
        vkDestroyDevice(ctx.device, nullptr);
    }
    if (ctx.messenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(ctx.instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(ctx.instance, ctx.messenger, nullptr);
    }
    if (ctx.instance) vkDestroyInstance(ctx.instance, nullptr);
    std::shared_ptr<ValidationLog> log = ctx.log;
    ctx = Context{};
    ctx.log = log;  // the counts stay readable after destruction (leaks are reported then)
}

std::vector<std::string> describeDevices() {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    // The devices createContext can choose from: portability drivers too, as there.
    std::vector<const char*> extensions;
    VkInstanceCreateFlags flags = 0;
    askPortabilityEnumeration(instanceExtensions(), extensions, flags);
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.flags = flags;
    info.pApplicationInfo = &app;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VkInstance instance;
    VK_CHECK(vkCreateInstance(&info, nullptr, &instance));
    std::vector<std::string> lines;
    auto devices = physicalDevices(instance);
    for (size_t i = 0; i < devices.size(); ++i) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(devices[i], &p);
        uint32_t family;
        std::string why = unsuitability(devices[i], &family);
        lines.push_back(std::to_string(i) + ": " + p.deviceName + " (" + typeName(p.deviceType) +
                        ", Vulkan " + std::to_string(VK_API_VERSION_MAJOR(p.apiVersion)) + "." +
                        std::to_string(VK_API_VERSION_MINOR(p.apiVersion)) + ")" +
                        (why.empty() ? "" : " unsuitable: " + why));
    }
    vkDestroyInstance(instance, nullptr);
    return lines;
}

VkCommandBuffer beginOnce(Context& ctx) {
    VkCommandBufferAllocateInfo a{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    a.commandPool = ctx.commandPool;
    a.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    a.commandBufferCount = 1;
    VkCommandBuffer cmd;
    VK_CHECK(vkAllocateCommandBuffers(ctx.device, &a, &cmd));
    VkCommandBufferBeginInfo b{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    b.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &b));
    return cmd;
}

void abandonOnce(Context& ctx, VkCommandBuffer cmd) {
    vkEndCommandBuffer(cmd);  // its result does not matter: the buffer is freed unsubmitted
    vkFreeCommandBuffers(ctx.device, ctx.commandPool, 1, &cmd);
}

void endOnce(Context& ctx, VkCommandBuffer cmd) {
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkCommandBufferSubmitInfo c{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    c.commandBuffer = cmd;
    VkSubmitInfo2 s{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    s.commandBufferInfoCount = 1;
    s.pCommandBufferInfos = &c;
    VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence;
    VK_CHECK(vkCreateFence(ctx.device, &fi, nullptr, &fence));
    VkResult r = vkQueueSubmit2(ctx.queue, 1, &s, fence);
    if (r == VK_SUCCESS) r = vkWaitForFences(ctx.device, 1, &fence, VK_TRUE, UINT64_MAX);
    vkDestroyFence(ctx.device, fence, nullptr);
    vkFreeCommandBuffers(ctx.device, ctx.commandPool, 1, &cmd);
    if (r != VK_SUCCESS) throwVulkanError("vkQueueSubmit2/vkWaitForFences", r);
}

}  // namespace tp3
