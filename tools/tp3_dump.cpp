// tp3-dump: renders a frame of the TP3 scene with no display and writes a PNG.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include "bench/dump_bench.h"
#include "cli_args.h"
#include "controls/controls.h"
#include "gpu/check.h"
#include "gpu/driver_quirks.h"
#include "gpu/heap_reuse.h"
#include "io/image_io.h"
#include "io/state_json.h"
#include "io/texture_io.h"
#include "render/first_draws.h"
#include "render/headless.h"
#include "scene/shapes.h"
#ifdef TP3_HAVE_TINYEXR
#include <tinyexr.h>
#endif

namespace {

using tp3cli::UsageError;

struct Options {
    std::string out = "tp3-dump.png";
    std::string exr;  // when set: a float frame written as OpenEXR, no PNG
    std::optional<std::pair<int, int>> size;
    std::string keys;
    std::string stateIn, stateOut;
    int frames = 1;
    bool framesGiven = false;
    bool validate = false;
    std::string device;
    tp3::Shading shading = tp3::Shading::Specialized;
    std::optional<bool> lambertByDerivatives;
    tp3::WireframeStyle wireframe = tp3::WireframeStyle::Auto;
    bool pipelineCache = true;
    bool listPipelines = false;
    bool bench = false;
    bool listDevices = false;
    int maxLayerNodes = 0;
    std::optional<int> lens;  // State::lens
    bool lensStats = false;
};

void declareOptions(tp3cli::OptionReader& cli, Options& o) {
    cli.text("--out", o.out, "FILE.png", "where to write the frame (default tp3-dump.png)");
    cli.size("--size", o.size, "frame size in pixels (default 900x600, or the state file's)");
    cli.value("--keys", "\"i r LMB:30,-10 WHEEL:2 ...\"",
              "inputs applied in order through the controls table; keys as in\n"
              "the window (i r s a z ... SPACE ESC LEFT), drags LMB:dx,dy\n"
              "MMB:dx,dy RMB:dx,dy and the wheel WHEEL:n",
              [&o](const std::string& v) { o.keys += " " + v; });
    cli.text("--state", o.stateIn, "FILE.json", "start from this state (as written by --state-out)");
    cli.text("--state-out", o.stateOut, "FILE.json", "write the resolved state, with its derived matrices");
    cli.value("--frames", "N", "render N frames with the animation advancing; write the last",
              [&o](const std::string& v) {
                  o.frames = tp3cli::parseCount(v, "--frames", 1);
                  o.framesGiven = true;
              });
    cli.flag("--validate", o.validate,
             "Khronos validation layer on; exit 3 if it reported anything\n(also TP3_VALIDATE=1)");
    cli.choice("--shading", o.shading, tp3cli::shadingChoices(),
               "specialized (default): one pipeline per effect set, built when\n"
               "first needed; uber: one shader reads every switch from uniforms\n"
               "(statement 3.2); hybrid: uber while the variant is being built");
    cli.choice("--lambert", o.lambertByDerivatives, tp3cli::lambertChoices(), tp3cli::kLambertHelp);
    cli.choice("--wireframe", o.wireframe, tp3cli::wireframeChoices(), tp3cli::kWireframeHelp);
    cli.flag("--no-pipeline-cache", o.pipelineCache,
             "do not load or save the pipeline cache ($XDG_CACHE_HOME/tp3 or\n~/.cache/tp3)", false);
    cli.flag("--list-pipelines", o.listPipelines, "print the model pipelines the run built");
    cli.flag("--bench", o.bench,
             "measure uber against specialized pipelines (first and steady\n"
             "frame per effect set, worst frame around a mode change, a new\n"
             "variant's first draw, what the guards and the transparency lists\n"
             "cost) and print Markdown tables; --frames sets the frames timed\n"
             "(default 30).\n"
             "MESA_SHADER_CACHE_DISABLE=true measures lavapipe cold");
    cli.text("--exr", o.exr, "FILE.exr",
             "render into a 32-bit float target instead and write it as\n"
             "OpenEXR (float RGBA, unclamped, NaN and Inf kept), no PNG");
    cli.choice("--lens", o.lens,
               {{"frame", std::optional<int>(tp3::LensFrame)},
                {"exact", std::optional<int>(tp3::LensExact)},
                {"error", std::optional<int>(tp3::LensError)}},
               "the accuracy lens (key l): exact writes the model's true shape\n"
               "lit per pixel (rendered on the GPU) instead of the frame, error\n"
               "the error map (the worst channel of frame - exact, diff.png's\n"
               "scale: blue 1/255, cyan 4, green 16, yellow 64, red 255); not\n"
               "for the teapot, which has no exact shape");
    cli.flag("--lens-stats", o.lensStats,
             "print one more line: the frame's RMSE and maximum error (1/255)\n"
             "against the exact surface over the covered pixels off the\n"
             "silhouette, and the GPU time of the frame and of the exact image");
    cli.text("--device", o.device, "INDEX|NAME", "pick the Vulkan device (also TP3_DEVICE); see --list-devices");
    cli.flag("--list-devices", o.listDevices, "list the Vulkan devices and exit");
    cli.count("--max-layer-nodes", o.maxLayerNodes, 1, 1L << 30,
              "at most N partly transparent fragments per band of rows (default:\n"
              "what one storage buffer holds): more bands, for testing them");
}

// Everything the frame depends on, resolved before any Vulkan object exists.
tp3::State resolveState(const Options& o) {
    tp3::State s;
    if (!o.stateIn.empty()) s = tp3::loadStateFile(o.stateIn);
    if (o.size) {
        s.width = o.size->first;
        s.height = o.size->second;
    }
    if (o.lambertByDerivatives) s.lambertByDerivatives = *o.lambertByDerivatives;
    for (const std::string& token : tp3::splitInputs(o.keys)) {
        tp3::InputResult r = tp3::applyInput(s, token);
        s = r.state;
        std::printf("%s\n", r.message.c_str());
        if (r.quit) break;
    }
    if (o.lens) s.lens = *o.lens;
    return s;
}

// An output the run could not write is a usage error, found before any rendering.
void checkWritable(const std::string& path, const char* option) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw UsageError(std::string(option) + ": '" + path + "' is a directory");
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::is_directory(parent, ec))
        throw UsageError(std::string(option) + ": the folder of '" + path + "' does not exist");
}

#ifdef TP3_HAVE_TINYEXR
constexpr bool kHaveExr = true;
// The float frame as a 32-bit float RGBA OpenEXR file (row 0 at the top, as in the frame).
void writeExr(const std::string& path, const tp3::FrameRGBA32F& frame) {
    const char* err = nullptr;
    const int saved =
        SaveEXR(frame.rgba.data(), frame.width, frame.height, 4, /*fp16=*/0, path.c_str(), &err);
    if (saved != TINYEXR_SUCCESS) {
        const std::string why = err ? err : "unknown error";
        if (err) FreeEXRErrorMessage(err);
        throw std::runtime_error("cannot write " + path + ": " + why);
    }
}
#else
constexpr bool kHaveExr = false;  // built without cmake/exr.cmake
void writeExr(const std::string&, const tp3::FrameRGBA32F&) {}
#endif

int run(const Options& o) {
    if (!o.exr.empty() && !kHaveExr)
        throw UsageError("--exr: this tp3-dump was built without OpenEXR support (cmake/exr.cmake, "
                         "libtinyexr-dev)");
    if (!o.exr.empty()) checkWritable(o.exr, "--exr");
    else checkWritable(o.out, "--out");
    if (!o.stateOut.empty()) checkWritable(o.stateOut, "--state-out");
    if (o.listDevices) {
        for (const std::string& line : tp3::describeDevices()) std::printf("%s\n", line.c_str());
        return 0;
    }
    tp3::ContextOptions co;
    co.validate = o.validate;
    co.device = o.device;
    co = tp3::contextOptionsFromEnvironment(co);
    if (o.bench) return tp3cli::runShadingBench(co, o.framesGiven ? o.frames : 30);
    tp3::State s = resolveState(o);
    const bool lensAsked = s.lens != tp3::LensFrame || o.lensStats;
    if (lensAsked && tp3::exactShapeOf(s.model) < 0)
        throw UsageError(std::string(o.lensStats ? "--lens-stats" : "--lens") + ": the " + tp3::modelName(s.model) +
                         " has no exact shape (tp3-bench's reference for it is a CPU fine mesh); the lens needs "
                         "the cube, torus, sphere, second cube, cylinder or cone");

    tp3::Headless h;
    tp3::RendererOptions ro;
    ro.shading = o.shading;
    ro.wireframe = o.wireframe;
    ro.maxLayerNodes = uint32_t(o.maxLayerNodes);
    ro.warmDraws = true;  // hybrid: a variant's first draw off-screen, between two frames
    if (o.pipelineCache) ro.pipelineCachePath = tp3::defaultPipelineCachePath();
    const bool exr = !o.exr.empty();
    tp3::createHeadless(h, co, exr ? VK_FORMAT_R32G32B32A32_SFLOAT : VK_FORMAT_R8G8B8A8_UNORM, ro);
    std::shared_ptr<tp3::ValidationLog> log = h.ctx.log;
    const auto start = std::chrono::steady_clock::now();
    tp3::FrameRGBA8 frame;
    tp3::FrameRGBA32F frameFloat;
    try {
        if (uint32_t(s.width) > h.ctx.properties.limits.maxImageDimension2D ||
            uint32_t(s.height) > h.ctx.properties.limits.maxImageDimension2D)
            throw UsageError("--size: the device allows at most " +
                             std::to_string(h.ctx.properties.limits.maxImageDimension2D) +
                             " pixels a side");
        for (int i = 0; i < o.frames; ++i) {
            if (i > 0) {
                tp3::warmNextVariant(h.renderer);  // hybrid: what a worker made since
                s = tp3::advanceAnimation(s);
            }
            if (exr) frameFloat = tp3::renderFrameFloat(h, s);
            else tp3::renderFrameInto(h, s, frame);
        }
    } catch (...) {
        tp3::destroyHeadless(h);
        throw;
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::optional<tp3::LensStats> lens;
    if (o.lensStats) {
        // The lens measures the surface alone (the frame it compares has no axes, no light
        // marker), twice, so that the figures are of a warm frame.
        tp3::State measured = s;
        if (measured.lens == tp3::LensFrame) measured.lens = tp3::LensError;
        try {
            for (int i = 0; i < 2; ++i) tp3::drawFrame(h, measured);
        } catch (...) {
            tp3::destroyHeadless(h);
            throw;
        }
        lens = tp3::lensStats(h.renderer, 0);
    }
    std::printf("device: %s\n%s\n", h.ctx.properties.deviceName, tp3::anisotropyChoice(h.ctx).c_str());
    if (o.listPipelines) {
        tp3::finishBuilding(h.ctx, h.renderer.modelPipelines);
        for (const std::string& line : tp3::builtPipelines(h.renderer)) std::printf("pipeline: %s\n", line.c_str());
    }
    tp3::destroyHeadless(h);

    const auto pngStart = std::chrono::steady_clock::now();
    if (exr) writeExr(o.exr, frameFloat);
    else tp3::writePng(o.out, frame.width, frame.height, frame.rgba);
    const double pngMs = std::chrono::duration<double, std::milli>(
                             std::chrono::steady_clock::now() - pngStart).count();
    if (!o.stateOut.empty()) tp3::saveStateFile(o.stateOut, s);
    const int width = exr ? frameFloat.width : frame.width;
    const int height = exr ? frameFloat.height : frame.height;
    std::printf("wrote %s (%dx%d, %d frame%s in %.1f ms, %s in %.1f ms)\n",
                (exr ? o.exr : o.out).c_str(), width, height, o.frames, o.frames > 1 ? "s" : "", ms,
                exr ? "EXR" : "PNG", pngMs);
    if (lens)
        std::printf("lens: RMSE %.2f, max %d (1/255) over %llu covered pixels; frame %.2f ms, exact %.2f ms\n", lens->rmse,
                    lens->maxError, static_cast<unsigned long long>(lens->pixels), lens->frameMs, lens->exactMs);
    return tp3::validationExitCode(*log, co.validate, "tp3-dump");
}

}  // namespace

int main(int argc, char** argv) {
    tp3::keepFreedMemoryForReuse();  // lavapipe frees and refaults megabytes a draw otherwise
    Options o;
    tp3cli::OptionReader cli(
        "tp3-dump", "Renders the INF2705 TP3 scene offscreen (no window, no display) and writes a PNG.",
        "Textures are read from TP3_TEXTURE_DIR when set, else from textures/ beside tp3-dump if it\n"
        "holds de.png (an installed tree), else from the source tree's textures/.\n"
        "Exit status: 0 done, 1 rendering failed, 2 bad usage or input (options, keys, state file,\n"
        "texture file), 3 validation messages.\n\nKeys and mouse:\n" +
            tp3::controlsHelp());
    declareOptions(cli, o);
    return tp3cli::runReportingErrors("tp3-dump", cli.usage(), [&] { return cli.parse(argc, argv) ? run(o) : 0; });
}
