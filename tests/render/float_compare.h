// A 32-bit float frame against the oracle (stability_test.cpp): every value finite and in
// [0,1], and within 3/255 of the oracle off the silhouette and off the oracle's own jumps.
#pragma once
#include <cstddef>
#include <sstream>
#include <string>
#include <glm/glm.hpp>
#include "compare.h"
#include "reference/oracle.h"
#include "render/headless.h"

namespace tp3::test {

constexpr double kTolerance = 3.0 / 255;
constexpr double kJump = 8.0 / 255;  // an oracle discontinuity: float rounding picks a side

struct FloatComparison {
    size_t nonFinite = 0, outOfRange = 0;  // over every pixel and channel
    size_t oracleNonFinite = 0;            // the oracle's own guards failed
    size_t compared = 0, edges = 0, jumps = 0, beyond = 0;
    double maxDiff = 0;  // on compared pixels off the oracle's discontinuities
    int worstX = -1, worstY = -1;
    glm::dvec4 gpuAtWorst{0}, oracleAtWorst{0};
    int firstBadX = -1, firstBadY = -1;
    glm::dvec4 firstBad{0};

    bool ok(size_t minCompared) const {
        return nonFinite == 0 && outOfRange == 0 && oracleNonFinite == 0 &&
               compared >= minCompared && maxDiff <= kTolerance;
    }
    std::string summary() const {
        std::ostringstream s;
        s << nonFinite << " non-finite and " << outOfRange << " out-of-range values";
        if (oracleNonFinite) s << ", " << oracleNonFinite << " non-finite oracle pixels";
        if (firstBadX >= 0)
            s << " (first at " << firstBadX << "," << firstBadY << ": " << firstBad.r << " "
              << firstBad.g << " " << firstBad.b << " " << firstBad.a << ")";
        s << "; compared " << compared << " px (" << edges << " edge, " << jumps
          << " at oracle jumps excluded), " << beyond << " beyond 3/255, max " << maxDiff * 255
          << "/255";
        if (worstX >= 0)
            s << " at " << worstX << "," << worstY << " gpu (" << gpuAtWorst.r << " "
              << gpuAtWorst.g << " " << gpuAtWorst.b << " " << gpuAtWorst.a << ") oracle ("
              << oracleAtWorst.r << " " << oracleAtWorst.g << " " << oracleAtWorst.b << " "
              << oracleAtWorst.a << ")";
        return s.str();
    }
};

// Non-finite or out-of-range values anywhere in a frame.
void scanValues(const FrameRGBA32F& f, FloatComparison& c);
FloatComparison compareFloat(const FrameRGBA32F& gpu, const OracleImage& o);

}  // namespace tp3::test
