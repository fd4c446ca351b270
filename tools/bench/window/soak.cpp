#include "bench/window/soak.h"
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <malloc.h>
#include <vector>
#include <GLFW/glfw3.h>
#include "cli_args.h"
#include "controls/controls.h"
#include "io/image_io.h"
#include "io/state_json.h"
#include "render/first_draws.h"
#include "render/model_pipelines.h"
#include "window/app.h"
#include "window/input.h"

namespace tp3w {

namespace {

// The end of the warm-up: pipelines (every reachable variant, in hybrid mode), meshes, textures
// all made by the two tours. From it frames are checked for stalls and captured, and the
// paced soak (shorter) reads its memory reference there.
constexpr int kWarmUpEnd = 1000;
// The unpaced soaks' memory reference, later: lavapipe compiles its own shader code lazily, per
// pipeline and the state it is drawn with, and keeps it with the pipeline; the über pipelines
// (kept for good) meet combinations the tours do not make (a transparent torus, the teapot's
// filled wireframe, each under its own keys) in the first thousand random frames. Measured
// (seed 2, heaptrack): 6 MB more held at frame 2,400 than at 1,100, all allocated on lavapipe's
// queue thread; from frame 2,000 to 10,000 the heap in use then grows by 2%, and flat to 25,000.
// Read there by the unpaced soaks that run at least kLateCompared frames past it (the
// 10,000-frame ones); the shorter (and the paced soak) read at kWarmUpEnd.
constexpr int kLateReference = 2000;
constexpr int kLateCompared = 6000;
constexpr int kEarlyMemoryFrame = 500;  // also printed, within the second tour
// The resizes stay within a small range (the soak test opens 320x240): each one recreates the
// swapchain, which is the path under test, not the cost of large frames.
constexpr int kMinWidth = 240, kMaxWidth = 400, kMinHeight = 180, kMaxHeight = 300;
constexpr int kMaxDrag = 30;   // pixels per drag event, each way
constexpr int kMaxWheel = 3;   // wheel steps per event, each way
constexpr int kMemoryEvery = 1000;  // --report-memory also prints every this many frames
// Paced: one random event every kPacedGap frames (0.2 s at 60 Hz, a quick person's pace), so
// that idle time comes between them; usable textures swapped in at kFixTexturesFrame, before
// the memory reference (an upload after it would read as growth).
constexpr int kPacedGap = 12;
constexpr int kFixTexturesFrame = 600;
constexpr int kCaptureEvery = 250;  // --soak-frames: from kWarmUpEnd on
constexpr int kMaxSoakTessellation = 64;  // paced: key 2 only below (the teapot at 256: ~1 s, 120 MB)
// The frames before each of the two readings with no input: the second starts from the state
// and window size the first had. What the driver holds depends on the scene drawn (e.g.
// llvmpipe's geometry-shader output for the teapot in Lambert: ~10 MB, measured), so only
// readings of the same scene compare; the difference between them is then what leaked.
// Halfway through them, what the renderer's bounded caches hold beyond the frame's own is
// retired (retireAllButTheFrames): the dozen variants the bound keeps depend on the keys before
// and one costs 2-4 MB, the paced soak's meshes of other tessellations (up to 3) and made-ahead
// variants likewise, and the teapot's corners (1.2 MB, kept with its mesh) exist once its
// wireframe has been drawn; without it the end's reading moved by +4% to +12% of the reference's.
constexpr int kStill = 10;
// Key v (recompile the GLSL, swap the pipelines) costs about a second on lavapipe, so it is
// pressed on fixed frames rather than drawn at random, each press followed by the warm-up tour
// (the new pipelines' driver variants are compiled anew). Twice before the memory reference:
// measured (seed 1), the second generation of pipelines and variants costs about 5-8 MB more than
// the first (the heap's high-water mark: the new variants do not all fit where the old ones
// were), and from then on every reload comes back to that level; the reference must be taken
// on it. Then every kReloadEvery frames.
constexpr int kReloadEvery = 2500;

// The warm-up tour, after each press of v, in two parts, one frame a step, each an odometer
// (the first dial turns every step, the next one each time the first comes round, and so on,
// until every dial is back where it was): every combination of the keys that change what the
// driver compiles (lavapipe builds shader variants lazily, per pipeline and bound state), then
// every model with every texture (the renderer keeps one mesh per model and texture). Without
// it, combinations seen for the first time late in a random run grow the memory like a leak
// would (measured: +3% by frame 3000 with the models toured under one texture only), and the
// memory after frame 1000 would not be a steady state to compare the end with.
struct Dial {
    const char* key;
    int positions;  // presses that bring it back where it was
};
// Every key that changes the effect set (render/effects.h) the soak can reach: the others
// (attenuation, two-sided, local viewer, scene colour, no spot, no specular) are the scene's
// constants, which no key changes. So in hybrid mode every reachable variant exists after a tour.
constexpr Dial kDrawStateDials[] = {{"g", 2}, {"i", 3}, {"o", 3}, {"t", 3}, {"r", 2}, {"s", 2}, {"n", 2}};
constexpr Dial kMeshDials[] = {{"t", 3}, {"m", 7}};
template <size_t N>
constexpr int combinations(const Dial (&dials)[N]) {
    int n = 1;
    for (const Dial& d : dials) n *= d.positions;
    return n;
}
constexpr int kDrawStates = combinations(kDrawStateDials);          // 432
constexpr int kTourFrames = kDrawStates + combinations(kMeshDials);  // 453, after the frame of the v
constexpr int kReloads[] = {1, 1 + kTourFrames + 1};
static_assert(kReloads[1] + kTourFrames < kWarmUpEnd - kStill, "the warm-up ends before the memory reference");
// Paced, after the second tour: the keys only the paced soak presses, so that what they make
// for the first time (the lens's pipelines per shape and llvmpipe's variants of them, the
// meshes of each tessellation) is made before the memory reference: the lens on each model
// (an odometer over l and m), then each model's tessellations 64, 32, 16, 8 and back to 32.
constexpr Dial kLensDials[] = {{"l", 3}, {"m", 7}};
constexpr const char* kTessellationRound[] = {"2", "1", "1", "1", "2", "2"};
constexpr int kTessellationSteps = int(std::size(kTessellationRound));
constexpr int kPacedTourFrames = combinations(kLensDials) + kTessellationSteps * 7;
static_assert(kReloads[1] + kTourFrames + kPacedTourFrames < kWarmUpEnd - kStill,
              "the paced tour ends before the memory reference");
// The frames after kWarmUpEnd are timed against the stall limits (bench/window/frame_times.h): the
// two first tours compile every pipeline and driver variant for the first time, which is the
// start-up's cost, not a stall. The later tours (after each v) are checked.

// Step step of an odometer over dials: the keys of the dials that turn.
template <size_t N>
std::vector<const char*> turnDials(const Dial (&dials)[N], int step) {
    std::vector<const char*> keys;
    int period = 1;
    for (const Dial& d : dials) {
        keys.push_back(d.key);
        period *= d.positions;
        if ((step + 1) % period != 0) break;  // this dial has not come round: the next stays
    }
    return keys;
}

void say(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

// The keys a soak presses at random: every token (aliases too) of the keys that neither quit nor
// reload the shaders (v has its own frames: kReloads, kReloadEvery), nor belong to the accuracy
// lens (l, 1, 2): each new (model, tessellation) is a mesh made on the key's frame and kept (the
// teapot at 256 segments is 4 million triangles, about a second to make and 120 MB), and the
// lens keeps its three frame-sized images once turned on, which neither the stall rule nor the
// memory bound is about.
const std::vector<std::string>& soakKeys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k;
        for (const tp3::KeyEntry& e : tp3::controlsTable()) {
            if (e.action != tp3::KeyAction::None) continue;
            for (const std::string& t : e.tokens)
                if (t != "l" && t != "1" && t != "2") k.push_back(t);
        }
        return k;
    }();
    return keys;
}

std::vector<const char*> pacedTourKeys(int step) {
    if (step < combinations(kLensDials)) return turnDials(kLensDials, step);
    step -= combinations(kLensDials);
    std::vector<const char*> keys{kTessellationRound[step % kTessellationSteps]};
    if (step % kTessellationSteps == kTessellationSteps - 1) keys.push_back("m");  // the next model
    return keys;
}

// Paced: the unpaced soak's keys, and the lens and the tessellation.
const std::vector<std::string>& pacedSoakKeys() {
    static const std::vector<std::string> keys = [] {
        std::vector<std::string> k = soakKeys();
        for (const char* t : {"l", "1", "2"}) k.push_back(t);
        return k;
    }();
    return keys;
}

std::string kib(long v) { return v < 0 ? std::string("unknown") : std::to_string(v) + " kB"; }

std::string percentFrom(long now, long then, int frame) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " (%+.2f%% from frame %d)", 100.0 * double(now - then) / double(then), frame);
    return buf;
}

}  // namespace

long residentKiB() {
#ifdef __GLIBC__
    // Freed memory the allocator still holds (a decoded texture, a swapchain of another size)
    // goes back to the system first, so the figure is memory in use, not malloc's slack: a leak
    // still shows, a fragmented heap does not pass for one.
    malloc_trim(0);
#endif
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
    return -1;
}

long heapInUseKiB() {
#ifdef __GLIBC__
    const struct mallinfo2 m = mallinfo2();
    const size_t bytes = m.uordblks + m.hblkhd;
    return bytes > 0 ? long(bytes / 1024) : -1;  // 0: another allocator (a sanitizer's) answers malloc
#else
    return -1;
#endif
}

Soak::Soak(const SoakOptions& options, int frames) : options_(options), frames_(frames), rng_(options.seed) {}

void Soak::loopStarts(bool paced) {
    paced_ = paced;
    memoryFrame_ = !paced && frames_ - kLateReference >= kLateCompared ? kLateReference : kWarmUpEnd;
    if (options_.frames == 0) return;
    times_ = std::make_unique<FrameTimes>(options_.log);
    say("soak: " + std::to_string(frames_) + " frames, seed " + std::to_string(options_.seed) +
        (paced_ ? ", paced (one event every " + std::to_string(kPacedGap) + " frames)" : ""));
    if (!options_.framesDir.empty()) std::filesystem::create_directories(options_.framesDir);
}

bool Soak::wantsCapture(int frame) const {
    if (options_.frames == 0 || options_.framesDir.empty()) return false;
    return frame == frames_ || (frame >= kWarmUpEnd && (frame - kWarmUpEnd) % kCaptureEvery == 0);
}

void Soak::captured(int frame, const tp3::State& s, const Capture& c) {
    const std::string base = options_.framesDir + "/" + std::to_string(frame);
    tp3::writePng(base + ".png", c.width, c.height, c.rgba);
    tp3::saveStateFile(base + ".json", s);
}

void Soak::loopEnded() {
    // --report-memory without --frames: the last reading is where the window closed.
    if (options_.reportMemory && rssAtEnd_ < 0 && endFrame_ > 0)
        say("memory: VmRSS after " + std::to_string(endFrame_) + " frames = " + kib(residentKiB()));
    if (options_.frames == 0) return;
    say("soak: " + std::to_string(endFrame_) + " frames presented, seed " +
        std::to_string(options_.seed) + ": " + std::to_string(keys_) + " keys, " +
        std::to_string(drags_) + " drags, " + std::to_string(wheels_) + " wheel steps, " +
        std::to_string(resizes_) + " resizes, " + std::to_string(reloads_) + " shader reloads");
    say("soak: " + times_->summary());
    times_.reset();  // the --soak-log file closed with the loop, not at the program's exit
}

void Soak::press(App& app, const std::string& token) {
    app.input.token(token);
    times_->input(token);
}

uint32_t Soak::draw(uint32_t n) { return uint32_t(rng_() % n); }

int Soak::between(int lo, int hi) { return lo + int(draw(uint32_t(hi - lo + 1))); }

void Soak::beforeFrame(App& app, tp3::State& s, int presented) {
    if (options_.frames == 0 || presented == lastFrame_) return;
    lastFrame_ = presented;
    // The window reloads in the background (key v); the soak's tour after each v is there to
    // compile the new pipelines' driver variants before the memory reference, so the frame after
    // the one that applied the v waits for the reload (that frame is checked against the
    // reload's own limit).
    if (presented + 1 == reloadFrame_) finishShaderReload(app, s);
    if (presented == memoryFrame_ - kStill) {
        reference_ = s;
        glfwGetWindowSize(app.window, &referenceWidth_, &referenceHeight_);
    }
    const bool finalStill = frames_ > memoryFrame_ && presented >= frames_ - kStill;
    if (presented == memoryFrame_ - kStill || (finalStill && presented == frames_ - kStill)) {
        // Hybrid: the variants the tour asked for are built on a worker; both readings wait for
        // them, so that each sees every variant made (this frame is slow, and not checked).
        finishShaderReload(app, s);  // a key v's pipelines, swapped in
        tp3::finishBuilding(app.ctx, app.renderer.modelPipelines);
        while (tp3::warmNextVariant(app.renderer)) {}  // and their first draws, done
        // Every pipeline kept: ready, and made but waiting for a first draw (ahead or asked).
        pipelines_ = tp3::pipelinesAlive(app.renderer.modelPipelines);
        times_->restartFrame();
    }
    if (presented == memoryFrame_ - kStill / 2 || (finalStill && presented == frames_ - kStill / 2)) {
        // Halfway through the still frames (the reference state's variants made and drawn):
        // only the frame's own variants, mesh and wireframe corners stay, so that both
        // readings hold the same; the others are destroyed before the reading, once no frame
        // in flight draws with them.
        tp3::finishBuilding(app.ctx, app.renderer.modelPipelines);
        while (tp3::warmNextVariant(app.renderer)) {}
        retiredForReading_ = tp3::retireAllButTheFrames(app.renderer);
        times_->restartFrame();
    }
    if (finalStill && presented == frames_ - kStill) {
        s = reference_;
        glfwSetWindowSize(app.window, referenceWidth_, referenceHeight_);
        times_->input("state-of-frame-" + std::to_string(memoryFrame_ - kStill) + " resize " +
                      std::to_string(referenceWidth_) + "x" + std::to_string(referenceHeight_));
    }
    if (!options_.fixTextures.empty() && presented == kFixTexturesFrame) {
#if defined(_WIN32)
        _putenv_s("TP3_TEXTURE_DIR", options_.fixTextures.c_str());
#else
        setenv("TP3_TEXTURE_DIR", options_.fixTextures.c_str(), 1);
#endif
        say("soak: usable textures from " + options_.fixTextures + " (TP3_TEXTURE_DIR)");
    }
    if (finalStill || (presented >= memoryFrame_ - kStill && presented < memoryFrame_)) return;
    if (presented == kReloads[0] || presented == kReloads[1] ||
        (presented > kWarmUpEnd && presented % kReloadEvery == 0)) {
        press(app, "v");
        reloadFrame_ = presented + 2;  // frame presented + 1 applies the v, the next one waits
        ++reloads_;
        tourStart_ = presented;  // new pipelines: the driver's variants are compiled again
        return;
    }
    const int step = presented - tourStart_ - 1;
    if (tourStart_ >= 0 && step < kTourFrames) {
        for (const char* key : step < kDrawStates ? turnDials(kDrawStateDials, step)
                                                  : turnDials(kMeshDials, step - kDrawStates)) {
            press(app, key);
            ++keys_;
        }
        return;
    }
    const int pacedStep = step - kTourFrames;
    if (paced_ && tourStart_ == kReloads[1] && pacedStep >= 0 && pacedStep < kPacedTourFrames) {
        for (const char* key : pacedTourKeys(pacedStep)) {
            press(app, key);
            ++keys_;
        }
        return;
    }
    if (paced_ && presented % kPacedGap != 0) return;  // idle time between a person's inputs
    const uint32_t r = draw(100);
    if (r < 35) {
        const auto& keys = paced_ ? pacedSoakKeys() : soakKeys();
        const std::string& key = keys[draw(uint32_t(keys.size()))];
        if (key == "2" && (s.tessellation == 0 ? 32 : s.tessellation) >= kMaxSoakTessellation) return;  // 0 counts as 32
        press(app, key);
        ++keys_;
    } else if (r < 47) {
        static const int buttons[] = {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_MIDDLE,
                                      GLFW_MOUSE_BUTTON_RIGHT};
        const int button = buttons[draw(3)];
        const int dx = between(-kMaxDrag, kMaxDrag), dy = between(-kMaxDrag, kMaxDrag);
        press(app, *dragToken(button, dx, dy));
        ++drags_;
    } else if (r < 53) {
        int steps = between(-kMaxWheel, kMaxWheel - 1);
        if (steps >= 0) ++steps;  // never 0: a wheel event always turns
        press(app, wheelToken(steps));
        ++wheels_;
    } else if (r < 56) {
        const int w = between(kMinWidth, kMaxWidth), h = between(kMinHeight, kMaxHeight);
        glfwSetWindowSize(app.window, w, h);
        times_->input("resize " + std::to_string(w) + "x" + std::to_string(h));
        ++resizes_;
    }
}

void Soak::afterFrame(App&, int presented, const tp3::State& s) {
    endFrame_ = presented;
    if (times_) {
        const FrameTimes::Check check = presented <= kWarmUpEnd      ? FrameTimes::Check::None
                                        : presented == reloadFrame_ ? FrameTimes::Check::Reload
                                                                    : FrameTimes::Check::Frame;
        if (const auto stall = times_->presented(presented, s, check)) {
            say(*stall);
            if (!options_.log.empty()) {
                std::string files;
                for (const auto& [frame, state] : times_->recentStates()) {
                    const std::string path = options_.log + "." + std::to_string(frame) + ".json";
                    tp3::saveStateFile(path, state);
                    files += " " + path;
                }
                say("soak: the last frames' states (tp3-dump --state FILE draws one):" + files);
            }
            throw std::runtime_error("soak: frame " + std::to_string(presented) + " stalled");
        }
    }
    if (!options_.reportMemory) return;
    if (presented == memoryFrame_) {
        rssAtReference_ = residentKiB();
        say("memory: VmRSS after " + std::to_string(presented) + " frames = " + kib(rssAtReference_) +
            " (the reference: " + std::to_string(pipelines_) + " model pipelines)");
        sayRetired();
    } else if (presented == kEarlyMemoryFrame) {
        say("memory: VmRSS after " + std::to_string(presented) + " frames = " + kib(residentKiB()) +
            " (in the second warm-up tour)");
    } else if (presented % kMemoryEvery == 0 && presented != frames_) {
        say("memory: VmRSS after " + std::to_string(presented) + " frames = " + kib(residentKiB()));
    }
    if (presented == memoryFrame_) {
        heapAtReference_ = heapInUseKiB();
        say("memory: heap in use after " + std::to_string(presented) + " frames = " + kib(heapAtReference_));
    }
    if (presented == frames_) {
        const long heap = heapInUseKiB();
        std::string line = "memory: heap in use after " + std::to_string(presented) + " frames = " + kib(heap);
        if (heapAtReference_ > 0 && heap > 0) line += percentFrom(heap, heapAtReference_, memoryFrame_);
        say(line);
    }
    if (presented == frames_) {
        rssAtEnd_ = residentKiB();
        std::string line =
            "memory: VmRSS after " + std::to_string(presented) + " frames = " + kib(rssAtEnd_);
        if (rssAtReference_ > 0 && rssAtEnd_ > 0) line += percentFrom(rssAtEnd_, rssAtReference_, memoryFrame_);
        if (frames_ > memoryFrame_) {
            line += "; " + std::to_string(pipelines_) + " model pipelines";
        }
        say(line);
        sayRetired();
    }
}

void Soak::sayRetired() const {
    if (retiredForReading_ > 0)
        say("memory: read with the frame's own variants and meshes, " + std::to_string(retiredForReading_) +
            " others retired 5 frames before");
}

}  // namespace tp3w
