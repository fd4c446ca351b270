// tp3-make-figures: renders the scenes of the statement's figures 1 to 7 with tp3-dump (one
// run per figure, --keys and --size only, so each figure is reproducible by hand from its
// row below), then assembles them into one labelled contact sheet and writes a README.md
// that lists every figure with its keys.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>
#include <stb_image_resize.h>
#include "cli_args.h"
#include "gpu/heap_reuse.h"
#include "io/image_io.h"
#include "io/texture_io.h"

// stb_easy_font is header-only with static functions; not all of them are used here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

extern char** environ;

namespace {

namespace fs = std::filesystem;

// ---- the figures, as data ----

// Keys shared by the panels (tp3-dump --keys tokens, applied in order). An even light: axes
// off; the cone opened to 90 degrees with exponent 0 and aimed straight down -z, so the spot
// lights the whole object alike (and its marker line, seen end-on, is a point); the light moved
// out of the frame so its marker hides nothing.
const std::string kEvenLight = "x WHEEL:75 e e e e MMB:83.3333,-33.3333";
// From the upper right, light position (13, 10, 15): the sphere's shading and highlight.
const std::string kSideLight = kEvenLight + " RMB:300,-300";
// From above and in front, (3, 9, 15): the three faces of a turned cube alike.
const std::string kFrontLight = kEvenLight + " RMB:-33.3333,-266.667";
// The sphere (model 2) tilted 20 degrees (phi) so the facets around its pole face the light.
const std::string kSphere = "m m LMB:0,-60 " + kSideLight;
// A cube turned to show three faces: theta = 325, phi = -20 (the front, right and top faces).
const std::string kTurnedCube = "LMB:105,60 " + kFrontLight;
// The spot figures keep the default light and the cube seen face-on (REFERENCE.md's default
// frame), with the cone opened to 19 degrees and aimed at the middle of the front face so the
// Direct3D style's wider soft edge stays on the face.
const std::string kSpot = "x WHEEL:4 MMB:16.6667,-16.6667";

std::string repeat(const std::string& key, int n) {
    std::string s;
    for (int i = 0; i < n; ++i) s += (i ? " " : "") + key;
    return s;
}

struct Figure {
    int number;           // the statement's figure
    std::string name;     // file name without .png
    std::string label;    // short, under the panel on the contact sheet
    std::string keys;     // tp3-dump --keys
    int width = 360, height = 240;
};

struct FigureGroup {
    int number;
    std::string caption;  // English summary of the statement's caption
};

const std::vector<FigureGroup> kGroups = {
    {1, "Figure 1 - Lambert, Gouraud, Phong illumination (Phong specular in all three)"},
    {2, "Figure 2 - Gouraud + Blinn, Phong + Blinn, Phong + Phong specular"},
    {3, "Figure 3 - spot: OpenGL style, Direct3D style, larger exponent (OpenGL style)"},
    {4, "Figure 4 - the die: black texels opaque or transparent"},
    {5, "Figure 5 - the textured teapot: black texels opaque or transparent"},
    {6, "Figure 6 - checkerboard on the cube and the torus, with and without the colour"},
    {7, "Figure 7 - black texels black, half-coloured or transparent"},
};

std::vector<Figure> figures() {
    // i cycles Phong -> Lambert -> Gouraud -> Phong; r toggles Blinn; s toggles Direct3D;
    // t cycles none -> dice -> checkerboard; o cycles black -> half -> transparent;
    // c toggles the material colour; m cycles cube, torus, sphere, teapot, ...
    const std::string teapot = "m m m LMB:-45,45 " + kFrontLight + " t t";
    const std::string torus = "m LMB:-30,-150 " + kFrontLight + " t t";
    const std::string board = kTurnedCube + " t t";
    return {
        {1, "fig1-lambert", "(i) Lambert", kSphere + " i"},
        {1, "fig1-gouraud", "(ii) Gouraud", kSphere + " i i"},
        {1, "fig1-phong", "(iii) Phong", kSphere},
        {2, "fig2-gouraud-blinn", "(i) Gouraud+Blinn", kSphere + " i i r"},
        {2, "fig2-phong-blinn", "(ii) Phong+Blinn", kSphere + " r"},
        {2, "fig2-phong-phong", "(iii) Phong+Phong", kSphere},
        {3, "fig3-spot-opengl", "(i) OpenGL c=1", kSpot},
        {3, "fig3-spot-direct3d", "(ii) Direct3D c=1", kSpot + " s"},
        // Exponent 1 + 60 x 0.3 = 19: at the 19-degree edge cos^19 is 0.35 instead of 0.95.
        {3, "fig3-spot-exponent", "(iii) OpenGL c=19", kSpot + " " + repeat("d", 60)},
        {4, "fig4-die-opaque", "opaque", kTurnedCube + " t"},
        {4, "fig4-die-transparent", "transparent", kTurnedCube + " t o o"},
        {5, "fig5-teapot-opaque", "opaque", teapot},
        {5, "fig5-teapot-transparent", "transparent", teapot + " o o"},
        {6, "fig6-cube-colour", "cube, colour", board},
        {6, "fig6-cube-no-colour", "cube, no colour", board + " c"},
        {6, "fig6-torus-colour", "torus, colour", torus},
        {6, "fig6-torus-no-colour", "torus, no colour", torus + " c"},
        // The torus's board has large squares (and stays small as a PNG): the inside shows
        // through the transparent ones.
        {7, "fig7-black", "black", torus},
        {7, "fig7-half-coloured", "half-coloured", torus + " o"},
        {7, "fig7-transparent", "transparent", torus + " o o"},
    };
}

// ---- options ----

using tp3cli::UsageError;

struct Options {
    std::string dump;
    std::string out = "docs/figures";
    bool validate = false;
    std::optional<bool> lambertByDerivatives;  // passed to every tp3-dump run
};

std::string figureList() {
    std::string text = "Figures (name: keys):\n";
    for (const Figure& f : figures())
        text += "  " + f.name + " (" + std::to_string(f.width) + "x" + std::to_string(f.height) +
                "): " + f.keys + "\n";
    return text;
}

// tp3-dump in the same directory as this program.
std::string dumpNextToSelf(const char* argv0) {
    std::error_code ec;
    fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) self = fs::absolute(argv0);
    return (self.parent_path() / "tp3-dump").string();
}

void declareOptions(tp3cli::OptionReader& cli, Options& o) {
    cli.text("--dump", o.dump, "PATH/tp3-dump", "the tp3-dump executable (default: tp3-dump next to this program)");
    cli.text("--out", o.out, "DIR", "where to write (default docs/figures); created if missing");
    cli.flag("--validate", o.validate, "pass --validate to tp3-dump: any validation message fails the figure");
    cli.choice("--lambert", o.lambertByDerivatives, tp3cli::lambertChoices(),
               "pass --lambert geometry|derivatives to tp3-dump (default: its own,\ngeometry)");
}

// After parsing: tp3-dump found and runnable, before anything is rendered.
void finishOptions(Options& o, const char* argv0) {
    if (o.dump.empty()) o.dump = dumpNextToSelf(argv0);
    if (access(o.dump.c_str(), X_OK) != 0)
        throw UsageError("--dump: '" + o.dump + "' is not an executable");
}

// ---- running tp3-dump ----

struct RunResult {
    int status;  // exit code, or 128 + signal
    std::string output;
};

// Runs argv (no shell, so keys need no quoting) and collects its stdout and stderr.
RunResult runProgram(const std::vector<std::string>& args) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int err = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(fds[1]);
    if (err != 0) {
        close(fds[0]);
        throw std::runtime_error("cannot run " + args[0] + ": " + std::strerror(err));
    }
    RunResult r{0, {}};
    char buf[4096];
    ssize_t n;
    while ((n = read(fds[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
        if (n > 0) r.output.append(buf, size_t(n));
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return r;
}

// ---- images ----

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

// The panels are read back with the texture loader. A panel that does not read is a failed
// file (exit 1), not bad input: the error is rethrown as a plain one, still naming the file.
Image readPng(const std::string& path) {
    try {
        tp3::ImageRGBA8 png = tp3::loadTexture(path);
        return {png.width, png.height, std::move(png.rgba)};
    } catch (const tp3::TextureError& e) {
        throw std::runtime_error(e.what());
    }
}

Image resized(const Image& src, int width, int height) {
    Image dst{width, height, std::vector<uint8_t>(size_t(width) * size_t(height) * 4)};
    if (!stbir_resize_uint8(src.rgba.data(), src.width, src.height, 0, dst.rgba.data(), width,
                            height, 0, 4))
        throw std::runtime_error("resizing a figure failed");
    return dst;
}

void fillRect(Image& img, int x0, int y0, int x1, int y1, const uint8_t colour[4]) {
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, img.width), y1 = std::min(y1, img.height);
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) std::memcpy(&img.rgba[(size_t(y) * img.width + x) * 4], colour, 4);
}

void blit(Image& dst, const Image& src, int x0, int y0) {
    for (int y = 0; y < src.height; ++y) {
        const int ty = y0 + y;
        if (ty < 0 || ty >= dst.height) continue;
        for (int x = 0; x < src.width; ++x) {
            const int tx = x0 + x;
            if (tx < 0 || tx >= dst.width) continue;
            std::memcpy(&dst.rgba[(size_t(ty) * dst.width + tx) * 4],
                        &src.rgba[(size_t(y) * src.width + x) * 4], 4);
        }
    }
}

// stb_easy_font gives axis-aligned quads (4 vertices of x, y, z floats and 4 colour bytes);
// each is filled, scaled by `scale`, at (x, y), the top left of the text.
void drawText(Image& img, int x, int y, const std::string& text, int scale, const uint8_t colour[4]) {
    struct QuadVertex {
        float x, y, z;
        uint8_t c[4];
    };
    std::vector<QuadVertex> quads(text.size() * 30 * 4 + 4);  // at most ~20 quads a character
    std::vector<char> chars(text.begin(), text.end());
    chars.push_back('\0');
    const int n = stb_easy_font_print(0, 0, chars.data(), nullptr, quads.data(),
                                      int(quads.size() * sizeof(QuadVertex)));
    for (int q = 0; q < n; ++q) {
        const QuadVertex* v = &quads[size_t(q) * 4];
        const float qx0 = std::min({v[0].x, v[1].x, v[2].x, v[3].x});
        const float qx1 = std::max({v[0].x, v[1].x, v[2].x, v[3].x});
        const float qy0 = std::min({v[0].y, v[1].y, v[2].y, v[3].y});
        const float qy1 = std::max({v[0].y, v[1].y, v[2].y, v[3].y});
        fillRect(img, x + int(qx0 * scale), y + int(qy0 * scale), x + int(qx1 * scale),
                 y + int(qy1 * scale), colour);
    }
}

int textWidth(const std::string& text, int scale) {
    std::vector<char> chars(text.begin(), text.end());
    chars.push_back('\0');
    return stb_easy_font_width(chars.data()) * scale;
}

// Rows of figure groups, each a title then its panels (at half size) with their labels.
Image contactSheet(const std::vector<Figure>& figs, const std::string& dir) {
    constexpr int kMargin = 12, kGap = 10, kTitle = 24, kLabel = 22, kTextScale = 2;
    constexpr int kThumbW = 180, kThumbH = 120;
    const uint8_t paper[4] = {34, 34, 38, 255}, ink[4] = {235, 235, 235, 255},
                  dim[4] = {170, 190, 210, 255};
    std::size_t columns = 0;
    for (const FigureGroup& g : kGroups)
        columns = std::max<std::size_t>(
            columns, std::count_if(figs.begin(), figs.end(), [&](const Figure& f) { return f.number == g.number; }));
    const std::string heading = "INF2705 TP3 - Illumination et textures: figures 1 to 7 (tp3-dump)";
    const int rowH = kTitle + kThumbH + kLabel + kGap;
    Image sheet;
    int contentWidth = std::max(int(columns) * (kThumbW + kGap) - kGap, textWidth(heading, kTextScale));
    for (const FigureGroup& g : kGroups) contentWidth = std::max(contentWidth, textWidth(g.caption, kTextScale));
    sheet.width = kMargin * 2 + contentWidth;
    sheet.height = kMargin + kTitle + 8 + int(kGroups.size()) * rowH + kMargin - kGap;
    sheet.rgba.resize(size_t(sheet.width) * size_t(sheet.height) * 4);
    fillRect(sheet, 0, 0, sheet.width, sheet.height, paper);
    drawText(sheet, kMargin, kMargin, heading, kTextScale, ink);
    int y = kMargin + kTitle + 8;
    for (const FigureGroup& g : kGroups) {
        drawText(sheet, kMargin, y + 4, g.caption, kTextScale, dim);
        int x = kMargin;
        for (const Figure& f : figs) {
            if (f.number != g.number) continue;
            const Image thumb = resized(readPng(dir + "/" + f.name + ".png"), kThumbW, kThumbH);
            blit(sheet, thumb, x, y + kTitle);
            // A label too wide for its panel is drawn at half size rather than overlap.
            const int scale = textWidth(f.label, kTextScale) <= kThumbW ? kTextScale : 1;
            drawText(sheet, x + (kThumbW - textWidth(f.label, scale)) / 2,
                     y + kTitle + kThumbH + 5, f.label, scale, ink);
            x += kThumbW + kGap;
        }
        y += rowH;
    }
    return sheet;
}

void writeReadme(const std::vector<Figure>& figs, const std::string& dir) {
    const std::string path = dir + "/README.md";
    std::ofstream out(path);
    out << "# Figures of the statement, as this program draws them\n\n"
        << "Made by `tp3-make-figures --dump build/tp3-dump --out docs/figures` (tools/make_figures.cpp);\n"
        << "each panel is one `tp3-dump --size WxH --keys \"...\"` run, so it can be redone by hand.\n"
        << "The `figures` tests (tests/figures/) check that the panels differ where the statement\n"
        << "says they should.\n\n"
        << "![contact sheet](contact-sheet.png)\n\n";
    for (const FigureGroup& g : kGroups) {
        out << "## " << g.caption << "\n\n| file | panel | size | keys |\n|---|---|---|---|\n";
        for (const Figure& f : figs)
            if (f.number == g.number)
                out << "| " << f.name << ".png | " << f.label << " | " << f.width << "x" << f.height
                    << " | `" << f.keys << "` |\n";
        out << "\n";
    }
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write");
}

int run(const Options& o) {
    std::error_code ec;
    fs::create_directories(o.out, ec);
    if (ec) throw std::runtime_error(o.out + ": cannot create: " + ec.message());
    const std::vector<Figure> figs = figures();
    const auto start = std::chrono::steady_clock::now();
    int failures = 0;
    for (const Figure& f : figs) {
        const auto t0 = std::chrono::steady_clock::now();
        std::vector<std::string> args{o.dump, "--size", std::to_string(f.width) + "x" + std::to_string(f.height),
                                      "--keys", f.keys, "--out", o.out + "/" + f.name + ".png"};
        if (o.validate) args.push_back("--validate");
        if (o.lambertByDerivatives) {
            args.push_back("--lambert");
            args.push_back(*o.lambertByDerivatives ? "derivatives" : "geometry");
        }
        const RunResult r = runProgram(args);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (r.status != 0) {
            std::fprintf(stderr, "%s: tp3-dump exited with %d:\n%s", f.name.c_str(), r.status, r.output.c_str());
            ++failures;
            continue;
        }
        std::printf("%-26s %.1f s  keys: %s\n", (f.name + ".png").c_str(), s, f.keys.c_str());
        std::fflush(stdout);
    }
    if (failures > 0) {
        std::fprintf(stderr, "tp3-make-figures: %d figure(s) failed\n", failures);
        return 1;
    }
    const Image sheet = contactSheet(figs, o.out);
    tp3::writePng(o.out + "/contact-sheet.png", sheet.width, sheet.height, sheet.rgba);
    writeReadme(figs, o.out);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("wrote %zu figures, %s/contact-sheet.png (%dx%d) and %s/README.md in %.1f s\n",
                figs.size(), o.out.c_str(), sheet.width, sheet.height, o.out.c_str(), s);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    tp3::keepFreedMemoryForReuse();  // lavapipe frees and refaults megabytes a draw otherwise
    Options o;
    tp3cli::OptionReader cli("tp3-make-figures",
                             "Renders the scenes of figures 1 to 7 of the TP3 statement with tp3-dump, one PNG per\n"
                             "figure panel (e.g. DIR/fig1-lambert.png), then DIR/contact-sheet.png (all panels,\n"
                             "labelled) and DIR/README.md (each panel's caption, keys and size).",
                             "Exit status: 0 done, 1 a render or a file failed, 2 bad usage.\n\n" + figureList());
    declareOptions(cli, o);
    return tp3cli::runReportingErrors("tp3-make-figures", cli.usage(), [&] {
        if (!cli.parse(argc, argv)) return 0;
        finishOptions(o, argv[0]);
        return run(o);
    });
}
