#include "float_compare.h"
#include <algorithm>
#include <cmath>
#include <limits>

namespace tp3::test {

void scanValues(const FrameRGBA32F& f, FloatComparison& c) {
    for (size_t i = 0; i < f.rgba.size(); i += 4) {
        bool bad = false;
        for (int k = 0; k < 4; ++k) {
            const float v = f.rgba[i + k];
            const bool finite = std::isfinite(v), inRange = v >= 0.0f && v <= 1.0f;
            c.nonFinite += !finite;
            c.outOfRange += finite && !inRange;
            bad = bad || !finite || !inRange;
        }
        if (bad && c.firstBadX < 0) {
            c.firstBadX = int(i / 4 % size_t(f.width));
            c.firstBadY = int(i / 4 / size_t(f.width));
            c.firstBad = glm::dvec4(f.rgba[i], f.rgba[i + 1], f.rgba[i + 2], f.rgba[i + 3]);
        }
    }
}

FloatComparison compareFloat(const FrameRGBA32F& gpu, const OracleImage& o) {
    FloatComparison c;
    scanValues(gpu, c);
    if (gpu.width != o.width || gpu.height != o.height) return c;
    for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x) {
            const size_t i = size_t(y) * o.width + x;
            if (o.edge[i]) {
                ++c.edges;
                continue;
            }
            ++c.compared;
            const glm::dvec4& want = o.color[i];
            if (!std::isfinite(want.r + want.g + want.b + want.a)) {
                ++c.oracleNonFinite;
                continue;
            }
            const glm::dvec4 g(gpu.rgba[i * 4], gpu.rgba[i * 4 + 1], gpu.rgba[i * 4 + 2],
                               gpu.rgba[i * 4 + 3]);
            double diff = 0;
            for (int k = 0; k < 4; ++k)
                diff = std::isfinite(g[k]) ? std::max(diff, std::abs(g[k] - o.color[i][k]))
                                           : std::numeric_limits<double>::infinity();
            if (diff > kTolerance) ++c.beyond;
            if (std::isfinite(diff) && oracleJump(o, x, y, 4) > kJump) {
                ++c.jumps;
                continue;
            }
            if (diff > c.maxDiff) {
                c.maxDiff = diff;
                c.worstX = x;
                c.worstY = y;
                c.gpuAtWorst = g;
                c.oracleAtWorst = o.color[i];
            }
        }
    return c;
}

}  // namespace tp3::test
