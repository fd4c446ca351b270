// tp3's soak mode, a test aid: --soak N drives the window for N frames with a seeded random
// sequence of inputs (every key of the controls table except those that quit, the three drags,
// wheel steps, and window resizes; v, which recompiles the shaders, on fixed frames: soak.cpp);
// --report-memory prints the resident memory (VmRSS) after 500 frames, at the reference (frame
// 1000, or 2000 in a soak of 8000 frames or more unpaced) and after the last one, and the heap
// in use at the reference and the last;
// every frame is timed and a stall fails the run (bench/window/frame_times.h), --soak-log FILE
// writes the time and inputs of every frame.
//
// The inputs go the way real ones do: the tokens into the window's InputQueue (drained through
// the controls table by the main loop, exactly as the GLFW callbacks' tokens), the resizes
// through glfwSetWindowSize (so the X server's ConfigureNotify, GLFW's framebuffer callback and
// the presenter's swapchain recreation all run). From frame 2 (and after each v) comes a
// warm-up tour of every combination of the keys that change the effect set (texture,
// black-texel mode, illumination, wireframe, Blinn, spot style, normals), then of model and
// texture (so the caches of the renderer and of the driver are full, and in hybrid mode every
// reachable variant built, by frame 1000, the end of the warm-up); after that, each frame draws
// one event at random.
// The sequence depends only on the seed and the frame number, so a run is reproducible.
//
// Paced (--max-fps N > 0: as a person's session runs, with idle time between the frames), the
// random part presses one event every kPacedGap frames rather than every frame, so that the
// idle-time machinery (anticipation, off-screen first draws, eviction) runs between them, and
// also the keys an unpaced soak leaves out: the lens (l) and the tessellation (1, 2; 2 only
// below 64 segments). --soak-fix-textures DIR swaps usable textures in at frame 600 (the run
// starts with unusable files in TP3_TEXTURE_DIR: key t refuses until then). --soak-frames DIR
// writes the frames presented at 1000, every 250th after it and the last (DIR/N.png, as
// presented, and DIR/N.json, its state) for a comparison with tp3-dump's (soak_check.cmake).
#pragma once
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include "bench/window/frame_times.h"
#include "bench/window/soak_options.h"
#include "scene/state.h"
#include "window/frame_observer.h"

namespace tp3w {

// The resident set size of this process, in kB, from /proc/self/status (-1 if unreadable),
// after malloc_trim (glibc) has handed the allocator's free pages back.
long residentKiB();
// The bytes malloc has handed out and not had back, in kB (glibc's mallinfo2; -1 elsewhere,
// and under a sanitizer, whose allocator glibc's mallinfo2 does not see):
// what a leak grows, whatever the heap's fragmentation (which moves the resident set by a few
// per cent from one run of the same seed to the next: pages of freed blocks that still hold
// a live one stay resident).
long heapInUseKiB();

// The window's loop drives it as its observer (window/frame_observer.h). With neither --soak
// nor --report-memory every hook does nothing.
class Soak final : public FrameObserver {
public:
    // frames: the run's --frames (the last frame, where the final memory is read).
    Soak(const SoakOptions& options, int frames);
    Soak(const Soak&) = delete;
    Soak& operator=(const Soak&) = delete;

    // paced: the window waits for its frames' due times (the paced soak's own inputs).
    void loopStarts(bool paced) override;
    // Before the window's input is drained, once per loop turn with the frames presented so
    // far: queues this frame's inputs and may resize the window (once per frame number, so a
    // frame that is skipped and retried does not get a second helping). Before the two memory
    // readings it holds still: it keeps the state (and window size) of 10 frames before the
    // reference and, 10 frames
    // before the end, puts them back (s), so that both readings see the same scene; at both it
    // waits for the pipelines being built (hybrid), counts them, and 5 frames later retires the
    // variants but the frame's own, so that both readings hold the same pipelines.
    void beforeFrame(App& app, tp3::State& s, int presented) override;
    // After each presented frame (s: the state it drew): times it, and reads the memory at
    // frame 500, the reference and the last frame. Throws std::runtime_error on a stall, having printed
    // the report and, with --soak-log FILE, written the last frames' states to FILE.<frame>.json.
    void afterFrame(App& app, int presented, const tp3::State& s) override;
    // Whether frame (1 for the first presented) is to be captured for --soak-frames, and the
    // capture of it with the state it drew.
    bool wantsCapture(int frame) const override;
    void captured(int frame, const tp3::State& s, const Capture& c) override;
    // Prints the summary, however the loop ended.
    void loopEnded() override;

private:
    void press(App& app, const std::string& token);
    uint32_t draw(uint32_t n);  // uniform in [0, n), platform independent
    int between(int lo, int hi);

    SoakOptions options_;
    int frames_;
    bool paced_ = false;
    int memoryFrame_ = 0;  // the memory reference: kWarmUpEnd, or kLateReference in a long unpaced soak (soak.cpp)
    std::mt19937_64 rng_;
    int lastFrame_ = -1;
    int tourStart_ = -1;  // the frame of the last v, which starts a tour
    tp3::State reference_;  // the state of frame memoryFrame_ - kStill
    int referenceWidth_ = 0, referenceHeight_ = 0;  // and the window's size then
    long rssAtReference_ = -1, rssAtEnd_ = -1;
    long heapAtReference_ = -1;
    int endFrame_ = 0;
    int keys_ = 0, drags_ = 0, wheels_ = 0, resizes_ = 0, reloads_ = 0;
    std::unique_ptr<FrameTimes> times_;  // with --soak only
    size_t pipelines_ = 0;  // model pipelines at the last memory reading's wait
    int retiredForReading_ = 0;  // the variants retired before the last reading
    void sayRetired() const;
    int reloadFrame_ = -1;  // the frame whose time holds the last v's reload
};

}  // namespace tp3w
