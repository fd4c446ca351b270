// A VkPipelineCache kept on disk between runs. The file is trusted only if its header names
// this driver and device (vendor, device, cache UUID); a truncated, corrupt or foreign file is
// discarded with a one-line warning and the cache starts empty.
#pragma once
#include <string>
#include <vulkan/vulkan.h>
#include "gpu/context.h"

namespace tp3 {

struct PipelineCache {
    VkPipelineCache cache = VK_NULL_HANDLE;
    std::string path;     // empty: not persistent
    std::string warning;  // why the file on disk was not used, if it was not
};

// $XDG_CACHE_HOME/tp3/pipeline-cache.bin, else (Windows) %LOCALAPPDATA%/tp3/pipeline-cache.bin,
// else ~/.cache/tp3/pipeline-cache.bin; empty when none is known.
std::string defaultPipelineCachePath();
// Why data is not a valid cache for this device, or empty when it is.
std::string pipelineCacheProblem(const Context& ctx, const std::string& data);
// path empty: an in-memory cache only. Prints the warning (once) on stderr.
PipelineCache openPipelineCache(Context& ctx, const std::string& path);
// Writes the cache back (to a temporary file renamed over the old one) and destroys it.
void closePipelineCache(Context& ctx, PipelineCache& c);

}  // namespace tp3
