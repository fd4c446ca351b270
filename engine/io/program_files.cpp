#include "io/program_files.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#if defined(_WIN32)
#include <windows.h>
#endif

namespace tp3 {

std::string executableDirectory() {
#if defined(_WIN32)
    std::wstring path(32768, L'\0');  // the longest path Windows allows
    const DWORD n = GetModuleFileNameW(nullptr, path.data(), DWORD(path.size()));
    if (n == 0 || n >= path.size()) return {};
    path.resize(n);
    const std::filesystem::path exe(path);
#else
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
#endif
    return exe.parent_path().generic_string();
}

std::string filesDirectory(const FilesLookup& lookup, const std::string& besideDir) {
    if (const char* d = lookup.variable ? std::getenv(lookup.variable) : nullptr; d && *d) return d;
    if (!besideDir.empty()) {
        const std::filesystem::path dir = std::filesystem::path(besideDir) / lookup.beside;
        std::error_code ec;
        if (std::filesystem::is_regular_file(dir / lookup.marker, ec)) return dir.generic_string();
    }
    return lookup.built;
}

std::string filesDirectory(const FilesLookup& lookup) {
    return filesDirectory(lookup, executableDirectory());
}

}  // namespace tp3
