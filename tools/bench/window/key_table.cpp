#include "bench/window/key_table.h"
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>
#include "bench/window/bench_options.h"
#include "bench/window/child_process.h"
#include "bench/window/key_freezes.h"
#include "bench/window/key_script.h"
#include "bench/window/models.h"
#include "window/options.h"

namespace tp3w {
namespace fs = std::filesystem;
namespace {

// One run: what it measured, and what shows that its caches were what they claim.
struct Run {
    bool ok = false;
    std::string failure;  // why not, with the end of its output
    bool validation = false;
    std::vector<KeyFreeze> keys;
    double firstFrameMs = -1;
    size_t mesaBefore = 0, mesaAfter = 0, tp3Before = 0, tp3After = 0;  // files in each cache
    double seconds = 0;
    std::string device, pacing;
};

size_t filesIn(const fs::path& dir) {
    size_t n = 0;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file(ec)) ++n;
    return n;
}

// The first line of the child's output that starts with prefix, without it.
std::string lineAfter(const std::string& path, const std::string& prefix) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
    return {};
}

std::string sizeName(const std::pair<int, int>& s) {
    return std::to_string(s.first) + "x" + std::to_string(s.second);
}

// The caches of one scenario: Mesa's disk cache and tp3's pipeline cache, both in `dir` (made
// empty for the cold run, reused by the warm one).
Run runScenario(const Options& o, const BenchOptions& b, const Model& model, const std::pair<int, int>& size,
                tp3::Shading shading, const fs::path& dir, const std::string& label) {
    const fs::path mesa = dir / "mesa", xdg = dir / "xdg";
    fs::create_directories(mesa);
    fs::create_directories(xdg);
    const fs::path log = dir / (label + ".tsv"), output = dir / (label + ".out");
    std::vector<std::string> argv = {"/proc/self/exe", "--size", sizeName(size), "--shading",
                                     tp3::shadingName(shading), "--frame-log", log.string(),
                                     "--bench-inject", keySequenceLine(), "--bench-key-gap",
                                     std::to_string(b.keyGapMs), "--shaders", o.shaderDir};
    if (*model.keys) argv.insert(argv.end(), {"--keys", model.keys});
    if (o.validate) argv.push_back("--validate");
    if (!o.device.empty()) argv.insert(argv.end(), {"--device", o.device});
    if (!o.pipelineCache) argv.push_back("--no-pipeline-cache");
    Run r;
    r.mesaBefore = filesIn(mesa);
    r.tp3Before = filesIn(xdg);
    // The script's own length, and ample time for a cold start under the validation layer.
    const double timeout = 120.0 + kFirstKeyS + (double(keySequence().size()) + 1) * b.keyGapMs / 1000.0;
    const ChildResult c = runChild(argv, {{"MESA_SHADER_CACHE_DIR", mesa.string()}, {"XDG_CACHE_HOME", xdg.string()}},
                                   output.string(), timeout);
    r.seconds = c.seconds;
    r.mesaAfter = filesIn(mesa);
    r.tp3After = filesIn(xdg);
    r.device = lineAfter(output.string(), "device: ");
    r.pacing = lineAfter(output.string(), "pacing: ");
    if (c.exitCode != 0) {
        r.validation = c.exitCode == 3;
        r.failure = describeChild(c) + "; its output ended with:\n" + tailOfFile(output.string(), 15);
        return r;
    }
    try {
        const std::vector<LoggedFrame> frames = readFrameLog(log.string());
        if (!frames.empty()) r.firstFrameMs = frames[0].presentMs;
        r.keys = keyFreezes(frames);
    } catch (const std::runtime_error& e) {
        r.failure = e.what();
        return r;
    }
    const std::vector<std::string>& sequence = keySequence();
    bool same = r.keys.size() == sequence.size();
    for (size_t i = 0; same && i < sequence.size(); ++i) same = r.keys[i].key == sequence[i];
    if (!same) {
        r.failure = "its frame log has " + std::to_string(r.keys.size()) + " keys, not the sequence's " +
                    std::to_string(sequence.size()) + " in order";
        return r;
    }
    r.ok = true;
    return r;
}

int frozenKeys(const Run& r) {
    int n = 0;
    for (const KeyFreeze& k : r.keys) n += k.froze;
    return n;
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

struct Scenario {
    const Model* model;
    std::pair<int, int> size;
    bool cold;
    std::vector<Run> runs;  // one per shading, in b.shadings' order
};

std::string cacheName(bool cold) { return cold ? "cold" : "warm"; }

void printKeyTable(const Scenario& s, const std::vector<tp3::Shading>& shadings) {
    std::printf("\n%s, %s, %s caches (ms; froze: worst > %.0f ms and > %.0f x steady)\n\n| # | key |",
                s.model->name, sizeName(s.size).c_str(), cacheName(s.cold).c_str(), kFreezeMs, kFreezeFactor);
    std::string rule = "|---:|---|";
    for (tp3::Shading sh : shadings) {
        const char* n = tp3::shadingName(sh);
        std::printf(" %s worst | steady | froze | before |", n);
        rule += "---:|---:|---|---:|";
    }
    std::printf("\n%s\n", rule.c_str());
    const std::vector<std::string>& sequence = keySequence();
    for (size_t k = 0; k < sequence.size(); ++k) {
        std::printf("| %zu | %s |", k + 1, sequence[k].c_str());
        for (const Run& r : s.runs) {
            if (!r.ok) {
                std::printf(" failed | | | |");
                continue;
            }
            const KeyFreeze& f = r.keys[k];
            std::printf(" %s | %s | %s | %s |", num(f.worstMs).c_str(), num(f.steadyMs).c_str(),
                        f.froze ? "**yes**" : "no", num(f.beforeMs).c_str());
        }
        std::printf("\n");
    }
}

}  // namespace

int runKeyTable(const Options& o, const BenchOptions& b, const std::string& xServer) {
    std::vector<std::string> modelNames = b.models;
    if (modelNames.empty()) modelNames = {"cube", "teapot"};
    std::vector<tp3::Shading> shadings = b.shadings;
    if (shadings.empty()) shadings = {tp3::Shading::Hybrid, tp3::Shading::Uber, tp3::Shading::Specialized};
    const bool cold = b.cold || !b.warm, warm = b.warm || !b.cold;

    const TempFolder folder("tp3-keys");

    std::printf("\nkey sequence (%zu keys): %s\n", keySequence().size(), keySequenceLine().c_str());
    std::fflush(stdout);
    std::vector<Scenario> scenarios;
    std::string device, pacing, failures;
    bool validation = false, failed = false;
    int number = 0;
    for (const std::string& name : modelNames) {
        const Model& model = benchModel(name);
        for (const auto& size : b.sizes) {
            Scenario coldRuns{&model, size, true, {}}, warmRuns{&model, size, false, {}};
            for (tp3::Shading sh : shadings) {
                const fs::path dir = folder.path / (std::to_string(++number) + "-" + model.name + "-" +
                                                 sizeName(size) + "-" + tp3::shadingName(sh));
                // A fresh folder: cold. The warm run reuses it once a cold run filled it (a
                // cold run is made for that even when only warm is asked for).
                for (const bool isCold : {true, false}) {
                    if (!isCold && !warm) break;
                    const std::string label = std::string(model.name) + " " + sizeName(size) + " " +
                                              tp3::shadingName(sh) + " " + cacheName(isCold);
                    Run r = runScenario(o, b, model, size, sh, dir, cacheName(isCold));
                    if (isCold && (r.mesaBefore != 0 || r.tp3Before != 0)) {
                        r.ok = false;
                        r.failure = "its cache folders were not empty before a cold run";
                    }
                    if (device.empty()) device = r.device;
                    if (pacing.empty()) pacing = r.pacing;
                    const int frozen = frozenKeys(r);
                    std::fprintf(stderr, "bench: keys: %s: %s, first frame at %.0f ms, %zu -> %zu Mesa cache files, %zu -> %zu tp3 cache files, %.1f s\n",
                                 label.c_str(),
                                 r.ok ? (std::to_string(frozen) + " of " + std::to_string(r.keys.size()) + " keys froze").c_str()
                                      : "FAILED",
                                 r.firstFrameMs, r.mesaBefore, r.mesaAfter, r.tp3Before, r.tp3After, r.seconds);
                    if (isCold && r.ok && (r.mesaAfter == 0 || (r.tp3After == 0 && o.pipelineCache)))
                        std::fprintf(stderr, "bench: keys: %s: the cold run left a cache folder empty (is Mesa's "
                                             "disk cache off, MESA_SHADER_CACHE_DISABLE?): the warm run is not warmer\n",
                                     label.c_str());
                    if (!r.ok) {
                        failures += "bench: keys: " + label + " failed: " + r.failure + "\n";
                        std::fprintf(stderr, "bench: keys: %s failed: %s\n", label.c_str(), r.failure.c_str());
                        (r.validation ? validation : failed) = true;
                    }
                    if (isCold && !cold) continue;
                    (isCold ? coldRuns : warmRuns).runs.push_back(std::move(r));
                }
            }
            if (cold) scenarios.push_back(std::move(coldRuns));
            if (warm) scenarios.push_back(std::move(warmRuns));
        }
    }

    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("\n%s; X server %s; LP_NUM_THREADS=%s; pacing: %s; keys injected into the window's "
                "input queue, the first %.1f s after the first frame, then %.1f s apart; each run a "
                "process of its own; cold: Mesa's shader cache and tp3's pipeline cache in new empty "
                "folders, warm: the same folders again\n",
                device.c_str(), xServer.c_str(), threads ? threads : "unset", pacing.c_str(), kFirstKeyS,
                b.keyGapMs / 1000.0);
    for (const Scenario& s : scenarios) printKeyTable(s, shadings);

    std::printf("\nKeys that froze the window, of %zu\n\n| model | size | cache |", keySequence().size());
    std::string rule = "|---|---|---|";
    for (tp3::Shading sh : shadings) {
        std::printf(" %s |", tp3::shadingName(sh));
        rule += "---:|";
    }
    std::printf("\n%s\n", rule.c_str());
    for (const Scenario& s : scenarios) {
        std::printf("| %s | %s | %s |", s.model->name, sizeName(s.size).c_str(), cacheName(s.cold).c_str());
        for (const Run& r : s.runs) {
            if (r.ok) std::printf(" %d |", frozenKeys(r));
            else std::printf(" failed |");
        }
        std::printf("\n");
    }

    std::printf("\nThe runs (cache files before -> after the run; first frame: ms after the window opened)\n\n"
                "| model | size | shading | cache | Mesa cache files | tp3 cache files | first frame | run |\n"
                "|---|---|---|---|---:|---:|---:|---:|\n");
    for (const Scenario& s : scenarios)
        for (size_t i = 0; i < s.runs.size(); ++i) {
            const Run& r = s.runs[i];
            const std::string first = r.firstFrameMs < 0 ? "n/a" : std::to_string(int(r.firstFrameMs + 0.5)) + " ms";
            std::printf("| %s | %s | %s | %s | %zu -> %zu | %zu -> %zu | %s | %.1f s |\n", s.model->name,
                        sizeName(s.size).c_str(), tp3::shadingName(shadings[i]), cacheName(s.cold).c_str(),
                        r.mesaBefore, r.mesaAfter, r.tp3Before, r.tp3After, first.c_str(), r.seconds);
        }
    if (!failures.empty()) std::printf("\n%s", failures.c_str());
    std::fflush(stdout);
    return failed ? 1 : validation ? 3 : 0;
}

}  // namespace tp3w
