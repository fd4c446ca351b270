// GPU image against the CPU oracle, per channel, excluding edge pixels; and the assertions of
// the render tests' image comparisons, which leave the images of a failure behind
// (tests/artifacts.h).
#pragma once
#include <gtest/gtest.h>
#include <string>
#include <vector>
#include "io/image.h"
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
    // What was compared, for a failure's artifacts: the oracle rounded as the UNORM target
    // rounds, the GPU frame, and the pixels the comparison skips (the edges).
    ImageRGBA8 expected, actual;
    std::vector<bool> ignored;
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

// matchesOracle as a gtest assertion: on a mismatch, expected.png (the oracle), actual.png (the
// GPU frame) and diff.png are written for the current test, and the message has the summary
// and their folder. label tells apart the comparisons of a test that makes several.
::testing::AssertionResult oracleMatch(const Comparison& c, const std::string& label = "");

// Two frames of the same size, no channel more than tolerance (in 1/255) apart; on a mismatch
// the frames and their difference are written for the current test, as oracleMatch does.
::testing::AssertionResult sameFrame(const FrameRGBA8& expected, const FrameRGBA8& actual, int tolerance,
                                     const std::string& label = "");

// For the comparisons of other kinds (float frames): writes a failure's images for the current
// test and returns the sentence that says where they are.
std::string saveFailedComparison(const ImageRGBA8& expected, const ImageRGBA8& actual, const std::string& label,
                                 const std::vector<bool>* ignored = nullptr);

ImageRGBA8 toImage(const FrameRGBA8& frame);
// Clamped to [0,1] and rounded; NaN (which the comparisons refuse) shows as magenta.
ImageRGBA8 toImage(const FrameRGBA32F& frame);
ImageRGBA8 toImage(const OracleImage& oracle);
std::vector<bool> edgesOf(const OracleImage& oracle);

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
