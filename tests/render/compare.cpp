#include "compare.h"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include "artifacts.h"
#include "io/texture_io.h"
#include "scene/shapes.h"

namespace tp3::test {

const std::vector<ImageRGBA8>& textureMips(int texnumero) {
    static std::map<int, std::vector<ImageRGBA8>> images;
    auto it = images.find(texnumero);
    if (it == images.end())
        it = images.emplace(texnumero, buildMipChain(flipRows(loadTexture(texturePath(texnumero))))).first;
    return it->second;
}

namespace {

OracleOptions optionsOf(const State& s, OracleCull cull) {
    OracleOptions o;
    o.cull = cull;
    if (s.varsUnif.texnumero != TextureNone) o.texture = &textureMips(s.varsUnif.texnumero);
    return o;
}

Mesh meshOf(const State& s) { return makeModelMesh(s.model, s.tessellation, s.varsUnif.texnumero); }

}  // namespace

OracleImage oracleOf(const State& s, OracleCull cull) { return renderOracle(s, meshOf(s), optionsOf(s, cull)); }

OracleImage compositedOracleOf(const State& s, const VkPhysicalDeviceLimits& limits) {
    OracleOptions o = optionsOf(s, OracleCull::None);
    o.subTexelBits = int(limits.subTexelPrecisionBits);
    o.mipmapBits = int(limits.mipmapPrecisionBits);
    return renderOracleComposited(s, meshOf(s), o);
}

double oracleJump(const OracleImage& o, int x, int y, int channels) {
    const glm::dvec4 c = o.color[size_t(y) * o.width + x];
    double jump = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= o.width || ny >= o.height) continue;
            const glm::dvec4 d = glm::abs(o.color[size_t(ny) * o.width + nx] - c);
            for (int k = 0; k < channels; ++k) jump = std::max(jump, d[k]);
        }
    return jump;
}

namespace {

// How far (0..1) the GPU pixel lies outside the range of the oracle's 3x3 neighbourhood.
double outsideNeighbourhood(const FrameRGBA8& gpu, const OracleImage& o, int x, int y) {
    double worst = 0;
    for (int k = 0; k < 3; ++k) {
        double lo = 1, hi = 0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= o.width || ny >= o.height) continue;
                const size_t q = size_t(ny) * o.width + nx;
                const double v = std::clamp(o.color[q][k], 0.0, 1.0);
                lo = std::min(lo, o.low.empty() ? v : std::clamp(o.low[q][k], 0.0, 1.0));
                hi = std::max(hi, o.high.empty() ? v : std::clamp(o.high[q][k], 0.0, 1.0));
            }
        const double g = gpu.rgba[(size_t(y) * o.width + x) * 4 + k] / 255.0;
        worst = std::max({worst, g - hi - 0.5 / 255, lo - g - 0.5 / 255});
    }
    return std::max(worst, 0.0);
}

uint8_t unorm(double v) { return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// The ctest name of the running gtest (Prefix/Suite.Test/Param), or the program's.
std::string currentTestName() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    if (!info) return "tp3_render_tests";
    return std::string(info->test_suite_name()) + "." + info->name();
}

}  // namespace

ImageRGBA8 toImage(const FrameRGBA8& frame) { return {frame.width, frame.height, frame.rgba}; }

ImageRGBA8 toImage(const FrameRGBA32F& frame) {
    ImageRGBA8 img{frame.width, frame.height, std::vector<uint8_t>(frame.rgba.size())};
    for (size_t i = 0; i < frame.rgba.size(); i += 4) {
        bool nan = false;
        for (int k = 0; k < 4; ++k) nan = nan || std::isnan(frame.rgba[i + k]);
        for (int k = 0; k < 4; ++k)
            img.rgba[i + k] = nan ? uint8_t(k == 1 ? 0 : 255) : unorm(frame.rgba[i + k]);
    }
    return img;
}

ImageRGBA8 toImage(const OracleImage& oracle) {
    ImageRGBA8 img{oracle.width, oracle.height, std::vector<uint8_t>(oracle.color.size() * 4)};
    for (size_t i = 0; i < oracle.color.size(); ++i)
        for (int k = 0; k < 4; ++k) img.rgba[i * 4 + k] = unorm(oracle.color[i][k]);
    return img;
}

std::vector<bool> edgesOf(const OracleImage& oracle) { return {oracle.edge.begin(), oracle.edge.end()}; }

std::string saveFailedComparison(const ImageRGBA8& expected, const ImageRGBA8& actual, const std::string& label,
                                 const std::vector<bool>* ignored) {
    return writeComparisonArtifacts(currentTestName(), label, expected, actual, ignored).note;
}

::testing::AssertionResult oracleMatch(const Comparison& c, const std::string& label) {
    if (matchesOracle(c)) return ::testing::AssertionSuccess() << c.summary();
    return ::testing::AssertionFailure()
           << c.summary() << "; " << saveFailedComparison(c.expected, c.actual, label, &c.ignored);
}

::testing::AssertionResult sameFrame(const FrameRGBA8& expected, const FrameRGBA8& actual, int tolerance,
                                     const std::string& label) {
    std::ostringstream what;
    if (expected.width != actual.width || expected.height != actual.height || expected.rgba.size() != actual.rgba.size()) {
        what << "sizes differ: expected " << expected.width << "x" << expected.height << ", actual " << actual.width
             << "x" << actual.height;
    } else {
        int worst = 0, worstAt = -1;
        size_t beyond = 0;
        for (size_t p = 0; p < expected.rgba.size() / 4; ++p) {
            int d = 0;
            for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(int(expected.rgba[p * 4 + k]) - int(actual.rgba[p * 4 + k])));
            beyond += d > tolerance;
            if (d > worst) worst = d, worstAt = int(p);
        }
        if (worst <= tolerance) return ::testing::AssertionSuccess();
        what << beyond << " pixel(s) differ by more than " << tolerance << "/255, by up to " << worst << "/255 at ("
             << worstAt % expected.width << "," << worstAt / expected.width << ")";
    }
    return ::testing::AssertionFailure() << what.str() << "; "
                                         << saveFailedComparison(toImage(expected), toImage(actual), label);
}

std::string Comparison::summary() const {
    std::ostringstream s;
    s << "compared " << compared << " px (" << edges << " edge px excluded, " << jumps
      << " at oracle discontinuities, bounded by their neighbourhood), " << 100.0 * fractionWithin3() << "% within 3/255, max "
      << maxDiff * 255.0 << "/255 at (" << worstX << "," << worstY << ")";
    return s.str();
}

Comparison compareToOracle(const FrameRGBA8& gpu, const OracleImage& o) {
    Comparison c;
    c.expected = toImage(o);
    c.actual = toImage(gpu);
    c.ignored = edgesOf(o);
    // The criterion is on colour: the artifacts' difference must not show alpha either.
    if (c.expected.rgba.size() == c.actual.rgba.size())
        for (size_t i = 3; i < c.actual.rgba.size(); i += 4) c.expected.rgba[i] = c.actual.rgba[i];
    if (gpu.width != o.width || gpu.height != o.height) return c;
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) {
            const size_t i = size_t(y) * o.width + x;
            if (o.edge[i]) {
                ++c.edges;
                continue;
            }

            // Both sides in 8-bit units: the oracle rounded as the UNORM target rounds. Where
            // the oracle gives the range a sampler of the device's precision may give, the
            // distance to that range.
            int units = 0;
            for (int k = 0; k < 3; ++k) {
                auto unitsOf = [](double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
                const int lo = unitsOf(o.low.empty() ? o.color[i][k] : o.low[i][k]);
                const int hi = unitsOf(o.high.empty() ? o.color[i][k] : o.high[i][k]);
                const int g = gpu.rgba[i * 4 + k];
                units = std::max({units, lo - g, g - hi});
            }
            const double diff = units / 255.0;
            // The share within 3/255 is over the object's pixels only (background pixels would
            // dilute it); every non-edge pixel, background included, has the maximum bound.
            if (o.covered[i]) {
                ++c.compared;
                if (units <= 3) ++c.within3;
            }
            double bound = diff;
            if (oracleJump(o, x, y) > 8.0 / 255) {
                // At a discontinuity float rounding may put the sample on either side: the GPU
                // value must lie within what the oracle shows around the pixel.
                ++c.jumps;
                bound = outsideNeighbourhood(gpu, o, x, y);
            }
            if (bound > c.maxDiff) {
                c.maxDiff = bound;
                c.worstX = x;
                c.worstY = y;
            }
        }
    return c;
}

State comparisonState(int model, int w, int h) {
    State s;
    s.model = model;
    s.width = w;
    s.height = h;
    s.showAxes = false;
    s.showLightMarker = false;
    s.anisotropicFiltering = false;  // the oracle samples bilinearly
    return s;
}

}  // namespace tp3::test
