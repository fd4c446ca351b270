#include "gpu/driver_quirks.h"
#include "gpu/context.h"

namespace tp3 {

bool boundsAnisotropy(VkDriverId driver) { return driver != VK_DRIVER_ID_MESA_LLVMPIPE; }

std::string anisotropyChoice(const Context& ctx) {
    if (ctx.features.samplerAnisotropy) return "anisotropic filtering: on (16x at most)";
    if (!boundsAnisotropy(ctx.driverId))
        return "anisotropic filtering: off, trilinear instead (llvmpipe cannot bound its footprint; "
               "docs/performance.md)";
    return "anisotropic filtering: off, trilinear instead (the device does not offer it)";
}

}  // namespace tp3
