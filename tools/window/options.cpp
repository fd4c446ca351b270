#include "window/options.h"
#include <string>
#include <tuple>
#include "controls/controls.h"
#include "io/program_files.h"

namespace tp3w {

namespace {

using tp3cli::parseCount;
using tp3cli::parseSize;

// FRAME:WxH, e.g. 2:640x480.
ResizeAt parseResizeAt(const std::string& v) {
    const std::size_t colon = v.find(':');
    if (colon == std::string::npos)
        throw UsageError("--resize-at: expected FRAME:WxH, e.g. 2:640x480, got '" + v + "'");
    ResizeAt r;
    r.frame = parseCount(v.substr(0, colon), "--resize-at", 0);
    std::tie(r.width, r.height) = parseSize(v.substr(colon + 1), "--resize-at");
    return r;
}

}  // namespace

std::unique_ptr<tp3cli::OptionReader> optionReader(Options& o, const MoreOptions& more) {
    auto cli = std::make_unique<tp3cli::OptionReader>(
        "tp3", "Opens the INF2705 TP3 scene in a window (Vulkan, GLFW). Every change prints one line.",
        "Exit status: 0 done, 1 failure (no display, Vulkan error), 2 bad usage or input,\n"
        "3 validation messages.\n\nKeys and mouse:\n" +
            tp3::controlsHelp());
    cli->size("--size", o.size, "window size (default 900x600, or the state file's)");
    cli->text("--state", o.stateIn, "FILE.json", "start from this state (as written by tp3-dump --state-out)");
    cli->value("--keys", "\"i r LMB:30,-10 WHEEL:2 ...\"", "inputs applied in order before the first frame, as tp3-dump's",
               [&o](const std::string& v) { o.keys += " " + v; });
    cli->count("--frames", o.frames, 1, 1000000, "render N frames, then exit (default: until the window closes)");
    cli->text("--screenshot", o.screenshot, "FILE.png",
              "save the last frame as presented (implies --frames 1 if not given)");
    cli->text("--frame-log", o.frameLog, "FILE",
              "write one line per presented frame to FILE, tab-separated: frame,\n"
              "present_ms (since the window opened), frame_ms (drawing it),\n"
              "inputs (the tokens it applied, as --keys takes them)");
    cli->text("--shaders", o.shaderDir, "DIR",
              "GLSL sources that key v recompiles (default: shaders/ beside tp3\nif it holds them, else the source tree's shaders/)");
    cli->flag("--validate", o.validate,
              "Khronos validation layer on; exit 3 if it reported anything\n(also TP3_VALIDATE=1)");
    cli->choice("--shading", o.shading, tp3cli::shadingChoices(),
                "uber: one shader reads every switch from uniforms (statement 3.2);\n"
                "specialized: one pipeline per effect set, built when first needed;\n"
                "hybrid (default): specialized, drawing with the uber pipeline\n"
                "while a variant is built on a worker thread and, on a CPU device,\n"
                "first drawn off-screen in the idle time between frames");
    cli->choice("--lambert", o.lambertByDerivatives, tp3cli::lambertChoices(), tp3cli::kLambertHelp);
    cli->choice("--wireframe", o.wireframe, tp3cli::wireframeChoices(), tp3cli::kWireframeHelp);
    cli->flag("--no-pipeline-cache", o.pipelineCache,
              "do not load or save the pipeline cache ($XDG_CACHE_HOME/tp3 or\n"
              "~/.cache/tp3)", false);
    cli->choice("--present", o.present,
                {{"auto", PresentPath::Auto}, {"swapchain", PresentPath::Swapchain}, {"shm", PresentPath::Shm}},
                "how frames reach the window: swapchain (Vulkan's), shm (drawn\n"
                "offscreen, shown through X shared memory: MIT-SHM), or auto\n"
                "(default): shm on a CPU device (lavapipe) on X11, else swapchain");
    cli->value("--max-fps", "N",
               "draw at most N frames a second; 0: as fast as possible (default:\n"
               "the monitor's refresh rate; unpaced with --frames)",
               [&o](const std::string& v) { o.maxFps = parseCount(v, "--max-fps", 0, 10000); });
    if (more.afterPacing) more.afterPacing(*cli);
    cli->text("--device", o.device, "INDEX|NAME", "pick the Vulkan device (also TP3_DEVICE); see --list-devices");
    cli->flag("--list-devices", o.listDevices, "list the Vulkan devices and exit");
    cli->section("Test aids", false);
    if (more.testAids) more.testAids(*cli);
    cli->hidden();
    if (more.hidden) more.hidden(*cli);
    cli->value("--resize-at", "FRAME:WxH", "", [&o](const std::string& v) { o.resizeAt = parseResizeAt(v); });
    cli->value("--max-variants", "N", "", [&o](const std::string& v) { o.maxVariants = parseCount(v, "--max-variants", 0, 100000); });
    return cli;
}

void finishOptions(Options& o) {
    if (!o.screenshot.empty() && o.frames == 0) o.frames = 1;
    // Key v's GLSL: shaders/ beside the program if its sources are there too (an installed tree).
    if (o.shaderDir.empty())
        o.shaderDir = tp3::filesDirectory({nullptr, "shaders", "lighting.glsl", TP3_SOURCE_DIR "/shaders"});
}

}  // namespace tp3w
