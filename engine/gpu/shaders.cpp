#include "gpu/shaders.h"
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include "gpu/check.h"
#include "io/program_files.h"

namespace tp3 {

std::string spirvDirectory() {
    return filesDirectory({"TP3_SHADER_DIR", "shaders", "model.vert.spv", TP3_SHADER_DIR});
}

std::vector<uint32_t> readSpirv(const std::string& path) {
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in) throw std::runtime_error(path + ": cannot open the SPIR-V file (was the project built?)");
    const std::streamsize size = in.tellg();
    if (size <= 0 || size % 4 != 0)
        throw std::runtime_error(path + ": not a SPIR-V file (size " + std::to_string(size) + ")");
    std::vector<uint32_t> code(size_t(size) / 4);
    in.seekg(0);
    in.read(reinterpret_cast<char*>(code.data()), size);
    if (!in || code[0] != 0x07230203u) throw std::runtime_error(path + ": not a SPIR-V file (bad magic)");
    return code;
}

VkShaderModule createShaderModule(Context& ctx, const std::vector<uint32_t>& code) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = code.size() * 4;
    info.pCode = code.data();
    VkShaderModule m;
    VK_CHECK(vkCreateShaderModule(ctx.device, &info, nullptr, &m));
    return m;
}

VkShaderModule loadShaderModule(Context& ctx, const std::string& name) {
    return createShaderModule(ctx, readSpirv(spirvDirectory() + "/" + name + ".spv"));
}

}  // namespace tp3
