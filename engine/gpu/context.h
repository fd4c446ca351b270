// Instance, debug messenger, physical device, device and the one graphics queue.
#pragma once
#include <atomic>
#include <memory>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>

namespace tp3 {

struct ContextOptions {
    bool validate = false;           // Khronos validation layer + debug messenger
    bool syncValidation = false;     // synchronization validation (needs validate)
    std::string device;              // index or part of the name; empty: first suitable
    std::vector<const char*> instanceExtensions;  // e.g. what GLFW needs for a surface
    bool swapchain = false;          // enable VK_KHR_swapchain on the device
    // Leave geometryShader off, as on a device without it (MoltenVK, many mobile GPUs): for
    // the tests of that path on lavapipe. Also TP3_NO_GEOMETRY_SHADER=1.
    bool withoutGeometryShader = false;
    // Enable VK_EXT_external_memory_host where the device offers it (the window's shared-memory
    // present path imports its X segments with it); Context::externalMemoryHost says if it was.
    bool externalMemoryHost = false;
};

// Counts what the validation layer said; tests and --validate fail on any of it.
struct ValidationLog {
    std::atomic<int> warnings{0};
    std::atomic<int> errors{0};
};

struct Context {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    VkDriverId driverId{};  // from VkPhysicalDeviceDriverProperties (gpu/driver_quirks.h)
    VkPhysicalDeviceFeatures features{};  // what was enabled
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool commandPool = VK_NULL_HANDLE;  // for one-time submits on the queue
    bool externalMemoryHost = false;  // VK_EXT_external_memory_host is enabled
    std::shared_ptr<ValidationLog> log;  // outlives the device: leaks are reported at destruction
};

// After the context is destroyed (leaks are reported then): when validation was on and the
// layer said anything, prints a one-line summary naming the program and returns 3; else 0.
int validationExitCode(const ValidationLog& log, bool validated, const char* program);

// Honours TP3_VALIDATE=1 and TP3_DEVICE=<index|name> in the environment.
ContextOptions contextOptionsFromEnvironment(ContextOptions base);
void createContext(Context& ctx, const ContextOptions& options);
void destroyContext(Context& ctx);
// Lists the devices as "index: name (type, api)" lines, for --list-devices and errors.
std::vector<std::string> describeDevices();

// Records and submits a command buffer once, waiting for it to finish.
template <class F> void submitOnce(Context& ctx, F&& record);
VkCommandBuffer beginOnce(Context& ctx);
void endOnce(Context& ctx, VkCommandBuffer cmd);

// Frees the command buffer without submitting it (when recording failed).
void abandonOnce(Context& ctx, VkCommandBuffer cmd);

template <class F> void submitOnce(Context& ctx, F&& record) {
    VkCommandBuffer cmd = beginOnce(ctx);
    try {
        record(cmd);
    } catch (...) {
        abandonOnce(ctx, cmd);
        throw;
    }
    endOnce(ctx, cmd);
}

}  // namespace tp3
