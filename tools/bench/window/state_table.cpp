#include "bench/window/state_table.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include "bench/window/bench_options.h"
#include "bench/window/child_process.h"
#include "bench/window/key_freezes.h"
#include "bench/window/models.h"
#include "scene/state.h"
#include "window/frame_log.h"
#include "window/options.h"

namespace tp3w {
namespace fs = std::filesystem;
namespace {

constexpr double k60HzMs = 1000.0 / 60.0;

struct Measured {
    bool ok = false;
    std::string failure;
    bool validation = false;
    double medianMs = -1, p95Ms = -1, firstPresentMs = -1;
};

// The nearest-rank percentile (p in (0, 1]).
double percentile(std::vector<double> v, double p) {
    if (v.empty()) return -1;
    std::sort(v.begin(), v.end());
    const size_t rank = size_t(std::ceil(p * double(v.size())));
    return v[std::min(v.size(), std::max<size_t>(rank, 1)) - 1];
}

Measured measure(const Options& o, const BenchOptions& b, const BenchState& st, const std::string& size,
                 const fs::path& dir, int number) {
    const fs::path log = dir / (std::to_string(number) + ".tsv"), output = dir / (std::to_string(number) + ".out");
    std::vector<std::string> argv = {"/proc/self/exe", "--size", size, "--frames", std::to_string(b.last),
                                     "--frame-log", log.string(), "--shading", tp3::shadingName(o.shading),
                                     "--shaders", o.shaderDir};
    if (!st.keys.empty()) argv.insert(argv.end(), {"--keys", st.keys});
    if (o.validate) argv.push_back("--validate");
    if (!o.device.empty()) argv.insert(argv.end(), {"--device", o.device});
    if (!o.pipelineCache) argv.push_back("--no-pipeline-cache");
    Measured m;
    const ChildResult c = runChild(argv, {}, output.string(), 120.0 + 2.0 * b.last);
    if (c.exitCode != 0) {
        m.validation = c.exitCode == 3;
        m.failure = describeChild(c) + "; its output ended with:\n" + tailOfFile(output.string(), 15);
        return m;
    }
    try {
        const std::vector<LoggedFrame> frames = readFrameLog(log.string());
        if (int(frames.size()) != b.last)
            throw std::runtime_error("its frame log has " + std::to_string(frames.size()) + " frames, not " +
                                     std::to_string(b.last));
        std::vector<double> intervals;
        for (size_t i = size_t(b.first); i < frames.size(); ++i)
            intervals.push_back(frames[i].presentMs - frames[i - 1].presentMs);
        m.medianMs = medianOf(intervals);
        m.p95Ms = percentile(intervals, 0.95);
        m.firstPresentMs = frames[0].presentMs;
    } catch (const std::runtime_error& e) {
        m.failure = e.what();
        return m;
    }
    m.ok = true;
    return m;
}

std::string num(double v) {
    if (v < 0) return "n/a";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

}  // namespace

int runStateTable(const Options& o, const BenchOptions& b, const std::string& xServer) {
    std::vector<BenchState> states = benchStates(b.models);
    if (b.stateLimit > 0 && size_t(b.stateLimit) < states.size()) states.resize(size_t(b.stateLimit));
    const TempFolder folder("tp3-states");

    bool failed = false, validation = false;
    int number = 0;
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("\nState table: %zu states; each a process of its own, `tp3 --size WxH --keys K --frames %d "
                "--shading %s`, unpaced; present intervals of frames %d-%d; X server %s; LP_NUM_THREADS=%s\n",
                states.size(), b.last, tp3::shadingName(o.shading), b.first, b.last, xServer.c_str(),
                threads ? threads : "unset");
    for (const auto& [w, h] : b.sizes) {
        const std::string size = std::to_string(w) + "x" + std::to_string(h);
        std::vector<std::pair<const BenchState*, Measured>> rows;
        for (const BenchState& st : states) {
            Measured m = measure(o, b, st, size, folder.path, ++number);
            std::fprintf(stderr, "bench: states: %s, %s: %s\n", size.c_str(), st.name.c_str(),
                         m.ok ? (num(m.medianMs) + " ms median, " + num(m.p95Ms) + " ms p95").c_str()
                              : ("FAILED: " + m.failure).c_str());
            if (!m.ok) (m.validation ? validation : failed) = true;
            rows.emplace_back(&st, std::move(m));
        }
        const double base = rows.front().second.medianMs;  // the default state, measured first
        std::stable_sort(rows.begin(), rows.end(),
                         [](const auto& a, const auto& b) { return a.second.medianMs > b.second.medianMs; });
        int over60 = 0, over3x = 0;
        for (const auto& [st, m] : rows) {
            over60 += m.ok && m.medianMs > k60HzMs;
            over3x += m.ok && base > 0 && m.medianMs > 3.0 * base;
        }
        std::printf("\n%s: %d of %zu states over 16.7 ms (60 Hz), %d over 3x the default state's %s ms\n\n"
                    "| # | state | keys | median | p95 | x default | first present |\n"
                    "|---:|---|---|---:|---:|---:|---:|\n",
                    size.c_str(), over60, rows.size(), over3x, num(base).c_str());
        int rank = 0;
        for (const auto& [st, m] : rows) {
            if (!m.ok) {
                std::printf("| %d | %s | %s | failed | | | |\n", ++rank, st->name.c_str(), st->keys.c_str());
                continue;
            }
            std::printf("| %d | %s | %s | %s ms | %s ms | %s | %s ms |\n", ++rank, st->name.c_str(),
                        st->keys.empty() ? "-" : st->keys.c_str(), num(m.medianMs).c_str(), num(m.p95Ms).c_str(),
                        base > 0 ? (num(m.medianMs / base) + "x").c_str() : "n/a", num(m.firstPresentMs).c_str());
        }
        std::fflush(stdout);
    }
    return failed ? 1 : validation ? 3 : 0;
}

}  // namespace tp3w
