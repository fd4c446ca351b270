#include "artifacts.h"
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <set>
#include "io/image_io.h"

#ifndef TP3_TEST_ARTIFACT_DIR
#error "TP3_TEST_ARTIFACT_DIR comes from cmake/artifacts.cmake"
#endif

namespace tp3::test {
namespace {

namespace fs = std::filesystem;

std::string folderName(const std::string& s) {
    std::string out = s;
    for (char& c : out)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
    return out.empty() ? "_" : out;
}

struct Colour {
    uint8_t r, g, b;
};

// Stops of the scale at log2(difference) = 0, 2, 4, 6, 8: each step of the scale is a factor of
// 4, so 1/255 and 2/255 are told apart as well as 64/255 and 255/255.
constexpr Colour kStops[] = {{0, 64, 255}, {0, 220, 255}, {0, 255, 64}, {255, 230, 0}, {255, 0, 0}};
constexpr Colour kIgnored = {90, 0, 90};

Colour scale(int difference) {
    const double t = std::log2(double(std::clamp(difference, 1, 255))) / 2.0;
    const int i = std::min(int(t), 3);
    const double f = std::min(t - i, 1.0);
    auto mix = [&](uint8_t a, uint8_t b) { return uint8_t(std::lround(a + (b - a) * f)); };
    return {mix(kStops[i].r, kStops[i + 1].r), mix(kStops[i].g, kStops[i + 1].g),
            mix(kStops[i].b, kStops[i + 1].b)};
}

void put(ImageRGBA8& img, int x, int y, Colour c) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
    uint8_t* p = &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
    p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
}

// Digits 3 pixels wide and 5 high, one row of 3 bits per entry, top first.
constexpr uint8_t kDigits[10][5] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}};
constexpr int kFontScale = 2;

void drawNumber(ImageRGBA8& img, int x, int y, int n, Colour c) {
    const std::string digits = std::to_string(n);
    for (char d : digits) {
        for (int row = 0; row < 5; ++row)
            for (int col = 0; col < 3; ++col)
                if (kDigits[d - '0'][row] >> (2 - col) & 1)
                    for (int sy = 0; sy < kFontScale; ++sy)
                        for (int sx = 0; sx < kFontScale; ++sx)
                            put(img, x + col * kFontScale + sx, y + row * kFontScale + sy, c);
        x += 4 * kFontScale;
    }
}

// The legend: a swatch per power of two, its difference (in 1/255) written under it.
constexpr int kLegendLevels[] = {1, 2, 4, 8, 16, 32, 64, 128, 255};
constexpr int kSwatch = 30, kSwatchHeight = 10, kLegendHeight = 4 + kSwatchHeight + 3 + 5 * kFontScale + 4;
constexpr int kLegendWidth = int(std::size(kLegendLevels)) * kSwatch + 4;

void drawLegend(ImageRGBA8& img, int top) {
    for (int y = top; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) put(img, x, y, {0, 0, 0});
    int x = 2;
    for (int level : kLegendLevels) {
        for (int y = 0; y < kSwatchHeight; ++y)
            for (int dx = 1; dx < kSwatch - 1; ++dx) put(img, x + dx, top + 4 + y, scale(level));
        drawNumber(img, x + 1, top + 4 + kSwatchHeight + 3, level, {220, 220, 220});
        x += kSwatch;
    }
}

const uint8_t* pixel(const ImageRGBA8& img, int x, int y) {
    if (x >= img.width || y >= img.height) return nullptr;
    return &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
}

}  // namespace

fs::path artifactRoot() {
    const char* dir = std::getenv("TP3_TEST_ARTIFACTS");
    return fs::path(dir && *dir ? dir : TP3_TEST_ARTIFACT_DIR);
}

std::string testNameFromEnvironment(const std::string& fallback) {
    const char* name = std::getenv("TP3_TEST_NAME");
    return name && *name ? name : fallback;
}

ImageRGBA8 diffImage(const ImageRGBA8& expected, const ImageRGBA8& actual, const std::vector<bool>* ignored) {
    const int w = std::max(expected.width, actual.width), h = std::max(expected.height, actual.height);
    ImageRGBA8 diff;
    diff.width = std::max(w, kLegendWidth);
    diff.height = h + kLegendHeight;
    diff.rgba.assign(size_t(diff.width) * size_t(diff.height) * 4, 0);
    for (size_t i = 3; i < diff.rgba.size(); i += 4) diff.rgba[i] = 255;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const uint8_t *e = pixel(expected, x, y), *a = pixel(actual, x, y);
            if (!e || !a) {
                put(diff, x, y, scale(255));
                continue;
            }
            const size_t i = size_t(y) * size_t(expected.width) + size_t(x);
            if (ignored && i < ignored->size() && (*ignored)[i]) {
                put(diff, x, y, kIgnored);
                continue;
            }
            int d = 0;
            for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(e[c]) - int(a[c])));
            if (d > 0) {
                put(diff, x, y, scale(d));
            } else {
                const uint8_t grey = uint8_t((e[0] * 2 + e[1] * 5 + e[2]) / 32);  // <= 63
                put(diff, x, y, {grey, grey, grey});
            }
        }
    drawLegend(diff, h);
    return diff;
}

Artifacts writeComparisonArtifacts(const std::string& test, const std::string& label,
                                   const ImageRGBA8& expected, const ImageRGBA8& actual,
                                   const std::vector<bool>* ignored) {
    static std::mutex mutex;
    static std::set<fs::path> emptied;  // the test folders this process has emptied
    const std::lock_guard<std::mutex> lock(mutex);
    const fs::path testFolder = artifactRoot() / folderName(test);
    Artifacts result;
    result.folder = label.empty() ? testFolder : testFolder / folderName(label);
    try {
        if (emptied.insert(testFolder).second) fs::remove_all(testFolder);
        fs::create_directories(result.folder);
        writePng((result.folder / "expected.png").string(), expected.width, expected.height, expected.rgba);
        writePng((result.folder / "actual.png").string(), actual.width, actual.height, actual.rgba);
        const ImageRGBA8 diff = diffImage(expected, actual, ignored);
        writePng((result.folder / "diff.png").string(), diff.width, diff.height, diff.rgba);
        result.note = "expected.png, actual.png and diff.png are in " + result.folder.string();
    } catch (const std::exception& e) {
        result.note = "the comparison's images could not be written to " + result.folder.string() + ": " + e.what();
    }
    return result;
}

}  // namespace tp3::test
