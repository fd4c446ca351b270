#include "io/replace_file.h"
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace tp3 {

bool replaceFile(const std::string& path, const char* data, size_t size) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    const std::string tmp = path + ".tmp";
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(data, std::streamsize(size));
    out.close();
    // The filesystem's rename replaces an existing file on Windows too, where std::rename fails.
    bool saved = bool(out);
    if (saved) std::filesystem::rename(tmp, path, ec);
    saved = saved && !ec;
    if (!saved) std::remove(tmp.c_str());
    return saved;
}

}  // namespace tp3
