#include "render/drawn_before.h"
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include "io/replace_file.h"

namespace tp3 {
namespace {

constexpr const char* kHeader = "tp3 first draws 2";
constexpr const char* kIdentity = "shaders ";

// FNV-1a, 64 bits: the same on every platform and run (std::hash is neither).
uint64_t fnv1a(const void* data, size_t size, uint64_t h = 14695981039346656037ull) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

uint64_t keyHash(const PipelineKey& key) {
    const std::string d = describe(key);
    return fnv1a(d.data(), d.size());
}

std::string hex(uint64_t v) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

}  // namespace

std::string drawnBeforePath(const std::string& pipelineCachePath) {
    if (pipelineCachePath.empty()) return {};
    return (std::filesystem::path(pipelineCachePath).parent_path() / "first-draws.txt").string();
}

std::string drawnBeforeIdentity(const VkPhysicalDeviceProperties& device,
                                const std::vector<std::vector<uint32_t>>& spirv) {
    uint64_t shaders = fnv1a(nullptr, 0);
    for (const std::vector<uint32_t>& stage : spirv) {
        const uint64_t words = stage.size();
        shaders = fnv1a(&words, sizeof words, shaders);  // so that the stages' boundaries count
        shaders = fnv1a(stage.data(), stage.size() * sizeof(uint32_t), shaders);
    }
    return hex(fnv1a(device.pipelineCacheUUID, VK_UUID_SIZE)) + "-" + std::to_string(device.driverVersion) + "-" +
           hex(shaders);
}

DrawnBefore openDrawnBefore(const std::string& path, const std::string& identity) {
    DrawnBefore d;
    d.path = path;
    d.lists.front().identity = identity;
    if (path.empty()) return d;
    std::ifstream in(path);
    if (!in) return d;  // none yet
    std::vector<DrawnList> read;
    std::string line;
    bool valid = std::getline(in, line) && line == kHeader;
    while (valid && std::getline(in, line)) {
        if (line.rfind(kIdentity, 0) == 0) {
            read.push_back({line.substr(std::string(kIdentity).size()), {}});
            continue;
        }
        valid = !read.empty() && line.size() == 16 &&
                std::all_of(line.begin(), line.end(), [](unsigned char c) { return std::isxdigit(c) != 0; });
        if (valid) read.back().keys.insert(std::stoull(line, nullptr, 16));
    }
    if (!valid) {
        std::fprintf(stderr, "tp3: warning: %s is not a list of first draws: ignored, it will be rewritten\n",
                     path.c_str());
        d.changed = true;
        return d;
    }
    for (DrawnList& list : read) {
        if (list.identity == identity)
            d.lists.front().keys = std::move(list.keys);
        else if (d.lists.size() < kDrawnBeforeLists)
            d.lists.push_back(std::move(list));
    }
    return d;
}

bool wasDrawnBefore(const DrawnBefore& d, const PipelineKey& key) { return d.lists.front().keys.count(keyHash(key)) > 0; }

bool allDrawnBefore(const DrawnBefore& d, const std::vector<PipelineKey>& keys) {
    for (const PipelineKey& k : keys)
        if (!wasDrawnBefore(d, k)) return false;
    return true;
}

void noteDrawn(DrawnBefore& d, const PipelineKey& key) {
    d.changed = d.lists.front().keys.insert(keyHash(key)).second || d.changed;
}

void restartDrawnBefore(DrawnBefore& d, const std::string& identity) {
    if (identity == d.lists.front().identity) return;
    auto it = std::find_if(d.lists.begin(), d.lists.end(), [&](const DrawnList& l) { return l.identity == identity; });
    DrawnList list = it != d.lists.end() ? std::move(*it) : DrawnList{identity, {}};
    if (it != d.lists.end()) d.lists.erase(it);
    d.lists.insert(d.lists.begin(), std::move(list));
    if (d.lists.size() > kDrawnBeforeLists) d.lists.resize(kDrawnBeforeLists);
    d.changed = true;
}

void saveDrawnBefore(DrawnBefore& d) {
    if (d.path.empty() || !d.changed) return;
    std::string text = std::string(kHeader) + "\n";
    for (const DrawnList& list : d.lists) {
        text += kIdentity + list.identity + "\n";
        for (uint64_t k : list.keys) text += hex(k) + "\n";
    }
    if (replaceFile(d.path, text.data(), text.size()))
        d.changed = false;
    else
        std::fprintf(stderr, "tp3: warning: could not save the list of first draws to %s\n", d.path.c_str());
}

}  // namespace tp3
