// Newell's Utah teapot as data: the classic public-domain table of 306 control points and
// 32 bicubic Bézier patches (rim, body, handle, spout, lid and the later-added bottom).
// Coordinates are the original ones: z is up, the bottom sits on z = 0, the lid's top is at
// z = 3.15, the spout points to +x and the handle to -x.
#pragma once
#include <cstdint>

namespace tp3::teapot {

inline constexpr int kPointCount = 306;
inline constexpr int kPatchCount = 32;

// Control points, x y z.
extern const float kPoints[kPointCount][3];

// Sixteen control-point indices per patch, four rows of four, ONE-based as in the published
// table (so it can be compared with it number for number): subtract 1 before indexing kPoints.
extern const uint16_t kPatches[kPatchCount][16];

// The part a patch (zero-based number) belongs to: 0-3 rim, 4-11 body, 12-15 handle,
// 16-19 spout, 20-27 lid, 28-31 bottom.
enum class Part { Rim, Body, Handle, Spout, Lid, Bottom };
Part partOf(int patch);

}  // namespace tp3::teapot
