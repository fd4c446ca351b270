// Where the programs find their files (the SPIR-V, the textures, the GLSL sources key v
// compiles): the environment's variable when set; else a folder of the given name beside the
// executable when it holds the file asked for, so that a copied program (an installed or
// unzipped tree: cmake --install, the Windows build) finds its own; else the build's folder,
// compiled in (the build tree, where nothing sits beside the programs).
#pragma once
#include <string>

namespace tp3 {

// The executable's folder, or "" where it cannot be told.
std::string executableDirectory();

struct FilesLookup {
    const char* variable;  // e.g. "TP3_SHADER_DIR"; nullptr: none (an option says it instead)
    const char* beside;    // folder name beside the executable, e.g. "shaders"
    const char* marker;    // a file that folder must hold to be used, e.g. "model.vert.spv"
    std::string built;     // the compiled-in folder
};
// The folder for lookup, with besideDir as the executable's folder (empty: none).
std::string filesDirectory(const FilesLookup& lookup, const std::string& besideDir);
std::string filesDirectory(const FilesLookup& lookup);

}  // namespace tp3
