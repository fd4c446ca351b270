#include "gpu/pipeline_cache.h"
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>
#include "gpu/check.h"
#include "io/replace_file.h"

namespace tp3 {

std::string defaultPipelineCachePath() {
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/tp3/pipeline-cache.bin";
#if defined(_WIN32)
    if (const char* a = std::getenv("LOCALAPPDATA"); a && *a) return std::string(a) + "/tp3/pipeline-cache.bin";
#endif
    if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/tp3/pipeline-cache.bin";
    return {};
}

std::string pipelineCacheProblem(const Context& ctx, const std::string& data) {
    VkPipelineCacheHeaderVersionOne header{};
    if (data.size() < sizeof header) return "truncated (" + std::to_string(data.size()) + " bytes)";
    std::memcpy(&header, data.data(), sizeof header);
    if (header.headerSize < sizeof header || header.headerSize > data.size()) return "corrupt header size";
    if (header.headerVersion != VK_PIPELINE_CACHE_HEADER_VERSION_ONE) return "unknown header version";
    if (header.vendorID != ctx.properties.vendorID || header.deviceID != ctx.properties.deviceID)
        return "made by another device";
    if (std::memcmp(header.pipelineCacheUUID, ctx.properties.pipelineCacheUUID, VK_UUID_SIZE) != 0)
        return "made by another driver version";
    return {};
}

namespace {

std::string readFile(const std::string& path, bool& exists) {
    std::ifstream in(path, std::ios::binary);
    exists = bool(in);
    return exists ? std::string(std::istreambuf_iterator<char>(in), {}) : std::string();
}

VkPipelineCache createCache(Context& ctx, const std::string& initial) {
    VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    info.initialDataSize = initial.size();
    info.pInitialData = initial.empty() ? nullptr : initial.data();
    VkPipelineCache cache;
    VK_CHECK(vkCreatePipelineCache(ctx.device, &info, nullptr, &cache));
    return cache;
}

}  // namespace

PipelineCache openPipelineCache(Context& ctx, const std::string& path) {
    PipelineCache c;
    c.path = path;
    std::string data;
    if (!path.empty()) {
        bool exists = false;
        data = readFile(path, exists);
        if (exists) {
            std::string problem = pipelineCacheProblem(ctx, data);
            if (!problem.empty()) {
                c.warning = "pipeline cache " + path + " is " + problem + ": ignored, it will be rebuilt";
                std::fprintf(stderr, "tp3: warning: %s\n", c.warning.c_str());
                data.clear();
            }
        }
    }
    c.cache = createCache(ctx, data);
    return c;
}

void closePipelineCache(Context& ctx, PipelineCache& c) {
    if (!c.cache) return;
    if (!c.path.empty()) {
        size_t size = 0;
        std::vector<char> data;
        if (vkGetPipelineCacheData(ctx.device, c.cache, &size, nullptr) == VK_SUCCESS) {
            data.resize(size);
            if (vkGetPipelineCacheData(ctx.device, c.cache, &size, data.data()) != VK_SUCCESS) data.clear();
        }
        // A cache that cannot be saved costs the next run some time, nothing else.
        if (data.empty() || !replaceFile(c.path, data.data(), data.size()))
            std::fprintf(stderr, "tp3: warning: could not save the pipeline cache to %s\n", c.path.c_str());
    }
    vkDestroyPipelineCache(ctx.device, c.cache, nullptr);
    c.cache = VK_NULL_HANDLE;
}

}  // namespace tp3
