#include "window/main_loop.h"
#include <cstdio>
#include <string>
#include <vector>
#include <GLFW/glfw3.h>
#include "controls/controls.h"
#include "io/image_io.h"
#include "io/texture_io.h"
#include "render/anticipation.h"
#include "render/first_draws.h"
#include "render/scene_resources.h"
#include "window/frame_log.h"
#include "window/frame_observer.h"
#include "window/pacing.h"
#include "window/title.h"

namespace tp3w {
namespace {

constexpr double kTitleInterval = 0.25;  // seconds: the title changes a few times a second

void say(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

// Builds and first-draws off-screen what the frames after the first may use (render/first_draws.h).
void warmUpAfterFirstFrame(App& app, const tp3::State& shown) {
    const double start = glfwGetTime();
    tp3::State like = shown;  // at the framebuffer's size: the transparency lists are made for it
    if (app.input.framebufferWidth > 0 && app.input.framebufferHeight > 0) {
        like.width = app.input.framebufferWidth;
        like.height = app.input.framebufferHeight;
    }
    const tp3::WarmUpReport w = tp3::warmUp(app.renderer, like);
    char line[160];
    std::snprintf(line, sizeof line,
                  "warm-up (after the first frame): %d pipelines made, %d off-screen first draws, in %.0f ms",
                  w.pipelines, w.frames, (glfwGetTime() - start) * 1000.0);
    say(line);
}

// Applies one token; returns false if it asks to quit. A texture the new state shows is
// uploaded before the state is taken, so a file that cannot be used refuses the key that asked
// for it (this throws TextureError and the state stays) rather than a later frame.
bool apply(App& app, const Options& o, tp3::State& s, const std::string& token, FrameLog& log,
           bool background) {
    const tp3::InputResult r = tp3::applyInput(s, token);
    if (r.state.varsUnif.texnumero != s.varsUnif.texnumero)
        tp3::prepareTexture(app.renderer, r.state.varsUnif.texnumero);
    s = r.state;
    log.input(token);
    say(r.message);
    if (r.reloadShaders) {
        if (background) startShaderReload(app, o.shaderDir, s);  // the frames go on meanwhile
        else reloadShaders(app, o.shaderDir);                 // --keys: before the first frame
    }
    return !r.quit;
}

// Interactive input: a key that fails (unknown, not available yet, a drag out of range) says
// why and leaves the state as it was.
bool drainInput(App& app, const Options& o, tp3::State& s, FrameLog& log) {
    std::vector<InputEvent> events;
    events.swap(app.input.events);  // leaves the queue empty for the next events
    for (const InputEvent& event : events) {
        if (event.note) {
            say(event.text);
            continue;
        }
        if (event.dragButton >= 0) {  // a drag changes no texture, shader or quit
            const DragResult r = applyDrag(s, event);
            s = r.state;
            for (const std::string& token : r.applied) log.input(token);
            for (const std::string& line : r.lines) say(line);
            continue;
        }
        try {
            if (!apply(app, o, s, event.text, log, true)) return false;
        } catch (const tp3::InputError& e) {
            say(e.what());
        } catch (const tp3::TextureError& e) {
            say(std::string(e.what()) + "; the texture stays as it was");
        }
    }
    return true;
}

// Test aid: resizes the window and waits (boundedly) until the window system has applied it,
// so the frames after it are drawn at the new size.
void resizeWindow(App& app, int width, int height) {
    glfwSetWindowSize(app.window, width, height);
    const double deadline = glfwGetTime() + 3.0;
    int w = 0, h = 0;
    while (glfwGetTime() < deadline) {
        glfwWaitEventsTimeout(0.05);
        glfwGetWindowSize(app.window, &w, &h);
        if (w == width && h == height) return;
    }
    say("the window system did not resize the window to " + std::to_string(width) + "x" +
        std::to_string(height));
}

void saveScreenshot(const Options& o, const Capture& c) {
    tp3::writePng(o.screenshot, c.width, c.height, c.rgba);
    say("wrote " + o.screenshot + " (" + std::to_string(c.width) + "x" + std::to_string(c.height) +
        ", " + std::to_string(o.frames) + " frame" + (o.frames > 1 ? "s" : "") + ")");
}

}  // namespace

void runWindow(App& app, const Options& o, tp3::State s, FrameObserver* observer) {
    FrameLog log(o.frameLog, app.opened);
    tp3::prepareTexture(app.renderer, s.varsUnif.texnumero);
    for (const std::string& token : tp3::splitInputs(o.keys))
        if (!apply(app, o, s, token, log, false)) return;
    int presented = 0, titleFrames = 0;
    double titleStart = glfwGetTime();
    setTitle(app, windowTitle(s, 0.0));
    bool resized = false, minimised = false;
    const int refreshRate = monitorRefreshRate();
    const double interval = frameInterval(o.maxFps, o.frames, refreshRate);
    FrameObserver none;
    FrameObserver& watch = observer ? *observer : none;
    watch.loopStarts(interval > 0.0);
    struct Ended {  // loopEnded, however the loop ends from here on
        FrameObserver& watch;
        ~Ended() { watch.loopEnded(); }
    } ended{watch};
    say(describePacing(o.maxFps, o.frames, refreshRate));
    double due = glfwGetTime();
    double lastInput = due;
    // The lens's console line, once its numbers are those of a frame drawn after the last input
    // (a slot's numbers are read when the slot is recorded again, kFramesInFlight frames on).
    const int lensDelay = int(kFramesInFlight) + 1;
    int lensLineIn = s.lens != tp3::LensFrame ? lensDelay : -1;
    while (!glfwWindowShouldClose(app.window) && (o.frames == 0 || presented < o.frames)) {
        // Idle time before the frame is due: the off-screen first draws of the variants the
        // workers have made and of a reload's pipelines (key v), so no frame pays one (llvmpipe
        // compiles at the first draw); a built reload is swapped in here too. One step between
        // any two frames (frames slower than the pacing leave no idle time, and the variants
        // must still come, window/pacing.h firstDrawNow), more while time is left before the
        // next is due. Paced, the variants one key away are made too (render/anticipation.h).
        auto idleStep = [&] {
            if (stepShaderReload(app, s)) return true;
            const double now = glfwGetTime(), left = due - now;
            const bool still = sceneStill(s, now - lastInput);
            if (firstDrawNow(tp3::nextVariantDrawSeconds(app.renderer), left, interval, still,
                             tp3::longestWaitSeconds(app.renderer.modelPipelines)) &&
                tp3::warmNextVariant(app.renderer))
                return true;
            if (interval <= 0.0 || presented == 0) return false;
            if (tp3::anticipateStep(app.renderer, s, left, still)) return true;
            // The lens's pipelines and first draw (a few hundred ms), before key l asks for
            // them: only where nothing on screen moves.
            return still && s.lens == tp3::LensFrame && tp3::warmLens(app.renderer, s);
        };
        if (idleStep())
            while (interval > 0.0 && glfwGetTime() < due && idleStep()) {}
        waitUntil(due);  // handles the events meanwhile; the callbacks queue them
        const FrameLog::Clock::time_point drawStart = FrameLog::Clock::now();
        watch.beforeFrame(app, s, presented);
        const bool hadInput = !app.input.events.empty();
        if (hadInput) lastInput = glfwGetTime();
        const int lensBefore = s.lens;
        if (!drainInput(app, o, s, log)) return;
        if (s.lens == tp3::LensFrame) lensLineIn = -1;
        else if (hadInput || lensBefore == tp3::LensFrame) lensLineIn = lensDelay;
        if (o.resizeAt && !resized && presented == o.resizeAt->frame) {
            resizeWindow(app, o.resizeAt->width, o.resizeAt->height);
            resized = true;
        }
        if (app.input.framebufferResized) {
            app.presenter->framebufferResized();
            app.input.framebufferResized = false;
        }
        if (app.input.iconified != minimised) {
            minimised = app.input.iconified;
            say(std::string(minimised ? "minimised" : "restored") + " after " + std::to_string(presented) +
                " frames" + (minimised ? ": nothing is drawn until the window comes back" : ""));
        }
        const int fw = app.input.framebufferWidth, fh = app.input.framebufferHeight;  // pixels
        if (minimised || fw == 0 || fh == 0) {
            glfwWaitEvents();  // sleep until the window comes back
            due = glfwGetTime();
            continue;
        }
        // As tp3-dump --frames: the first frame shows the state as given, each later one a step on.
        tp3::State next = presented > 0 ? tp3::advanceAnimation(s) : s;
        next.width = fw;  // the frame's size is the framebuffer's, in pixels
        next.height = fh;
        const bool screenshot = !o.screenshot.empty() && presented + 1 == o.frames;
        const bool capture = screenshot || watch.wantsCapture(presented + 1);
        Capture shot;
        const FrameResult result =
            app.presenter->drawFrame(app.renderer, next, {uint32_t(fw), uint32_t(fh)}, capture ? &shot : nullptr);
        if (result == FrameResult::Retry) continue;
        if (result == FrameResult::NotReady) {
            glfwWaitEventsTimeout(0.05);  // no surface to draw on yet: wait a little, not spin
            continue;
        }
        s = next;
        ++presented;
        log.presented(presented, drawStart);
        ++titleFrames;
        watch.afterFrame(app, presented, s);
        if (screenshot) saveScreenshot(o, shot);
        // The first frame shows before the warm-up (the über pipelines of every other pass and
        // their first draws: about 0.6 s on lavapipe), which then runs at once, before the
        // second frame; a run of one frame never pays it.
        if (presented == 1 && (o.frames == 0 || presented < o.frames)) warmUpAfterFirstFrame(app, s);
        if (capture && watch.wantsCapture(presented)) watch.captured(presented, s, shot);
        if (lensLineIn > 0 && --lensLineIn == 0 && app.renderer.lastLensStats)
            say(lensLine(s, *app.renderer.lastLensStats));
        const double now = glfwGetTime();
        due = nextDue(due, now, interval);
        if (now - titleStart >= kTitleInterval) {
            setTitle(app, windowTitle(s, titleFrames / (now - titleStart), app.renderer.lastLensStats));
            titleStart = now;
            titleFrames = 0;
        }
    }
}

}  // namespace tp3w
