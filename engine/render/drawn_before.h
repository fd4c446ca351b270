// Which hybrid variants this machine has first drawn before, kept beside the pipeline cache.
// llvmpipe compiles a pipeline's code at its first draw and keeps it in Mesa's shader cache, so
// the first draw of a variant drawn in an earlier run costs a millisecond or two, that of one
// never drawn 40-150 ms (render/first_draws.h). The idle time's first draws are judged by what
// they will cost (firstDrawSeconds): a guess from the last first draws alone, mostly of the
// cheap kind, let a never-drawn variant in where the idle time could not hold it, and it froze
// the window (the key table's `o` on the cube: 50 ms against a 1.6 ms frame).
//
// A list belongs to the shaders (a hash of their SPIR-V) and the driver (its pipeline cache UUID
// and version): the file keeps the lists of the last kDrawnBeforeLists of them, so that a
// session's key v (shaders compiled at run time, other SPIR-V) does not cost the build's list.
// Mesa's cache emptied meanwhile makes the guess wrong the other way, as it was before.
#pragma once
#include <cstdint>
#include <set>
#include <string>
#include <vector>
#include <vulkan/vulkan.h>
#include "render/model_pipelines.h"

namespace tp3 {

// The least a first draw of variants never drawn here is expected to cost. Some are cheap
// (variants whose code is another's, already in Mesa's cache) and many cheap ones in a row would
// teach a decaying guess that the next is cheap too; 2 of 10 in the key table's warm run were
// not (48 and 60 ms, against a 2 ms frame).
constexpr double kColdFirstDrawSeconds = 0.04;

constexpr size_t kDrawnBeforeLists = 4;

struct DrawnList {
    std::string identity;     // the shaders' and the driver's (drawnBeforeIdentity)
    std::set<uint64_t> keys;  // hashes of describe(key)
};
struct DrawnBefore {
    std::string path;              // empty: this run's only
    std::vector<DrawnList> lists{DrawnList{}};  // the current shaders' first, then the most recent others
    bool changed = false;          // since it was read
};

// first-draws.txt beside the pipeline cache's file; empty for an empty path.
std::string drawnBeforePath(const std::string& pipelineCachePath);
// The driver's (pipelineCacheUUID, driverVersion) and the shaders' (their SPIR-V, all stages).
std::string drawnBeforeIdentity(const VkPhysicalDeviceProperties& device,
                                const std::vector<std::vector<uint32_t>>& spirv);
// What path holds, identity's list first: none drawn where the file is missing or has no list
// for identity; nothing kept, with a one-line warning on stderr, where it is not such a file.
DrawnBefore openDrawnBefore(const std::string& path, const std::string& identity);
bool wasDrawnBefore(const DrawnBefore& d, const PipelineKey& key);
bool allDrawnBefore(const DrawnBefore& d, const std::vector<PipelineKey>& keys);
void noteDrawn(DrawnBefore& d, const PipelineKey& key);
// Other shaders (key v): their list first (none drawn, if they are new here).
void restartDrawnBefore(DrawnBefore& d, const std::string& identity);
// Writes the file if anything was noted (whole or not at all); a failure is a one-line warning:
// it costs the next run's idle time some first draws, nothing else.
void saveDrawnBefore(DrawnBefore& d);

}  // namespace tp3
