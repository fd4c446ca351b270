#include "render/warmup.h"
#include <strings.h>
#include <sys/stat.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include "render/headless.h"
#include "render/renderer.h"

namespace tp3 {

struct Warmup {
    std::mutex mutex;  // workers may warm two variants at once; one device draws at a time
    ContextOptions options;
    VkFormat format = VK_FORMAT_UNDEFINED;
    Headless headless;
    bool made = false, failed = false;
    std::vector<std::vector<uint32_t>> pendingShaders;  // to install before the next draw
    int shaderGeneration = 0;
    int draws = 0;
    // The record: one line per variant warmed (recordLine), loaded on first use.
    std::string recordPath, driver;
    std::set<std::string> recorded;
    bool recordLoaded = false;
    uint64_t shaderHash = 0;  // of the SPIR-V the main renderer uses (0: the build's, not read yet)

    ~Warmup() {
        if (made) destroyHeadless(headless);
    }
};

namespace {

// A record longer than this is started again: it only grows with new drivers and shaders.
constexpr size_t kMaxRecordLines = 4096;

bool mesaCacheDisabled() {
    const char* v = std::getenv("MESA_SHADER_CACHE_DISABLE");
    return v && (!std::strcmp(v, "1") || !strcasecmp(v, "true") || !strcasecmp(v, "yes"));
}

// Mesa's on-disk cache folder, found as Mesa finds it.
std::string mesaCacheDir() {
    if (const char* d = std::getenv("MESA_SHADER_CACHE_DIR"); d && *d) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/mesa_shader_cache";
    if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/mesa_shader_cache";
    return {};
}

// Whether Mesa's cache may hold what the record says was warmed: a cache that was deleted has
// no index file until Mesa writes to it again, and then holds nothing yet.
bool mesaCacheExists(const std::string& dir) {
    struct stat st {};
    return !dir.empty() && stat((dir + "/index").c_str(), &st) == 0;
}

uint64_t hashShaders(const std::vector<std::vector<uint32_t>>& spirv) {
    uint64_t h = 1469598103934665603ull;  // FNV-1a over every word of every stage
    for (const auto& stage : spirv) {
        for (uint32_t word : stage) h = (h ^ word) * 1099511628211ull;
        h = (h ^ stage.size()) * 1099511628211ull;
    }
    return h;
}

// The variant as Mesa's cache sees it: driver, shaders, specialization, stages, colour format.
// Not the texture nor the sampler, though llvmpipe's code depends on them too: the warm-up only
// ever draws the state a variant was first built for, so a later texture is not warmed either
// way, and a record that named them would have a new line, and a warm-up device made, whenever
// a variant met another texture after a shader reload.
std::string recordLine(const Warmup& w, const std::string& mesaCache, const PipelineKey& key) {
    return w.driver + " format " + std::to_string(w.format) + " shaders " + std::to_string(w.shaderHash) +
           " mesa-cache " + mesaCache + " " + describe(key);
}

void loadRecord(Warmup& w) {
    w.recordLoaded = true;
    if (w.recordPath.empty()) return;
    std::ifstream in(w.recordPath);
    for (std::string line; std::getline(in, line);)
        if (!line.empty()) w.recorded.insert(line);
    if (w.recorded.size() > kMaxRecordLines) {
        w.recorded.clear();
        std::ofstream(w.recordPath, std::ios::trunc);
    }
}

void appendRecord(Warmup& w, const std::string& line) {
    w.recorded.insert(line);
    if (w.recordPath.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(w.recordPath).parent_path(), ec);
    std::ofstream out(w.recordPath, std::ios::app);
    out << line << '\n';
    if (!out) {
        std::fprintf(stderr, "tp3: warning: cannot write the warm-up record %s; it is kept in memory\n",
                     w.recordPath.c_str());
        w.recordPath.clear();
    }
}

}  // namespace

std::shared_ptr<Warmup> makeWarmup(const Context& main, const ContextOptions& options, VkFormat colourFormat,
                                   std::string recordPath) {
    auto w = std::make_shared<Warmup>();
    w->headless.ctx.log = main.log;
    w->options = options;
    w->options.instanceExtensions.clear();  // no surface on the warm-up device
    w->options.swapchain = false;
    w->format = colourFormat;
    w->recordPath = std::move(recordPath);
    char uuid[2 * VK_UUID_SIZE + 1] = {};
    for (unsigned i = 0; i < VK_UUID_SIZE; ++i)
        std::snprintf(uuid + 2 * i, 3, "%02x", main.properties.pipelineCacheUUID[i]);
    w->driver = std::to_string(main.properties.vendorID) + ":" + std::to_string(main.properties.deviceID) + ":" +
                std::to_string(main.properties.driverVersion) + ":" + uuid;
    return w;
}

std::string warmupRecordPath(const std::string& pipelineCachePath) {
    if (pipelineCachePath.empty()) return {};
    return (std::filesystem::path(pipelineCachePath).parent_path() / "warmed-variants.txt").string();
}

bool warmDraw(Warmup& w, const State& s, const PipelineKey& key) {
    std::lock_guard<std::mutex> lock(w.mutex);
    if (w.failed || mesaCacheDisabled()) return false;
    try {
        if (!w.recordLoaded) loadRecord(w);
        if (w.shaderHash == 0) w.shaderHash = hashShaders(builtShaderSpirv());
        const std::string mesaCache = mesaCacheDir();
        const std::string line = recordLine(w, mesaCache, key);
        const bool listed = w.recorded.count(line) > 0;
        if (listed && mesaCacheExists(mesaCache)) return false;
        if (!w.made) {
            RendererOptions ro;  // specialized, in-memory cache: only Mesa's cache matters
            createHeadless(w.headless, w.options, w.format, ro);
            w.made = true;
        }
        if (!w.pendingShaders.empty()) {
            replaceShaders(w.headless.renderer, w.pendingShaders);
            w.pendingShaders.clear();
            ++w.shaderGeneration;
        }
        State small = s;
        small.width = 64;
        small.height = 48;
        drawFrame(w.headless, small);
        ++w.draws;
        if (!listed) appendRecord(w, line);
        return true;
    } catch (const std::exception& e) {
        w.failed = true;
        std::fprintf(stderr, "tp3: warning: pipeline warm-up off: %s\n", e.what());
        return false;
    }
}

void warmShaders(Warmup& w, const std::vector<std::vector<uint32_t>>& spirv) {
    std::lock_guard<std::mutex> lock(w.mutex);
    w.pendingShaders = spirv;
    w.shaderHash = hashShaders(spirv);
}

int warmShaderGeneration(Warmup& w) {
    std::lock_guard<std::mutex> lock(w.mutex);
    return w.shaderGeneration;
}

int warmDrawCount(Warmup& w) {
    std::lock_guard<std::mutex> lock(w.mutex);
    return w.draws;
}

}  // namespace tp3
