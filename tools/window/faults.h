// A test seam: failures of the present paths made to happen on purpose, so the window tests can
// check that each one falls back (or, for the swapchain, fails cleanly) under a real X server.
// Read from the environment variable TP3_FAULT, a comma-separated list of
//   shmmax=BYTES  shmget refuses a segment over BYTES with EINVAL, as the kernel does over its
//                 kernel.shmmax (the start-up probe included)
//   requestmax=BYTES  an X request holds at most BYTES, as on a server without BIG-REQUESTS
//                 (262140), so PutImage goes in bands of rows
//   import        importing the segments as Vulkan host memory is refused
//   put@N         the N-th ShmPutImage names a segment the server does not know: a real X error
//   coreput@N     the N-th frame sent with core PutImage (the shm path's fallback) names a
//                 drawable the server does not know: a real X error (BadDrawable)
//   present@N     the N-th vkQueuePresentKHR's result becomes VK_ERROR_SURFACE_LOST_KHR
//   submit@N      the swapchain path's N-th vkQueueSubmit2 is not made and fails with
//                 VK_ERROR_OUT_OF_DEVICE_MEMORY, after the fence's reset, as a real one would
// Unset or empty: no fault. Nothing else reads it; users have no reason to set it.
#pragma once
#include <cstddef>
#include <string>

namespace tp3w {

struct Faults {
    size_t shmmax = 0;      // 0: no limit of ours
    size_t requestmax = 0;  // 0: the server's
    bool import = false;
    int put = 0;      // 0: none
    int coreput = 0;  // 0: none
    int present = 0;  // 0: none
    int submit = 0;   // 0: none
};

// Throws tp3cli::UsageError naming the bad item.
Faults parseFaults(const std::string& list);
Faults faultsFromEnvironment();

}  // namespace tp3w
