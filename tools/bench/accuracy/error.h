// The error of a rendered frame against the exact reference, in 8-bit units.
#pragma once
#include <cstdint>
#include <vector>
#include "reference/exact.h"
#include "render/headless.h"
#include "scene/state.h"

namespace tp3::bench {

// The exact image as an 8-bit target would hold it (what a perfect renderer writes), and
// where its silhouette is.
struct Reference {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;         // 3 bytes a pixel, rounded
    std::vector<uint8_t> covered;     // the exact coverage
    std::vector<uint8_t> silhouette;  // exactSilhouette
};

Reference makeReference(const State& s, const ExactGeometry& g, const std::vector<uint8_t>& silhouette);

struct ErrorStats {
    // Surface pixels where the exact and the rendered coverage agree and no neighbour's exact
    // coverage differs: the shading error. (The background away from the model, always
    // right, is not counted, so the model's size does not dilute the numbers.)
    uint64_t interiorPixels = 0;
    double rmse = 0.0;        // over the three channels of those pixels
    int maxError = 0;         // worst channel
    int p99Error = 0;         // the 99th percentile of the per-pixel worst channel
    double over3Share = 0.0;  // share of pixels whose worst channel is off by more than 3
    // The rest: one sample per pixel decides surface or background, so the error there is the
    // silhouette's, not the shading's.
    uint64_t silhouettePixels = 0;
    double silhouetteRmse = 0.0;
    double silhouetteOver3Share = 0.0;
};

// map, when given, receives |render - exact| per pixel (the worst channel, 8-bit units).
// A rendered pixel is background where it holds the background's 8-bit colour exactly: the
// untextured material's red and blue always match, the background's (0.4, 0.2, 0) do not.
ErrorStats measureError(const FrameRGBA8& frame, const Reference& ref, const glm::vec4& background,
                        std::vector<uint8_t>* map = nullptr);

}  // namespace tp3::bench
