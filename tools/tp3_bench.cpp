// tp3-bench: accuracy against cost of the illumination models. Renders each case on the
// Vulkan device, times it (GPU timestamps and CPU wall time), and measures its error against
// the exact reference (engine/reference/exact.h); writes results.csv, results.md, the error
// maps of one scene, and the plots (tools/bench/accuracy/bench_plots.py).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include "bench/accuracy/counts.h"
#include "bench/accuracy/error.h"
#include "bench/accuracy/plan.h"
#include "bench/accuracy/progress.h"
#include "bench/accuracy/report.h"
#include "bench/accuracy/timing.h"
#include "cli_args.h"
#include "gpu/check.h"
#include "gpu/heap_reuse.h"
#include "io/image_io.h"
#include "reference/exact.h"
#include "render/headless.h"
#include "scene/shapes.h"

namespace {

using namespace tp3;
using namespace tp3::bench;

using tp3cli::UsageError;

struct Options {
    std::string out = "bench-out";
    PlanRequest plan;
    int frames = -1, warmup = -1;  // -1: the mode's default
    int mapsModel = Sphere;
    bool cpuReference = false;  // the CPU's exact image for every model, not the GPU's
    bool plots = true;
    bool validate = false;
    std::string device;
    std::string command;
};

// ---------------------------------------------------------------- options

std::vector<std::string> splitCommas(const std::string& v) {
    std::vector<std::string> parts;
    size_t start = 0;
    while (start <= v.size()) {
        const size_t comma = v.find(',', start);
        parts.push_back(v.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return parts;
}

int parseModel(const std::string& option, const std::string& v) {
    const int m = modelFromSlug(v);
    if (m < 0)
        throw UsageError(option + ": unknown model '" + v +
                         "' (cube torus sphere teapot second-cube cylinder cone)");
    return m;
}

void declareOptions(tp3cli::OptionReader& cli, Options& o) {
    cli.text("--out", o.out, "DIR", "results.csv, results.md, maps/ and the plots go there (default bench-out)");
    cli.flag("--quick", o.plan.quick,
             "a short run (about a minute): cube, torus, sphere, teapot at 8 and 32\n"
             "segments at 900x600, the sphere at 450x300 and 1800x1200; 10 timed frames");
    cli.value("--only", "MODEL[,MODEL...]", "models: cube torus sphere teapot second-cube cylinder cone",
              [&o](const std::string& v) {
                  for (const std::string& m : splitCommas(v)) o.plan.models.push_back(parseModel("--only", m));
              });
    cli.value("--tess", "N[,N...]",
              "segments (default ladder 8 16 32 64 128 256; the teapot gets N/4 per\n"
              "patch side, the cubes have one mesh)",
              [&o](const std::string& v) {
                  for (const std::string& n : splitCommas(v)) o.plan.segments.push_back(tp3cli::parseCount(n, "--tess", 1, 1024));
              });
    cli.value("--size", "WxH[,WxH...]",
              "frame sizes (default 900x600 for everything, plus 450x300 and\n"
              "1800x1200 for cube, torus, sphere, teapot with Phong specular and\n"
              "OpenGL spot)\n"
              "Any of --only, --tess, --size runs the full cross product of its lists.",
              [&o](const std::string& v) {
                  for (const std::string& s : splitCommas(v)) {
                      const auto [w, h] = tp3cli::parseSize(s, "--size");
                      o.plan.sizes.push_back({w, h});
                  }
              });
    cli.count("--frames", o.frames, 1, 100000,
              "timed frames per case (default 30, --quick 10); the lighting\n"
              "variants of one mesh take turns frame by frame");
    cli.count("--warmup", o.warmup, 0, 100000, "untimed frames before them (default 5, --quick 2)");
    cli.value("--maps", "MODEL", "the scene whose error maps are written (default sphere, at 900x600)",
              [&o](const std::string& v) { o.mapsModel = parseModel("--maps", v); });
    cli.choice("--lambert", o.plan.lambertByDerivatives, tp3cli::lambertChoices(),
               "measure Lambert one way only: geometry (geometry shader) or\n"
               "derivatives (dFdx/dFdy); default both, derivatives with the\n"
               "default specular and spot only");
    cli.flag("--cpu-reference", o.cpuReference,
             "the exact image of every model by the CPU's double-precision ray\n"
             "caster; by default the models with an exact shape take the GPU's\n"
             "(the accuracy lens, checked against the CPU's by\n"
             "tests/render/exact_lens_test.cpp) and only the teapot the CPU's");
    cli.flag("--no-plots", o.plots, "do not run tools/bench/accuracy/bench_plots.py", false);
    cli.flag("--validate", o.validate,
             "Khronos validation layer on; exit 3 if it reported anything\n(also TP3_VALIDATE=1)");
    cli.text("--device", o.device, "INDEX|NAME", "the Vulkan device (also TP3_DEVICE)");
}

// After parsing: the defaults that depend on --quick, and the command for the report.
void finishOptions(Options& o, int argc, char** argv) {
    for (int i = 0; i < argc; ++i) o.command += (i ? " " : "") + std::string(argv[i]);
    if (o.out.empty()) throw UsageError("--out: the folder name is empty");
    if (o.frames < 0) o.frames = o.plan.quick ? 10 : 30;
    if (o.warmup < 0) o.warmup = o.plan.quick ? 2 : 5;
}

// ---------------------------------------------------------------- the run

// What stays between cases: the device, and the reference of the current (size, model), which
// serves every tessellation and illumination model of it (the plan is sorted that way).
struct Runner {
    Options options;
    Headless headless;
    FrameTimer timer;
    Progress* progress = nullptr;
    std::tuple<Size, int> group{Size{}, -1};
    ExactGeometry geometry;
    std::vector<uint8_t> silhouette;
    std::map<std::pair<bool, bool>, Reference> references;  // by (blinn, direct)
    std::tuple<Size, int, int> meshKey{Size{}, -1, -1};
    uint64_t triangles = 0, fragments = 0;
};

// The GPU's exact image (the lens's, shaders/exact.frag) where the model has an exact shape:
// tests/render/exact_lens_test.cpp checks it within 1/255 of castExact's off the silhouette.
bool gpuReference(const Runner& r, int model) { return !r.options.cpuReference && hasExactShape(model); }

Reference renderReference(Runner& r, const State& s) {
    State e = s;
    e.lens = LensExact;
    e.background.a = 0.0f;  // alpha tells the surface (1) from the background (0)
    e.FrontMaterial.diffuse.a = 1.0f;
    const FrameRGBA8 f = renderFrame(r.headless, e);
    ExactGeometry g;
    g.width = f.width;
    g.height = f.height;
    Reference ref{f.width, f.height, std::vector<uint8_t>(size_t(f.width) * f.height * 3), {}, {}};
    g.covered.resize(size_t(f.width) * f.height);
    for (size_t i = 0; i < g.covered.size(); ++i) {
        g.covered[i] = f.rgba[i * 4 + 3] > 127 ? 1 : 0;
        for (int k = 0; k < 3; ++k) ref.rgb[i * 3 + size_t(k)] = f.rgba[i * 4 + size_t(k)];
    }
    ref.silhouette = exactSilhouette(g);
    ref.covered = std::move(g.covered);
    return ref;
}

void castGroup(Runner& r, const BenchCase& c, const State& s) {
    const auto group = std::make_tuple(c.size, c.model);
    if (group == r.group) return;
    r.references.clear();
    r.group = group;
    if (gpuReference(r, c.model)) return;
    if (!hasExactShape(c.model))
        r.progress->note("reference: " + std::string(modelSlug(c.model)) + " at " + std::to_string(c.size.width) +
                         "x" + std::to_string(c.size.height) + " through the oracle (" +
                         std::to_string(kTeapotReferenceTessellation) + " segments per patch side)...");
    r.geometry = castExact(s);
    r.silhouette = exactSilhouette(r.geometry);
}

const Reference& referenceFor(Runner& r, const BenchCase& c, const State& s) {
    castGroup(r, c, s);
    auto it = r.references.find({c.blinn, c.direct});
    if (it == r.references.end())
        it = r.references
                 .emplace(std::make_pair(c.blinn, c.direct),
                          gpuReference(r, c.model) ? renderReference(r, s) : makeReference(s, r.geometry, r.silhouette))
                 .first;
    return it->second;
}

// Triangles and fragments depend on the mesh and the frame size only.
void countWork(Runner& r, const BenchCase& c, const State& s) {
    const auto key = std::make_tuple(c.size, c.model, c.tessellation);
    if (key == r.meshKey) return;
    const Mesh mesh = makeModelMesh(c.model, c.tessellation);
    r.triangles = mesh.indices.size() / 3;
    r.fragments = countFragments(s, mesh);
    r.meshKey = key;
}

void writeGrey(const std::string& path, int width, int height, const std::vector<uint8_t>& grey) {
    std::vector<uint8_t> rgba(grey.size() * 4, 255);
    for (size_t i = 0; i < grey.size(); ++i) rgba[i * 4] = rgba[i * 4 + 1] = rgba[i * 4 + 2] = grey[i];
    writePng(path, width, height, rgba);
}

void writeReferenceImage(const std::string& path, const Reference& ref) {
    std::vector<uint8_t> rgba(ref.rgb.size() / 3 * 4, 255);
    for (size_t i = 0; i < ref.rgb.size() / 3; ++i)
        for (int k = 0; k < 3; ++k) rgba[i * 4 + size_t(k)] = ref.rgb[i * 3 + size_t(k)];
    writePng(path, ref.width, ref.height, rgba);
}

// The one scene of the error-map grid: its model at 900x600 with the default lights.
bool isMapScene(const Options& o, const BenchCase& c) {
    return c.model == o.mapsModel && c.size == Size{900, 600} && !c.blinn && !c.direct;
}

void writeMap(const Options& o, const BenchCase& c, const Reference& ref, const std::vector<uint8_t>& map) {
    const std::filesystem::path dir = std::filesystem::path(o.out) / "maps";
    std::filesystem::create_directories(dir);
    const std::string stem = std::string(modelSlug(c.model));
    writeReferenceImage((dir / (stem + "-exact.png")).string(), ref);
    const std::string name = stem + "-" + lightingName(c) + "-" + std::to_string(c.segments) + ".png";
    writeGrey((dir / name).string(), ref.width, ref.height, map);
}

// The plots read every map in maps/: those of an earlier run into the same folder would mix in.
void clearMaps(const std::string& out) {
    const std::filesystem::path dir = std::filesystem::path(out) / "maps";
    if (!std::filesystem::is_directory(dir)) return;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        if (entry.is_regular_file() && entry.path().extension() == ".png") std::filesystem::remove(entry.path());
}

// Everything but the timing: the work counts and the error of the frame read back (whose
// first render also creates the mesh and the pipeline, so the timed frames reuse them).
Measurement evaluate(Runner& r, const BenchCase& c) {
    const State s = benchState(c);
    const Reference& ref = referenceFor(r, c, s);
    countWork(r, c, s);
    Measurement m;
    m.c = c;
    m.triangles = r.triangles;
    m.fragments = r.fragments;
    const FrameRGBA8 frame = renderFrame(r.headless, s);
    std::vector<uint8_t> map;
    const bool mapped = isMapScene(r.options, c);
    m.error = measureError(frame, ref, s.background, mapped ? &map : nullptr);
    if (mapped) writeMap(r.options, c, ref, map);
    return m;
}

// The lighting variants of one mesh take turns frame by frame, so that a change of load on the
// shared machine slows them all alike and their ratios stay fair.
void timeGroup(Runner& r, std::vector<Measurement>& group) {
    std::vector<State> states;
    for (const Measurement& m : group) states.push_back(benchState(m.c));
    for (int i = 0; i < r.options.warmup; ++i)
        for (const State& s : states) timeFrame(r.timer, s);
    std::vector<std::vector<double>> gpu(group.size()), cpu(group.size());
    for (int i = 0; i < r.options.frames; ++i)
        for (size_t k = 0; k < states.size(); ++k) {
            const FrameTime t = timeFrame(r.timer, states[k]);
            gpu[k].push_back(t.gpuMs);
            cpu[k].push_back(t.cpuMs);
        }
    for (size_t k = 0; k < group.size(); ++k) {
        group[k].frames = r.options.frames;
        group[k].gpuMs = summarize(gpu[k]);
        group[k].cpuMs = summarize(cpu[k]);
    }
}

void checkSizes(const Context& ctx, const std::vector<BenchCase>& plan) {
    const uint32_t limit = ctx.properties.limits.maxImageDimension2D;
    for (const BenchCase& c : plan)
        if (uint32_t(c.size.width) > limit || uint32_t(c.size.height) > limit)
            throw UsageError("--size: the device allows at most " + std::to_string(limit) + " pixels a side");
}

std::string utcNow() {
    const std::time_t now = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    return buf;
}

std::string modeDescription(const Options& o) {
    const PlanRequest& p = o.plan;
    if (!p.models.empty() || !p.segments.empty() || !p.sizes.empty()) return "custom subset (full cross product of the lists given)";
    if (p.quick)
        return "--quick: cube, torus, sphere, teapot x 8 and 32 segments x all lighting models at 900×600; "
               "the sphere also at 450×300 and 1800×1200 (Phong specular, OpenGL spot)";
    return "default: every model x 8..256 segments x all lighting models at 900×600; cube, torus, sphere, "
           "teapot x segments x illumination also at 450×300 and 1800×1200 (Phong specular, OpenGL spot)";
}

// ---------------------------------------------------------------- plots

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
}

std::string pythonWithMatplotlib() {
    if (const char* p = std::getenv("TP3_PYTHON"); p && *p) return p;
    for (const char* candidate : {"/usr/bin/python3", "python3"})
        if (std::system((std::string(candidate) + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) == 0)
            return candidate;
    return "";
}

void runPlots(const std::string& out) {
    const std::string python = pythonWithMatplotlib();
    if (python.empty()) {
        std::fprintf(stderr, "tp3-bench: no python3 with matplotlib (Debian: python3-matplotlib); plots skipped\n");
        return;
    }
    const std::string script = std::string(TP3_SOURCE_DIR) + "/tools/bench/accuracy/bench_plots.py";
    const std::string cmd = shellQuote(python) + " " + shellQuote(script) + " " + shellQuote(out);
    if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "tp3-bench: %s failed; plots incomplete\n", script.c_str());
}

// ---------------------------------------------------------------- main

bool sameMesh(const BenchCase& a, const BenchCase& b) {
    return a.size == b.size && a.model == b.model && a.segments == b.segments;
}

std::string groupLabel(const BenchCase& c) {
    return std::string(modelSlug(c.model)) + (c.segments ? " " + std::to_string(c.segments) + " segments" : "") +
           " at " + std::to_string(c.size.width) + "x" + std::to_string(c.size.height);
}

// The plan is sorted by frame size, model and segments: each run of equal ones is a group.
std::vector<Measurement> runPlan(Runner& r, const std::vector<BenchCase>& plan) {
    Progress progress(plan.size());
    r.progress = &progress;
    std::vector<Measurement> rows;
    for (size_t first = 0; first < plan.size();) {
        size_t last = first;
        while (last < plan.size() && sameMesh(plan[first], plan[last])) ++last;
        progress.update(first, groupLabel(plan[first]));
        std::vector<Measurement> group;
        for (size_t i = first; i < last; ++i) group.push_back(evaluate(r, plan[i]));
        timeGroup(r, group);
        rows.insert(rows.end(), group.begin(), group.end());
        first = last;
    }
    progress.finish();
    return rows;
}

int run(const Options& o) {
    const auto start = std::chrono::steady_clock::now();
    const std::vector<BenchCase> plan = makePlan(o.plan);
    ContextOptions co;
    co.validate = o.validate;
    co.device = o.device;
    co = contextOptionsFromEnvironment(co);
    std::filesystem::create_directories(o.out);
    clearMaps(o.out);

    Runner r;
    r.options = o;
    createHeadless(r.headless, co);
    std::shared_ptr<ValidationLog> log = r.headless.ctx.log;
    std::vector<Measurement> rows;
    RunInfo info;
    try {
        checkSizes(r.headless.ctx, plan);
        createFrameTimer(r.timer, r.headless);
        rows = runPlan(r, plan);
        info.device = r.headless.ctx.properties.deviceName;
    } catch (...) {
        destroyFrameTimer(r.timer);
        destroyHeadless(r.headless);
        throw;
    }
    destroyFrameTimer(r.timer);
    destroyHeadless(r.headless);

    info.mode = modeDescription(o);
    info.command = o.command;
    info.date = utcNow();
    info.frames = o.frames;
    info.warmup = o.warmup;
    info.cpus = int(std::thread::hardware_concurrency());
    info.teapotReference = kTeapotReferenceTessellation;
    info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::filesystem::path out(o.out);
    writeCsv((out / "results.csv").string(), rows);
    writeMarkdown((out / "results.md").string(), rows, info);
    std::printf("tp3-bench: %zu measurements in %.0f s on %s (exact images: %s); wrote %s and %s\n", rows.size(),
                info.seconds, info.device.c_str(),
                o.cpuReference ? "the CPU's for every model" : "the GPU's, the CPU's for the teapot",
                (out / "results.csv").string().c_str(), (out / "results.md").string().c_str());
    std::fflush(stdout);  // before the plot script writes to the same stream
    if (o.plots) runPlots(o.out);
    if (co.validate && (log->warnings > 0 || log->errors > 0)) {
        std::fprintf(stderr, "tp3-bench: the validation layer reported %d error(s) and %d warning(s)\n",
                     log->errors.load(), log->warnings.load());
        return 3;
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    tp3::keepFreedMemoryForReuse();  // lavapipe frees and refaults megabytes a draw otherwise
    Options o;
    tp3cli::OptionReader cli(
        "tp3-bench",
        "Measures, for each model and each illumination model (Lambert by geometry shader and by\n"
        "derivatives, Gouraud, Phong), specular model (Phong, Blinn) and spot model (OpenGL,\n"
        "Direct3D), over a ladder of tessellations and\n"
        "resolutions: the frame time (GPU timestamps around the frame, CPU wall time of submit and\n"
        "wait; median and quartiles), the triangles and fragments, and the error of the rendered\n"
        "image against the exact one (analytic ray casting of the true shapes; the teapot: the\n"
        "oracle's Phong on a mesh of 128 segments per patch side).",
        "The plots need python3 with matplotlib (Debian: python3-matplotlib); the interpreter is\n"
        "TP3_PYTHON if set, else the first of /usr/bin/python3 and python3 that has it.\n"
        "Exit status: 0 done, 1 failed, 2 bad usage, 3 validation messages.\n");
    declareOptions(cli, o);
    return tp3cli::runReportingErrors("tp3-bench", cli.usage(), [&] {
        if (!cli.parse(argc, argv)) return 0;
        finishOptions(o, argc, argv);
        return run(o);
    });
}
