// GLSL to SPIR-V at run time (key v: live shader reload), through glslang's C interface.
// No device and no GLFW: tests call it headless.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace tp3 {

struct ShaderCompileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Compiles one stage, chosen by the extension (.vert .geom .frag .comp .tesc .tese), for
// Vulkan 1.3 (SPIR-V 1.6, as the build's glslangValidator --target-env vulkan1.3).
// #include "name" is looked up in the including file's folder, then in includeDirs.
// Throws ShaderCompileError: a missing file names it; a compile error carries glslang's log,
// whose locations read "path:line" in the file where the error is (included files too).
std::vector<uint32_t> compileGlsl(const std::string& path,
                                  const std::vector<std::string>& includeDirs = {});

// Compiles dir/<name> for every name (e.g. shaderStageNames()), in that order. All stages are
// tried so one reload reports every broken stage; throws with all their logs if any failed.
std::vector<std::vector<uint32_t>> compileShaderSet(const std::string& dir,
                                                    const std::vector<std::string>& names);

}  // namespace tp3
