// What a driver does differently from what the API promises, decided once per device from
// VkPhysicalDeviceDriverProperties::driverID (../shared/LAVAPIPE.md has the source reading).
#pragma once
#include <string>
#include <vulkan/vulkan.h>

namespace tp3 {

struct Context;

// Mesa's llvmpipe before 24.3 never clamps the anisotropic footprint to maxAnisotropy
// (lp_build_pmin compares a value with itself times a factor >= 1): every texel of the
// footprint is averaged, up to the square of the ratio at grazing angles, and an über shader
// pays it in every arm. Such a driver gets trilinear filtering instead.
bool boundsAnisotropy(VkDriverId driver);

// The one start-up line saying whether the anisotropic sampler is anisotropic here, and why.
std::string anisotropyChoice(const Context& ctx);

}  // namespace tp3
