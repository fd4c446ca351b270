#include "bench/dump_bench.h"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>
#include "controls/controls.h"
#include "render/first_draws.h"
#include "render/headless.h"

namespace tp3cli {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

tp3::State withKeys(const char* keys) { return tp3::withKeys(tp3::State{}, keys); }

struct Scene {
    const char* name;
    const char* keys;
};
const Scene kScenes[] = {
    {"Phong (default)", ""},
    {"Gouraud", "i i"},
    {"Lambert (geometry shader)", "i"},
    {"Phong + Blinn + Direct3D", "r s"},
    {"dice texture", "t"},
    {"checkerboard, transparent", "t t o o"},
    {"normals as colour", "n"},
};

struct Timing {
    double first = 0, steady = 0;
};

// A fresh device each time, so the first frame pays for its pipeline like a new run does
// (Mesa's on-disk shader cache may still hold the compiled shaders: see --help).
Timing time(const tp3::ContextOptions& o, const tp3::RendererOptions& ro, const tp3::State& s, int frames) {
    tp3::Headless h;
    tp3::createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    tp3::renderFrame(h, withKeys("x"));  // device, target and overlays warmed on another frame
    Timing t;
    auto start = Clock::now();
    tp3::renderFrame(h, s);
    t.first = msSince(start);
    std::vector<double> steady;
    for (int i = 0; i < frames; ++i) {
        start = Clock::now();
        tp3::renderFrame(h, s);
        steady.push_back(msSince(start));
    }
    t.steady = median(steady);
    tp3::destroyHeadless(h);
    return t;
}

// Frames drawn back to back; key i pressed before frame 10 (a variant not built yet).
struct ModeChange {
    double medianBefore = 0, worstAfter = 0;
    int firstVariantFrame = -1;  // the first frame from the key on that drew no über fallback
    int warmDraws = 0;           // off-screen first draws between the frames
    double worstWarmDraw = 0;    // the longest of them (idle time in the paced window)
};

ModeChange modeChange(const tp3::ContextOptions& o, tp3::Shading shading, bool warm) {
    tp3::Headless h;
    tp3::RendererOptions ro;
    ro.shading = shading;
    ro.warmDraws = warm;
    tp3::createHeadless(h, o, VK_FORMAT_R8G8B8A8_UNORM, ro);
    tp3::State s;
    std::vector<double> before, after;
    ModeChange m;
    for (int i = 0; i < 40; ++i) {
        const auto idle = Clock::now();
        if (tp3::warmNextVariant(h.renderer)) m.worstWarmDraw = std::max(m.worstWarmDraw, msSince(idle));
        if (i == 10) s = tp3::applyInput(tp3::applyInput(s, "i").state, "i").state;  // Gouraud
        const int fallbacks = h.renderer.modelPipelines.fallbackDraws;
        const auto start = Clock::now();
        tp3::renderFrame(h, s);
        (i < 10 ? before : after).push_back(msSince(start));
        if (i >= 10 && m.firstVariantFrame < 0 && shading != tp3::Shading::Uber &&
            h.renderer.modelPipelines.fallbackDraws == fallbacks)
            m.firstVariantFrame = i;
    }
    tp3::finishBuilding(h.ctx, h.renderer.modelPipelines);
    m.warmDraws = h.renderer.warmFrames;
    tp3::destroyHeadless(h);
    m.medianBefore = median(before);
    m.worstAfter = *std::max_element(after.begin(), after.end());
    return m;
}

// What any switch to a new variant costs on a driver that compiles at the first draw: on one
// device, variants new to it (their shaders in Mesa's cache by now, from the tables above) made
// on this thread, then drawn twice.
void firstDrawTable(const tp3::ContextOptions& o) {
    tp3::Headless h;
    tp3::createHeadless(h, o);
    for (int i = 0; i < 5; ++i) tp3::renderFrame(h, tp3::State{});
    std::printf("\nA variant's first draw on a device that has drawn others (Mesa's cache warm):\n\n");
    std::printf("| effect set | pipelines created | first frame | steady frame | first draw costs |\n");
    std::printf("|---|---:|---:|---:|---:|\n");
    for (const Scene& row : {Scene{"Gouraud", "i i"}, Scene{"normals as colour", "n"},
                             Scene{"Phong + Blinn + Direct3D", "r s"}, Scene{"Lambert (geometry shader)", "i"}}) {
        const tp3::State s = withKeys(row.keys);
        auto start = Clock::now();
        tp3::prepareFrame(h.renderer, s);  // vkCreateGraphicsPipelines
        const double create = msSince(start);
        start = Clock::now();
        tp3::renderFrame(h, s);  // llvmpipe compiles here
        const double first = msSince(start);
        start = Clock::now();
        tp3::renderFrame(h, s);
        const double steady = msSince(start);
        std::printf("| %s | %.2f ms | %.2f ms | %.2f ms | %.2f ms |\n", row.name, create, first, steady, first - steady);
        std::fflush(stdout);
    }
    tp3::destroyHeadless(h);
}

// What numerical safety costs: the specialized frame as drawn, with the guards of
// shaders/lighting.glsl compiled out (a variant for this table only), and with the hidden back
// faces drawn.
void safetyTable(const tp3::ContextOptions& o, int frames) {
    const Scene rows[] = {{"cube, Phong", ""},      {"sphere, Phong", "m m"},    {"sphere, Gouraud", "m m i i"},
                        {"torus, Phong", "m"},    {"teapot, Phong", "m m m"},  {"sphere, Lambert", "m m i"}};
    std::printf("\nWhat the numerical guards and the back-face culling cost (specialized, steady frame):\n\n");
    std::printf("| scene | as drawn | guards compiled out | guards cost | back faces drawn |\n");
    std::printf("|---|---:|---:|---:|---:|\n");
    for (const Scene& row : rows) {
        const tp3::State s = withKeys(row.keys);
        tp3::RendererOptions unguarded, unculled;
        unguarded.guards = false;
        unculled.cullHiddenBackFaces = false;
        const double drawn = time(o, {}, s, frames).steady, bare = time(o, unguarded, s, frames).steady;
        const double all = time(o, unculled, s, frames).steady;
        std::printf("| %s | %.2f ms | %.2f ms | %+.0f%% | %.2f ms |\n", row.name, drawn, bare,
                    100.0 * (drawn / bare - 1.0), all);
        std::fflush(stdout);
    }
}

// What exact transparency costs: the per-pixel lists (alpha-0 texels discarded, the partly
// transparent ones sorted per pixel) against the two blended passes they replace.
void transparencyTable(const tp3::ContextOptions& o, int frames) {
    const Scene rows[] = {{"cube, die", "t o o"},         {"cube, checkerboard", "t t o o"},
                        {"torus, checkerboard", "m t t o o"}, {"sphere, checkerboard", "m m t t o o"},
                        {"teapot, checkerboard", "m m m t t o o"}};
    std::printf("\nWhat exact transparency costs (black texels transparent, specialized, steady frame):\n\n");
    std::printf("| scene | two blended passes | per-pixel lists | lists cost |\n|---|---:|---:|---:|\n");
    for (const Scene& row : rows) {
        const tp3::State s = withKeys(row.keys);
        tp3::RendererOptions passes;
        passes.transparencyLists = false;
        const double two = time(o, passes, s, frames).steady, lists = time(o, {}, s, frames).steady;
        std::printf("| %s | %.2f ms | %.2f ms | %+.0f%% |\n", row.name, two, lists, 100.0 * (lists / two - 1.0));
        std::fflush(stdout);
    }
}

// What the filled wireframe saves: polygon-mode lines against filled triangles whose fragments
// off the edges are discarded (render/wireframe.h), at the window's default size and twice it.
void wireframeTable(const tp3::ContextOptions& o, int frames) {
    const Scene rows[] = {{"cube", "g"},
                          {"teapot", "m m m g"},
                          {"teapot, Lambert (geometry shader)", "m m m i g"},
                          {"teapot, die, perspective", "m m m t g p"},
                          {"teapot, checkerboard transparent, perspective", "m m m t t o o g p"}};
    std::printf("\nWhat the filled wireframe saves (specialized, steady frame):\n\n");
    std::printf("| scene | size | polygon-mode lines | filled edges | saved | geometry-stage lines |\n"
                "|---|---|---:|---:|---:|---:|\n");
    for (const Scene& row : rows)
        for (int scale : {1, 2}) {
            tp3::State s = withKeys(row.keys);
            s.width *= scale;
            s.height *= scale;
            tp3::RendererOptions lines, filled, geometry;
            lines.wireframe = tp3::WireframeStyle::PolygonLines;
            filled.wireframe = tp3::WireframeStyle::FilledEdges;
            geometry.wireframe = tp3::WireframeStyle::GeometryLines;
            const double l = time(o, lines, s, frames).steady, f = time(o, filled, s, frames).steady,
                         g = time(o, geometry, s, frames).steady;
            std::printf("| %s | %dx%d | %.2f ms | %.2f ms | %.0f%% | %.2f ms |\n", row.name, s.width, s.height, l,
                        f, 100.0 * (1.0 - f / l), g);
            std::fflush(stdout);
        }
}

}  // namespace

int runShadingBench(const tp3::ContextOptions& o, int frames) {
    tp3::Headless probe;
    tp3::createHeadless(probe, o);
    std::printf("device: %s; 900x600; median of %d frames (wall time of record + submit + wait)\n\n",
                probe.ctx.properties.deviceName, frames);
    tp3::destroyHeadless(probe);
    std::printf("| effect set | uber first frame | specialized first frame | uber frame | specialized frame |\n");
    std::printf("|---|---:|---:|---:|---:|\n");
    for (const Scene& scene : kScenes) {
        const tp3::State s = withKeys(scene.keys);
        const Timing u = time(o, {tp3::Shading::Uber}, s, frames);
        const Timing p = time(o, {tp3::Shading::Specialized}, s, frames);
        std::printf("| %s | %.1f ms | %.1f ms | %.2f ms | %.2f ms |\n", scene.name, u.first, p.first,
                    u.steady, p.steady);
        std::fflush(stdout);
    }
    std::printf("\nMode change (Phong -> Gouraud before frame 10 of 40, frames back to back):\n\n");
    std::printf("| shading | median frame before | worst frame from the key on | first variant frame | "
                "off-screen first draws (worst) |\n|---|---:|---:|---:|---:|\n");
    struct Mode {
        tp3::Shading shading;
        bool warm;
        const char* name;
    };
    // The off-screen first draw runs between two frames here, in the window's idle time there.
    for (const Mode& m : {Mode{tp3::Shading::Specialized, false, "specialized"},
                          Mode{tp3::Shading::Hybrid, false, "hybrid, variant first drawn on a frame"},
                          Mode{tp3::Shading::Hybrid, true, "hybrid, first draw off-screen (the default)"},
                          Mode{tp3::Shading::Uber, false, "uber"}}) {
        const ModeChange c = modeChange(o, m.shading, m.warm);
        const std::string variantFrame = c.firstVariantFrame < 0 ? "-" : std::to_string(c.firstVariantFrame);
        char warmDraws[48] = "-";
        if (m.warm) std::snprintf(warmDraws, sizeof warmDraws, "%d (%.1f ms)", c.warmDraws, c.worstWarmDraw);
        std::printf("| %s | %.2f ms | %.1f ms | %s | %s |\n", m.name, c.medianBefore, c.worstAfter,
                    variantFrame.c_str(), warmDraws);
        std::fflush(stdout);
    }
    firstDrawTable(o);
    safetyTable(o, frames);
    transparencyTable(o, frames);
    wireframeTable(o, frames);
    return 0;
}

}  // namespace tp3cli
