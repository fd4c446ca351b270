#include "bench/window/bench.h"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <memory>
#include <vector>
#include "bench/window/key_table.h"
#include "bench/window/models.h"
#include "bench/window/state_table.h"
#include "bench/window/x_server.h"
#include "cli_args.h"
#include "controls/controls.h"
#include "gpu/context.h"
#include "render/headless.h"
#include "window/app.h"
#include "window/frame_observer.h"
#include "window/main_loop.h"
#include "window/options.h"

namespace tp3w {
namespace {

constexpr PresentPath kPaths[] = {PresentPath::Swapchain, PresentPath::Shm};

struct Steady {
    double frameMs = -1;
    double serverCpuMs = -1;  // the X server's CPU per frame; -1: not measured
    std::string unavailable;  // why the path could not run, if it could not
};

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Reads the wall clock (and the X server's CPU) after frames `first` and `last` of one run: of
// the headless renderer, or of the window as its loop's observer (window/frame_observer.h).
struct Stopwatch final : FrameObserver {
    const BenchOptions& b;
    pid_t server = -1;
    double t0 = 0, t1 = 0, cpu0 = -1, cpu1 = -1;

    Stopwatch(const BenchOptions& options, pid_t xServer = -1) : b(options), server(xServer) {}
    void afterFrame(App&, int presented, const tp3::State&) override { after(presented); }
    void after(int frame) {
        if (frame != b.first && frame != b.last) return;
        const double t = now(), cpu = server > 0 ? processCpuSeconds(server) : -1;
        (frame == b.first ? t0 : t1) = t;
        (frame == b.first ? cpu0 : cpu1) = cpu;
    }
    Steady result() const {
        const double frames = b.last - b.first;
        Steady s;
        s.frameMs = 1000 * (t1 - t0) / frames;
        if (cpu0 >= 0 && cpu1 >= 0) s.serverCpuMs = 1000 * (cpu1 - cpu0) / frames;
        return s;
    }
};

tp3::State sceneOf(const Model& m, int width, int height) {
    tp3::State s;
    for (const std::string& token : tp3::splitInputs(m.keys)) s = tp3::applyInput(s, token).state;
    s.width = width;
    s.height = height;
    return s;
}

Steady headlessFrame(tp3::Headless& h, const tp3::State& s, const BenchOptions& b) {
    Stopwatch clock{b};
    tp3::FrameRGBA8 out;  // as tp3-dump: render, read back, copy out
    for (int frame = 1; frame <= b.last; ++frame) {
        tp3::renderFrameInto(h, s, out);
        clock.after(frame);
    }
    return clock.result();
}

Steady windowFrame(const Options& o, const BenchOptions& b, const tp3::ContextOptions& co,
                   const tp3::RendererOptions& ro, PresentPath path, const tp3::State& s, pid_t server,
                   const std::shared_ptr<tp3::ValidationLog>& log) {
    App app;
    app.ctx.log = log;  // one count for the whole bench
    try {
        openApp(app, s.width, s.height, co, ro, path);
    } catch (const tp3cli::UsageError& e) {
        Steady unavailable;
        unavailable.unavailable = e.what();
        return unavailable;
    }
    Options run;  // the loop as tp3 --frames runs it: unpaced, no inputs
    run.frames = b.last;
    run.shaderDir = o.shaderDir;
    Stopwatch clock{b, server};
    runWindow(app, run, s, &clock);
    return clock.result();
}

// The median of each figure over the repeats (the machine is shared: one run can be slow).
Steady median(std::vector<Steady> runs) {
    if (!runs.empty() && !runs[0].unavailable.empty()) return runs[0];
    auto mid = [&](double Steady::*field) {
        std::vector<double> v;
        for (const Steady& r : runs) v.push_back(r.*field);
        std::sort(v.begin(), v.end());
        return v.empty() ? -1.0 : v[v.size() / 2];
    };
    Steady m;
    m.frameMs = mid(&Steady::frameMs);
    m.serverCpuMs = mid(&Steady::serverCpuMs);
    return m;
}

std::string ms(double v) {
    if (v < 0) return "n/a";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f ms", v);
    return buf;
}

std::string ratio(double window, double headless) {
    if (window < 0 || headless <= 0) return "n/a";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2fx", window / headless);
    return buf;
}

// The steady table; returns the validation exit status.
int steadyTable(const Options& o, const BenchOptions& b, pid_t server, const std::string& xName) {
    tp3::ContextOptions co;
    co.validate = o.validate;
    co.device = o.device;
    co = tp3::contextOptionsFromEnvironment(co);
    tp3::RendererOptions ro;
    ro.shading = tp3::Shading::Specialized;  // the same pipelines in the window and headless
    if (o.pipelineCache) ro.pipelineCachePath = tp3::defaultPipelineCachePath();
    auto log = std::make_shared<tp3::ValidationLog>();

    std::string device, rows;
    {
        tp3::Headless h;
        h.ctx.log = log;
        tp3::createHeadless(h, co, VK_FORMAT_R8G8B8A8_UNORM, ro);
        device = h.ctx.properties.deviceName;
        for (const auto& [w, hgt] : b.sizes)
            for (const Model& m : kModels) {
                if (b.models.empty() ? !m.steady
                                     : std::find(b.models.begin(), b.models.end(), m.name) == b.models.end())
                    continue;
                const tp3::State s = sceneOf(m, w, hgt);
                // Interleaved, each repeat in a rotated order (headless, swapchain, shm; then
                // swapchain, shm, headless; ...), so that a slow spell of the shared machine, or
                // what one run leaves behind for the next, falls on every column alike.
                constexpr size_t kColumns = 1 + std::size(kPaths);
                std::vector<Steady> runs[kColumns];
                for (int r = 0; r < b.repeats; ++r)
                    for (size_t i = 0; i < kColumns; ++i) {
                        const size_t c = (i + size_t(r)) % kColumns;
                        runs[c].push_back(c == 0 ? headlessFrame(h, s, b)
                                                 : windowFrame(o, b, co, ro, kPaths[c - 1], s, server, log));
                    }
                const std::vector<Steady>& headlessRuns = runs[0];
                const Steady headless = median(headlessRuns);
                std::string row = std::string("| ") + m.name + " | " + std::to_string(w) + "x" +
                                  std::to_string(hgt) + " | " + ms(headless.frameMs);
                for (size_t p = 0; p < std::size(kPaths); ++p) {
                    const Steady win = median(runs[1 + p]);
                    if (!win.unavailable.empty()) std::printf("bench: %s\n", win.unavailable.c_str());
                    row += " | " + ms(win.frameMs) + " | " + ratio(win.frameMs, headless.frameMs) +
                           " | " + ms(win.serverCpuMs);
                }
                rows += row + " |\n";
                std::fflush(stdout);
            }
        tp3::destroyHeadless(h);
    }
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("\n%s; X server %s; LP_NUM_THREADS=%s; shading specialized; steady frame = (time "
                "after %d frames - time after %d) / %d, median of %d runs\n\n",
                device.c_str(), xName.c_str(),
                threads ? threads : "unset", b.last, b.first, b.last - b.first, b.repeats);
    std::printf("| model | size | headless | swapchain window | ratio | X server CPU | shm window | "
                "ratio | X server CPU |\n|---|---|---:|---:|---:|---:|---:|---:|---:|\n%s",
                rows.c_str());
    std::fflush(stdout);
    return tp3::validationExitCode(*log, co.validate, "tp3");
}

}  // namespace

int runBench(const Options& o, BenchOptions b) {
    if (b.sizes.empty()) b.sizes = {{900, 600}, {1800, 1200}};
    // Each once, in a fixed order (the tables' columns and rows do not follow the command line).
    auto given = [](const auto& list, const auto& item) {
        return std::find(list.begin(), list.end(), item) != list.end();
    };
    std::vector<std::string> models;
    for (const Model& m : kModels)
        if (given(b.models, std::string(m.name))) models.push_back(m.name);
    b.models = models;
    std::vector<tp3::Shading> shadings;
    for (tp3::Shading sh : {tp3::Shading::Hybrid, tp3::Shading::Uber, tp3::Shading::Specialized})
        if (given(b.shadings, sh)) shadings.push_back(sh);
    b.shadings = shadings;
    XServer own;
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) {
        int width = 1920, height = 1280;  // the size of docs/present-paths.md's figures; larger if a size needs it
        for (const auto& [w, h] : b.sizes) {
            width = std::max(width, w);
            height = std::max(height, h);
        }
        own = startXvfb(width, height);
        setenv("DISPLAY", own.display.c_str(), 1);
    }
    struct XServerGuard {
        XServer& x;
        ~XServerGuard() { stopXServer(x); }
    } guard{own};

    const std::string xName = own.pid > 0 ? own.display + " (Xvfb, started by the bench)"
                                          : std::string(display) + " (not ours: its CPU is not measured)";
    const int steady = b.steadyTable ? steadyTable(o, b, own.pid, xName) : 0;
    const int keys = b.keyTable ? runKeyTable(o, b, xName) : 0;
    BenchOptions sb = b;
    if (!b.framesGiven) {
        sb.first = 10;
        sb.last = 60;
    }
    const int states = b.stateTable ? runStateTable(o, sb, xName) : 0;
    if (steady == 1 || keys == 1 || states == 1) return 1;
    return std::max({steady, keys, states});
}

}  // namespace tp3w
