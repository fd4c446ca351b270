// SPIR-V modules compiled at build time, found through an absolute path.
#pragma once
#include <string>
#include <vector>
#include <vulkan/vulkan.h>
#include "gpu/context.h"

namespace tp3 {

// TP3_SHADER_DIR from the environment, else shaders/ beside the executable if it holds the
// SPIR-V, else the build tree's shaders/ folder (io/program_files.h).
std::string spirvDirectory();
std::vector<uint32_t> readSpirv(const std::string& path);  // throws naming the file
VkShaderModule createShaderModule(Context& ctx, const std::vector<uint32_t>& code);
// Loads "<spirvDirectory()>/<name>.spv", e.g. name "model.frag".
VkShaderModule loadShaderModule(Context& ctx, const std::string& name);

}  // namespace tp3
