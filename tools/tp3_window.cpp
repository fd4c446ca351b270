// tp3: the TP3 scene in a window. Same State, same controls table, same renderer as tp3-dump;
// only the target differs (a swapchain instead of memory).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>
#include <GLFW/glfw3.h>
#include "gpu/check.h"
#include "scene/controls.h"
#include "scene/image_io.h"
#include "scene/state_json.h"
#include "scene/texture_io.h"
#include "window/app.h"
#include "window/options.h"
#include "window/soak.h"
#include "window/title.h"

namespace {

using tp3w::App;
using tp3w::Options;

constexpr double kTitleInterval = 0.25;  // seconds: the title changes a few times a second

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

// Applies one token; returns false if it asks to quit. A texture the new state shows is
// uploaded before the state is taken (the renderer would load it mid-frame, where a TextureError
// could only end the program): if its file is unusable, this throws and the state stays.
bool apply(App& app, const Options& o, tp3::State& s, const std::string& token) {
    const tp3::InputResult r = tp3::applyInput(s, token);
    tp3::preloadTexture(app.renderer, r.state.varsUnif.texnumero);
    s = r.state;
    say(r.message);
    if (r.reloadShaders) tp3w::reloadShaders(app, o.shaderDir);
    return !r.quit;
}

// Interactive input: a key that fails (unknown, not available yet, a drag out of range) says
// why and leaves the state as it was.
bool drainInput(App& app, const Options& o, tp3::State& s) {
    tp3w::InputQueue& q = app.input;
    std::vector<tp3w::InputEvent> events;
    events.swap(q.events);  // leaves the queue empty for the next glfwPollEvents
    for (const tp3w::InputEvent& event : events) {
        if (event.note) {
            say(event.text);
            continue;
        }
        try {
            if (!apply(app, o, s, event.text)) return false;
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

void saveScreenshot(const Options& o, const tp3w::Capture& c) {
    tp3::writePng(o.screenshot, c.width, c.height, c.rgba);
    say("wrote " + o.screenshot + " (" + std::to_string(c.width) + "x" + std::to_string(c.height) +
        ", " + std::to_string(o.frames) + " frame" + (o.frames > 1 ? "s" : "") + ")");
}

void runWindow(App& app, const Options& o, tp3::State s) {
    tp3::preloadTexture(app.renderer, s.varsUnif.texnumero);
    for (const std::string& token : tp3::splitInputs(o.keys))
        if (!apply(app, o, s, token)) return;
    int presented = 0, titleFrames = 0;
    double titleStart = glfwGetTime();
    tp3w::setTitle(app, tp3w::windowTitle(s, 0.0));
    bool resized = false;
    tp3w::Soak soak(o.soak, o.frames);
    while (!glfwWindowShouldClose(app.window) && (o.frames == 0 || presented < o.frames)) {
        glfwPollEvents();
        soak.beforeFrame(app, s, presented);
        if (!drainInput(app, o, s)) return;
        if (o.resizeAt && !resized && presented == o.resizeAt->frame) {
            resizeWindow(app, o.resizeAt->width, o.resizeAt->height);
            resized = true;
        }
        if (app.input.framebufferResized) {
            app.presenter.stale = true;
            app.input.framebufferResized = false;
        }
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(app.window, &fw, &fh);  // pixels, not screen coordinates (HiDPI)
        if (fw == 0 || fh == 0) {
            glfwWaitEvents();  // minimised: sleep until the window comes back
            continue;
        }
        // As tp3-dump --frames: the first frame shows the state as given, each later one a step on.
        const tp3::State next = presented > 0 ? tp3::advanceAnimation(s) : s;
        const bool capture = !o.screenshot.empty() && presented + 1 == o.frames;
        tp3w::Capture shot;
        const tp3w::FrameResult result = tp3w::drawFrame(
            app.presenter, app.renderer, next, {uint32_t(fw), uint32_t(fh)}, capture ? &shot : nullptr);
        if (result == tp3w::FrameResult::Skipped) {
            // Recreated or not presentable yet; without a swapchain, wait a little, not spin.
            if (!app.presenter.swapchain.handle) glfwWaitEventsTimeout(0.05);
            continue;
        }
        s = next;
        ++presented;
        ++titleFrames;
        soak.afterFrame(presented);
        if (capture) saveScreenshot(o, shot);
        const double now = glfwGetTime();
        if (now - titleStart >= kTitleInterval) {
            tp3w::setTitle(app, tp3w::windowTitle(s, titleFrames / (now - titleStart)));
            titleStart = now;
            titleFrames = 0;
        }
    }
}

int run(const Options& o) {
    if (o.listDevices) {
        for (const std::string& line : tp3::describeDevices()) std::printf("%s\n", line.c_str());
        return 0;
    }
    tp3::State s;
    if (!o.stateIn.empty()) s = tp3::loadStateFile(o.stateIn);
    if (o.size) {
        s.width = o.size->first;
        s.height = o.size->second;
    }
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
        if (o.pipelineCache) ro.pipelineCachePath = tp3::defaultPipelineCachePath();
        tp3w::openApp(app, s.width, s.height, co, ro);
        log = app.ctx.log;
        say(std::string("device: ") + app.ctx.properties.deviceName);
        runWindow(app, o, s);
    }  // everything destroyed here: the layer reports leaks now, before the count is read
    return tp3::validationExitCode(*log, co.validate, "tp3");
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    const auto cli = tp3w::optionReader(o);
    return tp3cli::runReportingErrors("tp3", cli->usage(), [&] {
        if (!cli->parse(argc, argv)) return 0;
        tp3w::finishOptions(o);
        return run(o);
    });
}
