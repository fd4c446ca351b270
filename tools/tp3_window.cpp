// tp3: the TP3 scene in a window. Same State, same controls table, same renderer as tp3-dump;
// only the target differs (a swapchain, or an offscreen image shown through X shared memory).
// Here the window (tools/window/) meets what measures it (tools/bench/window/: --bench, the
// soak, the key table's keys), which it knows only as options and frame observers.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>
#include <utility>
#include "bench/window/bench.h"
#include "bench/window/bench_options.h"
#include "bench/window/key_script.h"
#include "bench/window/soak.h"
#include "bench/window/soak_options.h"
#include "controls/controls.h"
#include "gpu/check.h"
#include "gpu/driver_quirks.h"
#include "gpu/heap_reuse.h"
#include "gpu/rasterizer_threads.h"
#include "io/state_json.h"
#include "io/texture_io.h"
#include "window/app.h"
#include "window/frame_observer.h"
#include "window/main_loop.h"
#include "window/options.h"

namespace {

using tp3w::App;
using tp3w::Capture;
using tp3w::FrameObserver;
using tp3w::Options;

void say(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

// Before a window opens: a texture the state or the --keys would show must decode, so an
// unusable file is a usage error (TextureError) rather than a window that opens and fails.
void probeTexture(const tp3::State& before, const tp3::State& after) {
    const int t = after.varsUnif.texnumero;
    if (t != tp3::TextureNone && t != before.varsUnif.texnumero) (void)tp3::loadTexture(tp3::texturePath(t));
}

// The exit never waits for idle-priority work (an anticipated variant's build, which a busy
// machine may give no core for seconds): it is raised back to normal priority, and where the
// system refuses (Linux, unprivileged: RLIMIT_NICE), tp3 takes its window off the screen and
// ends at once without tearing the device down (a driver call still runs on that thread; the
// process's end frees it all). The kernel still ends the process only once that thread has run
// again (measured with 4 busy loops on 2 cores: 11-17 s), which no call of ours can shorten;
// the window is gone meanwhile.
void endWithoutIdleWork(App& app, tp3::ValidationLog& log, bool validate) {
    tp3::ModelPipelines& m = app.renderer.modelPipelines;
    if (!tp3::idleWorkRunning(m) || tp3::raiseIdleWork(m)) return;  // then the teardown waits boundedly
    say("exit: a pipeline build still runs at idle priority and the system will not raise it; "
        "ending without waiting for it (the pipeline cache is not saved this time)");
    const int code = tp3::validationExitCode(log, validate, "tp3");
    app.hide();
    std::fflush(nullptr);
    std::_Exit(code);
}

// The loop's observers, each hook passed on to each in order: the soak, then --bench-inject's
// keys (a hidden option, which a soak may be given too).
class Observers final : public FrameObserver {
public:
    explicit Observers(std::vector<FrameObserver*> list) : list_(std::move(list)) {}
    void loopStarts(bool paced) override {
        for (FrameObserver* o : list_) o->loopStarts(paced);
    }
    void beforeFrame(App& app, tp3::State& s, int presented) override {
        for (FrameObserver* o : list_) o->beforeFrame(app, s, presented);
    }
    void afterFrame(App& app, int presented, const tp3::State& s) override {
        for (FrameObserver* o : list_) o->afterFrame(app, presented, s);
    }
    bool wantsCapture(int frame) const override {
        for (const FrameObserver* o : list_)
            if (o->wantsCapture(frame)) return true;
        return false;
    }
    void captured(int frame, const tp3::State& s, const Capture& c) override {
        for (FrameObserver* o : list_)
            if (o->wantsCapture(frame)) o->captured(frame, s, c);
    }
    void loopEnded() override {
        for (FrameObserver* o : list_) o->loopEnded();
    }

private:
    std::vector<FrameObserver*> list_;
};

// tp3's command line: the window's options, and beside them the bench's and the soak's.
struct Command {
    Options window;
    tp3w::BenchOptions bench;
    tp3w::SoakOptions soak;
};

int run(const Command& command) {
    const Options& o = command.window;
    if (o.listDevices) {
        for (const std::string& line : tp3::describeDevices()) std::printf("%s\n", line.c_str());
        return 0;
    }
    if (command.bench.on) return tp3w::runBench(o, command.bench);
    tp3::State s;
    if (!o.stateIn.empty()) s = tp3::loadStateFile(o.stateIn);
    if (o.lambertByDerivatives) s.lambertByDerivatives = *o.lambertByDerivatives;
    // The window's size in screen coordinates: --size, else the state file's frame size. From
    // here on the state's width and height are each frame's size in pixels (window/main_loop.h).
    const auto [windowWidth, windowHeight] = o.size ? *o.size : std::pair{s.width, s.height};
    // The inputs are tried on a copy first, so a typo is a usage error before any window opens.
    tp3::State probe = s;
    probeTexture(tp3::State{}, probe);  // a --state file's texture
    for (const std::string& token : tp3::splitInputs(o.keys)) {
        const tp3::InputResult r = tp3::applyInput(probe, token);
        probeTexture(probe, r.state);
        probe = r.state;
        if (r.quit) break;
    }

    tp3::ContextOptions co;
    co.validate = o.validate;
    co.device = o.device;
    co = tp3::contextOptionsFromEnvironment(co);
    std::shared_ptr<tp3::ValidationLog> log;
    {
        App app;
        tp3::RendererOptions ro;
        ro.shading = o.shading;
        ro.wireframe = o.wireframe;
        ro.warmDraws = true;  // first draws off-frame (CPU devices only: render/first_draws.h)
        ro.uberAtCreation = false;  // the first frame first (window/main_loop.cpp)
        if (o.maxVariants) ro.maxVariants = size_t(*o.maxVariants);
        if (o.pipelineCache) ro.pipelineCachePath = tp3::defaultPipelineCachePath();
        tp3w::openApp(app, windowWidth, windowHeight, co, ro, o.present);
        log = app.ctx.log;
        say(std::string("device: ") + app.ctx.properties.deviceName);
        say(tp3::anisotropyChoice(app.ctx));
        if (const tp3::RasterizerThreads t = tp3::keepRasterizerThreadsApart(); !t.line.empty()) say(t.line);
        // --soak (or --report-memory alone) drives the window; a run of --bench's key table
        // presses its keys into the window's own input queue.
        tp3w::Soak soak(command.soak, o.frames);
        tp3w::KeyScript script(tp3::splitInputs(command.bench.inject), command.bench.keyGapMs / 1000.0);
        std::vector<FrameObserver*> observers = {&soak};
        if (!command.bench.inject.empty()) observers.push_back(&script);
        Observers watch(std::move(observers));
        tp3w::runWindow(app, o, s, &watch);
        if (o.shading == tp3::Shading::Hybrid) say(tp3::hybridSummary(app.renderer.modelPipelines));
        endWithoutIdleWork(app, *log, co.validate);
    }  // everything destroyed here: the layer reports leaks now, before the count is read
    return tp3::validationExitCode(*log, co.validate, "tp3");
}

}  // namespace

int main(int argc, char** argv) {
    Command c;
    tp3w::MoreOptions more;
    more.afterPacing = [&c](tp3cli::OptionReader& cli) { tp3w::declareBenchOptions(cli, c.bench); };
    more.testAids = [&c](tp3cli::OptionReader& cli) { tp3w::declareSoakOptions(cli, c.soak); };
    more.hidden = [&c](tp3cli::OptionReader& cli) { tp3w::declareHiddenBenchOptions(cli, c.bench); };
    const auto cli = tp3w::optionReader(c.window, more);
    return tp3cli::runReportingErrors("tp3", cli->usage(), [&] {
        if (!cli->parse(argc, argv)) return 0;
        tp3w::finishSoakOptions(c.soak, c.window.frames);  // before the window's: --soak N is --frames N
        tp3w::finishOptions(c.window);
        // lavapipe frees and refaults megabytes a draw otherwise. Not in a soak with its memory
        // reported: its bound is about leaks, and the slack kept at the top of each thread's
        // arena, which malloc_trim cannot return, would pass for one (+12 MB over 9,000 frames).
        if (!c.soak.reportMemory) tp3::keepFreedMemoryForReuse();
        return run(c);
    });
}
