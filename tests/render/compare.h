// GPU image against the CPU oracle, per channel, excluding edge pixels.
#pragma once
#include <string>
#include "reference/oracle.h"
#include "render/headless.h"

namespace tp3::test {

struct Comparison {
    size_t compared = 0;       // object pixels not on an edge
    size_t within3 = 0;        // of those, within 3/255 on every channel
    size_t edges = 0;
    size_t jumps = 0;          // non-edge pixels skipped for the max check (oracle discontinuity)
    double maxDiff = 0;        // worst channel difference on non-edge, non-jump pixels (0..1)
    int worstX = -1, worstY = -1;
    double fractionWithin3() const { return compared ? double(within3) / double(compared) : 0.0; }
    std::string summary() const;
};

// The largest difference (0..1) between the oracle's pixel (x, y) and its 3x3 neighbours, over
// the first channels channels (3: colour; 4: alpha too, for float targets).
double oracleJump(const OracleImage& o, int x, int y, int channels = 3);

// rgba8: the GPU frame. The max check skips pixels where the oracle image itself jumps by more
// than 8/255 to a neighbour (the OpenGL spot's hard edge): there float rounding decides a side.
Comparison compareToOracle(const FrameRGBA8& gpu, const OracleImage& oracle);

// The criterion of the illumination issue: 99.5% within 3/255 and all within 8/255.
inline bool matchesOracle(const Comparison& c) {
    return c.compared > 0 && c.fractionWithin3() >= 0.995 && c.maxDiff <= 8.0 / 255 + 1e-9;
}

// A state for comparisons: only the model (no axes, no light marker), rendered at w x h.
State comparisonState(int model, int w = 600, int h = 400);

// The texture and its mips as the GPU samples them (loaded once).
const std::vector<ImageRGBA8>& textureMips(int texnumero);
// The oracle's image of s (its model, tessellation and texture).
OracleImage oracleOf(const State& s, OracleCull cull = OracleCull::None);
// Transparent texels composited in depth order (renderOracleComposited), with the range a
// sampler of the device's precision may give.
OracleImage compositedOracleOf(const State& s, const VkPhysicalDeviceLimits& limits);

}  // namespace tp3::test
