#include "compare.h"
#include <algorithm>
#include <cmath>
#include <sstream>

namespace tp3::test {
namespace {

double oracleJump(const OracleImage& o, int x, int y) {
    const glm::dvec4 c = o.color[size_t(y) * o.width + x];
    double jump = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= o.width || ny >= o.height) continue;
            const glm::dvec4 d = glm::abs(o.color[size_t(ny) * o.width + nx] - c);
            jump = std::max({jump, d.r, d.g, d.b});
        }
    return jump;
}

}  // namespace

std::string Comparison::summary() const {
    std::ostringstream s;
    s << "compared " << compared << " px (" << edges << " edge px excluded, " << jumps
      << " at oracle discontinuities), " << 100.0 * fractionWithin3() << "% within 3/255, max "
      << maxDiff * 255.0 << "/255 at (" << worstX << "," << worstY << ")";
    return s.str();
}

Comparison compareToOracle(const FrameRGBA8& gpu, const OracleImage& o) {
    Comparison c;
    if (gpu.width != o.width || gpu.height != o.height) return c;
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) {
            const size_t i = size_t(y) * o.width + x;
            if (o.edge[i]) {
                ++c.edges;
                continue;
            }
            ++c.compared;
            // Both sides in 8-bit units: the oracle rounded as the UNORM target rounds.
            int units = 0;
            for (int k = 0; k < 3; ++k) {
                const int want = int(std::lround(std::clamp(o.color[i][k], 0.0, 1.0) * 255.0));
                units = std::max(units, std::abs(int(gpu.rgba[i * 4 + k]) - want));
            }
            const double diff = units / 255.0;
            if (units <= 3) ++c.within3;
            if (oracleJump(o, x, y) > 8.0 / 255) {
                ++c.jumps;
                continue;
            }
            if (diff > c.maxDiff) {
                c.maxDiff = diff;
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
