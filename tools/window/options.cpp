#include "window/options.h"
#include <cstdio>
#include <cstdlib>
#include <string>
#include <tuple>

namespace tp3w {

const char* const kUsage =
    "usage: tp3 [--size WxH] [--state FILE.json] [--keys \"i r LMB:30,-10 WHEEL:2 ...\"]\n"
    "           [--frames N] [--screenshot FILE.png] [--shaders DIR] [--validate]\n"
    "           [--shading uber|specialized|hybrid] [--no-pipeline-cache]\n"
    "           [--present auto|swapchain|shm] [--max-fps N] [--bench [--bench-frames A,B]\n"
    "           [--bench-repeat N] [--bench-size WxH]...] [--device INDEX|NAME] [--list-devices]\n"
    "           [--help]\n";

const char* const kHelp =
    "Opens the INF2705 TP3 scene in a window (Vulkan, GLFW). Every change prints one line.\n\n"
    "  --size WxH            window size (default 900x600, or the state file's)\n"
    "  --state FILE.json     start from this state (as written by tp3-dump --state-out)\n"
    "  --keys \"...\"          inputs applied in order before the first frame, as tp3-dump's\n"
    "  --frames N            render N frames, then exit (default: until the window closes)\n"
    "  --screenshot FILE.png save the last frame as presented (implies --frames 1 if not given)\n"
    "  --shaders DIR         GLSL sources that key v recompiles (default: the source tree's\n"
    "                        shaders/)\n"
    "  --validate            Khronos validation layer on; exit 3 if it reported anything\n"
    "                        (also TP3_VALIDATE=1)\n"
    "  --shading MODE        uber: one shader reads every switch from uniforms (statement 3.2);\n"
    "                        specialized: one pipeline per effect set, built when first needed;\n"
    "                        hybrid (default): specialized, drawing with the uber pipeline\n"
    "                        while a variant is built on a worker thread\n"
    "  --no-pipeline-cache   do not load or save the pipeline cache ($XDG_CACHE_HOME/tp3 or\n"
    "                        ~/.cache/tp3)\n"
    "  --present PATH        how frames reach the window: swapchain (Vulkan's), shm (drawn\n"
    "                        offscreen, shown through X shared memory: MIT-SHM), or auto\n"
    "                        (default): shm on a CPU device (lavapipe) on X11, else swapchain\n"
    "  --max-fps N           draw at most N frames a second; 0: as fast as possible (default:\n"
    "                        the monitor's refresh rate; unpaced with --frames)\n"
    "  --bench               time the window against the headless renderer on both present\n"
    "                        paths, four models, two sizes (an Xvfb of its own if there is no\n"
    "                        display); --bench-frames A,B: steady frame = (time of B frames -\n"
    "                        time of A) / (B - A), default 21,321; --bench-repeat N: medians of\n"
    "                        N runs, default 3; --bench-size WxH (repeatable): default 900x600\n"
    "                        and 1800x1200\n"
    "  --device INDEX|NAME   pick the Vulkan device (also TP3_DEVICE); see --list-devices\n"
    "  --list-devices        list the Vulkan devices and exit\n"
    "  --help                this text, then the key table\n\n"
    "Exit status: 0 done, 1 failure (no display, Vulkan error), 2 bad usage or input,\n"
    "3 validation messages.\n";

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

PresentPath parsePresentPath(const std::string& v) {
    if (v == "auto") return PresentPath::Auto;
    if (v == "swapchain") return PresentPath::Swapchain;
    if (v == "shm") return PresentPath::Shm;
    throw UsageError("--present: expected auto, swapchain or shm, got '" + v + "'");
}

}  // namespace

Options parseOptions(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(a + " needs a value");
            return argv[++i];
        };
        if (a == "--help" || a == "-h") o.help = true;
        else if (a == "--size") o.size = parseSize(value(), a);
        else if (a == "--state") o.stateIn = value();
        else if (a == "--keys") o.keys += " " + value();
        else if (a == "--frames") o.frames = parseCount(value(), a, 1);
        else if (a == "--screenshot") o.screenshot = value();
        else if (a == "--shaders") o.shaderDir = value();
        else if (a == "--validate") o.validate = true;
        else if (a == "--device") o.device = value();
        else if (a == "--shading") o.shading = tp3cli::parseShadingOption(value());
        else if (a == "--no-pipeline-cache") o.pipelineCache = false;
        else if (a == "--list-devices") o.listDevices = true;
        else if (a == "--resize-at") o.resizeAt = parseResizeAt(value());
        else if (a == "--present") o.present = parsePresentPath(value());
        else if (a == "--max-fps") o.maxFps = parseCount(value(), a, 0, 10000);
        else if (parseBenchOption(a, value, o.bench)) {}
        else if (parseSoakOption(a, value, o.soak, &o.frames)) {}
        else throw UsageError("unknown option '" + a + "'");
    }
    if (!o.screenshot.empty() && o.frames == 0) o.frames = 1;
    if (o.shaderDir.empty()) o.shaderDir = std::string(TP3_SOURCE_DIR) + "/shaders";
    return o;
}

}  // namespace tp3w
