// tp3_figures_check DIR: reads the panels tp3-make-figures wrote into DIR and checks that each
// shows what the statement's caption says: the panels of a figure differ from each other, and
// the difference is the one the caption names (Lambert's flat facets, Blinn's wider highlight,
// the Direct3D spot's soft and wider edge, a larger exponent darker at the cone's edge, black
// texels that become half-coloured or let the inside show, the texture without the colour).
// Prints one line per check; exit 0 all passed, 1 a check failed or a file is missing, 2 usage.
// Each check compares two panels: when it fails, they and their difference go to the test's
// artifact folder (tests/artifacts.h; $TP3_TEST_NAME names it), one sub-folder per check.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>
#include "artifacts.h"
#include "io/texture_io.h"

namespace {

struct Pixel {
    int r, g, b;
    int max() const { return std::max({r, g, b}); }
};

struct Image {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;
    Pixel at(int x, int y) const {
        const uint8_t* p = &rgba[(size_t(y) * width + x) * 4];
        return {p[0], p[1], p[2]};
    }
    bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

struct LoadError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

Image load(const std::string& path) {
    try {
        tp3::ImageRGBA8 png = tp3::loadTexture(path);
        return {png.width, png.height, std::move(png.rgba)};
    } catch (const tp3::TextureError& e) {
        // Its message is "path: reason".
        throw LoadError(path + ": cannot read: " + std::string(e.what()).substr(path.size() + 2));
    }
}

// ---- pixel classes (the scene's background is (0.4, 0.2, 0.0); the material magenta) ----

bool isBackground(Pixel p) {
    return std::abs(p.r - 102) <= 2 && std::abs(p.g - 51) <= 2 && p.b <= 2;
}
bool isBlack(Pixel p) { return p.max() <= 10; }
// Lit by the (magenta) material: red and blue well above green.
bool isMagenta(Pixel p) { return p.r > 12 && p.b > 12 && p.g * 2 < std::min(p.r, p.b); }
bool differs(Pixel a, Pixel b, int threshold) {
    return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}) > threshold;
}

using PixelTest = std::function<bool(int x, int y)>;

int count(const Image& img, const PixelTest& test) {
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) n += test(x, y) ? 1 : 0;
    return n;
}

double fraction(int part, int whole) { return whole > 0 ? double(part) / whole : 0.0; }

// ---- measures ----

// Share of the frame's pixels that differ by more than 6 levels in some channel.
double differingShare(const Image& a, const Image& b) {
    const int n = count(a, [&](int x, int y) { return differs(a.at(x, y), b.at(x, y), 6); });
    return fraction(n, a.width * a.height);
}

// Flat shading: share of horizontally adjacent object pixels with exactly the same colour.
double flatness(const Image& img) {
    int pairs = 0, same = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x + 1 < img.width; ++x) {
            const Pixel p = img.at(x, y), q = img.at(x + 1, y);
            if (!isMagenta(p) || !isMagenta(q)) continue;
            ++pairs;
            same += (p.r == q.r && p.g == q.g && p.b == q.b) ? 1 : 0;
        }
    return fraction(same, pairs);
}

// The specular highlight: the material's green is 0.1, so green above 128 is specular.
int highlightPixels(const Image& img) {
    return count(img, [&](int x, int y) { return img.at(x, y).g > 128 && !isBackground(img.at(x, y)); });
}

int litPixels(const Image& img) {
    return count(img, [&](int x, int y) { return isMagenta(img.at(x, y)); });
}

// The sharpest step of red between horizontal neighbours that are both on the lit surface or
// black (the spot's edge): about the full lit value for a hard edge, small for a soft one.
int sharpestEdge(const Image& img) {
    int best = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x + 1 < img.width; ++x) {
            const Pixel p = img.at(x, y), q = img.at(x + 1, y);
            if ((isMagenta(p) || isBlack(p)) && (isMagenta(q) || isBlack(q)))
                best = std::max(best, std::abs(p.r - q.r));
        }
    return best;
}

// The rim of the spot in `ref`: lit pixels with a black pixel 3 px away along an axis.
// Returns the mean red of `img` over that rim.
double rimRed(const Image& ref, const Image& img, int* rimCount) {
    long sum = 0;
    int n = 0;
    const int d = 3;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            if (!isMagenta(ref.at(x, y))) continue;
            bool rim = false;
            for (auto [dx, dy] : {std::pair{d, 0}, {-d, 0}, {0, d}, {0, -d}})
                if (ref.inside(x + dx, y + dy) && isBlack(ref.at(x + dx, y + dy))) rim = true;
            if (!rim) continue;
            sum += img.at(x, y).r;
            ++n;
        }
    *rimCount = n;
    return n > 0 ? double(sum) / n : 0.0;
}

int maxRed(const Image& img) {
    int best = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (isMagenta(img.at(x, y))) best = std::max(best, img.at(x, y).r);
    return best;
}

// The black texels of `black`: black pixels with a bright pixel (a lit white texel) at most
// 5 px away, so a surface merely in shadow does not count. How many pass `test` in `other`.
struct BlackTexels {
    int total = 0, passing = 0;
};
BlackTexels blackTexels(const Image& black, const Image& other,
                        const std::function<bool(Pixel)>& test) {
    constexpr int kReach = 5;
    BlackTexels r;
    for (int y = 0; y < black.height; ++y)
        for (int x = 0; x < black.width; ++x) {
            if (!isBlack(black.at(x, y))) continue;
            bool litNearby = false;
            for (int dy = -kReach; dy <= kReach && !litNearby; ++dy)
                for (int dx = -kReach; dx <= kReach && !litNearby; ++dx)
                    litNearby = black.inside(x + dx, y + dy) && black.at(x + dx, y + dy).max() > 60 &&
                                !isBackground(black.at(x + dx, y + dy));
            if (!litNearby) continue;
            ++r.total;
            r.passing += test(other.at(x, y)) ? 1 : 0;
        }
    return r;
}

double meanRedMinusGreen(const Image& img, bool absolute) {
    long sum = 0;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Pixel p = img.at(x, y);
            if (isBackground(p) || p.max() < 40) continue;  // the object's lit texels
            sum += absolute ? std::abs(p.r - p.g) : p.r - p.g;
            ++n;
        }
    return n > 0 ? double(sum) / n : 0.0;
}

// Share of the object's pixels that are dark (max < 30) and bright (max > 120): a
// checkerboard has plenty of both.
std::pair<double, double> darkAndBright(const Image& img) {
    int object = 0, dark = 0, bright = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Pixel p = img.at(x, y);
            if (isBackground(p)) continue;
            ++object;
            dark += p.max() < 30 ? 1 : 0;
            bright += p.max() > 120 ? 1 : 0;
        }
    return {fraction(dark, object), fraction(bright, object)};
}

// ---- the checks ----

// The two panels a check compares: the first is filed as expected.png, the second as actual.png.
struct Panels {
    std::string first, second;
};

struct Checker {
    std::map<std::string, Image> images;
    std::string testName;
    int failures = 0;

    const Image& operator[](const std::string& name) const { return images.at(name); }

    void check(const std::string& what, const Panels& panels, bool ok, const std::string& detail) {
        std::printf("%s %s: %s\n", ok ? "ok  " : "FAIL", what.c_str(), detail.c_str());
        if (ok) return;
        ++failures;
        auto image = [&](const std::string& name) {
            const Image& img = (*this)[name];
            return tp3::ImageRGBA8{img.width, img.height, img.rgba};
        };
        const auto saved = tp3::test::writeComparisonArtifacts(testName, what, image(panels.first),
                                                               image(panels.second));
        std::printf("     %s (expected: %s, actual: %s)\n", saved.note.c_str(), panels.first.c_str(),
                    panels.second.c_str());
    }

    // The two panels differ on at least `minShare` of the frame.
    void differ(const std::string& a, const std::string& b, double minShare) {
        const double share = differingShare((*this)[a], (*this)[b]);
        char buf[160];
        std::snprintf(buf, sizeof buf, "%.2f%% of the pixels differ (at least %.2f%% needed)",
                      100 * share, 100 * minShare);
        check(a + " differs from " + b, {a, b}, share >= minShare, buf);
    }
};

std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0,
                double e = 0) {
    char buf[320];
    std::snprintf(buf, sizeof buf, format, a, b, c, d, e);
    return buf;
}

const std::vector<std::string> kNames = {
    "fig1-lambert", "fig1-gouraud", "fig1-phong",
    "fig2-gouraud-blinn", "fig2-phong-blinn", "fig2-phong-phong",
    "fig3-spot-opengl", "fig3-spot-direct3d", "fig3-spot-exponent",
    "fig4-die-opaque", "fig4-die-transparent",
    "fig5-teapot-opaque", "fig5-teapot-transparent",
    "fig6-cube-colour", "fig6-cube-no-colour", "fig6-torus-colour", "fig6-torus-no-colour",
    "fig7-black", "fig7-half-coloured", "fig7-transparent",
};

void figure1(Checker& c) {
    c.differ("fig1-lambert", "fig1-gouraud", 0.02);
    c.differ("fig1-gouraud", "fig1-phong", 0.002);
    c.differ("fig1-lambert", "fig1-phong", 0.02);
    const double l = flatness(c["fig1-lambert"]), g = flatness(c["fig1-gouraud"]),
                 p = flatness(c["fig1-phong"]);
    c.check("fig1: Lambert shows flat facets", {"fig1-gouraud", "fig1-lambert"},
            l > 0.4 && l > g + 0.25 && l > p + 0.25,
            fmt("%.2f of neighbouring sphere pixels equal (Gouraud %.2f, Phong %.2f); "
                "> 0.4 and 0.25 above both needed", l, g, p));
}

void figure2(Checker& c) {
    c.differ("fig2-gouraud-blinn", "fig2-phong-blinn", 0.002);
    c.differ("fig2-phong-blinn", "fig2-phong-phong", 0.002);
    const int blinn = highlightPixels(c["fig2-phong-blinn"]);
    const int phong = highlightPixels(c["fig2-phong-phong"]);
    c.check("fig2: Blinn's highlight is wider than Phong's (same shininess)",
            {"fig2-phong-phong", "fig2-phong-blinn"}, phong > 0 && blinn > 2 * phong,
            fmt("%.0f highlight pixels with Blinn, %.0f with Phong; more than twice needed",
                blinn, phong));
}

void figure3(Checker& c) {
    const Image &gl = c["fig3-spot-opengl"], &d3d = c["fig3-spot-direct3d"],
                &exp = c["fig3-spot-exponent"];
    c.differ("fig3-spot-opengl", "fig3-spot-direct3d", 0.01);
    c.differ("fig3-spot-opengl", "fig3-spot-exponent", 0.01);
    const int litGl = litPixels(gl), litD3d = litPixels(d3d);
    const Panels glD3d{"fig3-spot-opengl", "fig3-spot-direct3d"};
    const Panels glExp{"fig3-spot-opengl", "fig3-spot-exponent"};
    c.check("fig3: the Direct3D spot reaches beyond the OpenGL cone", glD3d,
            litGl > 0 && litD3d > 1.15 * litGl,
            fmt("%.0f lit pixels with Direct3D, %.0f with OpenGL; 15%% more needed", litD3d, litGl));
    const int edgeGl = sharpestEdge(gl), edgeD3d = sharpestEdge(d3d);
    c.check("fig3: the OpenGL edge is hard, the Direct3D edge soft", glD3d,
            edgeGl > 100 && edgeD3d * 3 < edgeGl,
            fmt("sharpest step of red %.0f (OpenGL) and %.0f (Direct3D); > 100 and three times "
                "the Direct3D one needed", edgeGl, edgeD3d));
    int rim = 0;
    const double rimGl = rimRed(gl, gl, &rim), rimExp = rimRed(gl, exp, &rim);
    c.check("fig3: a larger exponent is darker at the cone's edge", glExp,
            rim > 50 && rimExp < 0.6 * rimGl,
            fmt("mean red on the cone's rim (%.0f px) %.0f with c = 19, %.0f with c = 1; below 0.6x "
                "needed", rim, rimExp, rimGl));
    const int centreGl = maxRed(gl), centreExp = maxRed(exp);
    c.check("fig3: ... but as bright at the cone's axis", glExp, centreExp >= 0.8 * centreGl,
            fmt("brightest red %.0f with c = 19, %.0f with c = 1; at least 0.8x needed", centreExp,
                centreGl));
}

// The black texels of `opaque` let what is behind them show in `transparent`.
// The teapot's inside, lit by the ambient term alone (0.1), is much darker than the cube's or
// the torus's, so it asks for a lower share.
void showsThrough(Checker& c, const std::string& opaque, const std::string& transparent,
                  int minTexels, double minShare) {
    const BlackTexels t = blackTexels(c[opaque], c[transparent], [](Pixel p) { return !isBlack(p); });
    const BlackTexels bg = blackTexels(c[opaque], c[transparent], isBackground);
    c.check(transparent + ": the black texels let the inside or the background show",
            {opaque, transparent},
            t.total >= minTexels && t.passing > minShare * t.total,
            fmt("%.0f of %.0f black texel pixels are no longer black (%.0f show the background); "
                "at least %.0f texels and %.0f%% needed", t.passing, t.total, bg.passing, minTexels,
                100 * minShare));
}

void figure4(Checker& c) {
    c.differ("fig4-die-opaque", "fig4-die-transparent", 0.01);
    showsThrough(c, "fig4-die-opaque", "fig4-die-transparent", 500, 0.8);
}

void figure5(Checker& c) {
    c.differ("fig5-teapot-opaque", "fig5-teapot-transparent", 0.01);
    showsThrough(c, "fig5-teapot-opaque", "fig5-teapot-transparent", 1000, 0.6);
}

void figure6(Checker& c) {
    for (const std::string model : {"cube", "torus"}) {
        const std::string colour = "fig6-" + model + "-colour", plain = "fig6-" + model + "-no-colour";
        c.differ(colour, plain, 0.05);
        const double withColour = meanRedMinusGreen(c[colour], false);
        const double without = meanRedMinusGreen(c[plain], true);
        c.check(plain + ": without the colour the texture is grey, with it magenta",
                {colour, plain},
                withColour > 30 && without < 5,
                fmt("mean red - green on the lit texels %.1f with the colour (> 30 needed), "
                    "|red - green| %.1f without (< 5 needed)", withColour, without));
        for (const std::string& name : {colour, plain}) {
            const auto [dark, bright] = darkAndBright(c[name]);
            // The cube's squares are 5 px, blurred by the mipmaps: fewer bright pixels.
            c.check(name + ": the checkerboard shows", {colour, plain}, dark > 0.1 && bright > 0.05,
                    fmt("%.2f of the object dark, %.2f bright; 0.1 and 0.05 needed", dark, bright));
        }
    }
    c.differ("fig6-cube-colour", "fig6-torus-colour", 0.05);
}

void figure7(Checker& c) {
    c.differ("fig7-black", "fig7-half-coloured", 0.03);
    c.differ("fig7-black", "fig7-transparent", 0.03);
    c.differ("fig7-half-coloured", "fig7-transparent", 0.03);
    const BlackTexels half = blackTexels(c["fig7-black"], c["fig7-half-coloured"], isMagenta);
    const Panels blackHalf{"fig7-black", "fig7-half-coloured"};
    c.check("fig7-half-coloured: the black texels take half the object's colour", blackHalf,
            half.total > 2000 && half.passing > 0.8 * half.total,
            fmt("%.0f of %.0f black texel pixels are magenta; 2000 texels and 80%% needed",
                half.passing, half.total));
    // Only the black texels change: the bright ones stay as they were.
    const Image &black = c["fig7-black"], &halfImg = c["fig7-half-coloured"];
    int bright = 0, changed = 0;
    for (int y = 0; y < black.height; ++y)
        for (int x = 0; x < black.width; ++x) {
            const Pixel p = black.at(x, y);
            if (isBackground(p) || p.max() < 120) continue;
            ++bright;
            changed += differs(p, halfImg.at(x, y), 2) ? 1 : 0;
        }
    c.check("fig7-half-coloured: the other texels are unchanged", blackHalf,
            bright > 2000 && changed < 0.02 * bright,
            fmt("%.0f of %.0f bright texel pixels changed; under 2%% needed", changed, bright));
    showsThrough(c, "fig7-black", "fig7-transparent", 2000, 0.8);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2 || argv[1][0] == '-') {
        std::fprintf(stderr, "usage: tp3_figures_check DIR  (DIR holds tp3-make-figures' PNGs)\n");
        return 2;
    }
    const std::string dir = argv[1];
    Checker c;
    c.testName = tp3::test::testNameFromEnvironment("figures_check");
    try {
        for (const std::string& name : kNames) c.images[name] = load(dir + "/" + name + ".png");
    } catch (const LoadError& e) {
        std::fprintf(stderr, "tp3_figures_check: %s\n", e.what());
        return 1;
    }
    const Image& first = c.images.begin()->second;
    for (const auto& [name, img] : c.images)
        if (img.width != first.width || img.height != first.height) {
            std::fprintf(stderr, "tp3_figures_check: %s is %dx%d, the others %dx%d\n", name.c_str(),
                         img.width, img.height, first.width, first.height);
            return 1;
        }
    figure1(c);
    figure2(c);
    figure3(c);
    figure4(c);
    figure5(c);
    figure6(c);
    figure7(c);
    std::printf("%d check(s) failed\n", c.failures);
    return c.failures > 0 ? 1 : 0;
}
