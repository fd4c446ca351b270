#include "bench/accuracy/error.h"
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace tp3::bench {
namespace {

uint8_t to8(double v) { return uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

// Sums for one class of pixels: squared channel errors, a histogram of worst channels.
struct Accumulator {
    uint64_t pixels = 0, over3 = 0;
    double squares = 0.0;
    std::array<uint64_t, 256> histogram{};

    void add(int worst, double pixelSquares) {
        ++pixels;
        squares += pixelSquares;
        over3 += worst > 3;
        ++histogram[size_t(worst)];
    }
    double rmse() const { return pixels ? std::sqrt(squares / (3.0 * double(pixels))) : 0.0; }
    double over3Share() const { return pixels ? double(over3) / double(pixels) : 0.0; }
    int quantile(double q) const {
        const double target = q * double(pixels);
        uint64_t seen = 0;
        for (int v = 0; v < 256; ++v)
            if ((seen += histogram[size_t(v)]) >= target && seen > 0) return v;
        return 0;
    }
    int max() const {
        for (int v = 255; v > 0; --v)
            if (histogram[size_t(v)]) return v;
        return 0;
    }
};

// The worst channel's difference and the sum of the squared ones.
int difference(const uint8_t* got, const uint8_t* want, double& squares) {
    int worst = 0;
    squares = 0.0;
    for (int k = 0; k < 3; ++k) {
        const int d = std::abs(int(got[k]) - int(want[k]));
        squares += double(d) * d;
        worst = std::max(worst, d);
    }
    return worst;
}

}  // namespace

Reference makeReference(const State& s, const ExactGeometry& g, const std::vector<uint8_t>& silhouette) {
    const std::vector<glm::dvec4> colour = shadeExact(s, g);
    Reference r{g.width, g.height, std::vector<uint8_t>(colour.size() * 3), g.covered, silhouette};
    for (size_t i = 0; i < colour.size(); ++i)
        for (int k = 0; k < 3; ++k) r.rgb[i * 3 + size_t(k)] = to8(colour[i][k]);
    return r;
}

ErrorStats measureError(const FrameRGBA8& frame, const Reference& ref, const glm::vec4& background,
                        std::vector<uint8_t>* map) {
    if (frame.width != ref.width || frame.height != ref.height)
        throw std::logic_error("measureError: the frame and the reference differ in size");
    const uint8_t bg[3] = {to8(background.r), to8(background.g), to8(background.b)};
    Accumulator interior, silhouette;
    if (map) map->assign(ref.covered.size(), 0);
    for (size_t i = 0; i < ref.covered.size(); ++i) {
        const uint8_t* got = &frame.rgba[i * 4];
        const bool drawn = got[0] != bg[0] || got[1] != bg[1] || got[2] != bg[2];
        const bool onSilhouette = ref.silhouette[i] || drawn != bool(ref.covered[i]);
        double squares = 0.0;
        const int worst = difference(got, &ref.rgb[i * 3], squares);
        if (map) (*map)[i] = uint8_t(worst);
        if (onSilhouette) silhouette.add(worst, squares);
        else if (drawn) interior.add(worst, squares);  // background far from the model: not counted
    }
    ErrorStats e;
    e.interiorPixels = interior.pixels;
    e.rmse = interior.rmse();
    e.maxError = interior.max();
    e.p99Error = interior.quantile(0.99);
    e.over3Share = interior.over3Share();
    e.silhouettePixels = silhouette.pixels;
    e.silhouetteRmse = silhouette.rmse();
    e.silhouetteOver3Share = silhouette.over3Share();
    return e;
}

}  // namespace tp3::bench
