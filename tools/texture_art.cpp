#include "texture_art.h"
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

// Everything below is integer arithmetic on a fixed supersampling grid, so the images are the
// same on every compiler and machine (no floating point that could be contracted or rounded
// differently), and tools/make_textures.cpp reproduces the committed PNGs byte for byte.

namespace tp3 {
namespace {

constexpr uint8_t kGrey = 128;  // blank cells and the face borders

ImageRGBA8 blankImage(int size) {
    ImageRGBA8 image;
    image.width = image.height = size;
    image.rgba.assign(size_t(size) * size_t(size) * 4, 255);  // alpha 255 everywhere
    return image;
}

void setGrey(ImageRGBA8& image, int x, int y, uint8_t value) {
    uint8_t* p = &image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
    p[0] = p[1] = p[2] = value;
}

// ---------------------------------------------------------------- die

constexpr int kDiceSize = 512;
constexpr int kDiceSub = 4;  // 4x4 samples per pixel
// Sample coordinates are in units of 1/(2*kDiceSub) px, so sample centres are odd integers,
// and times 3 they split exactly into cells of kCellUnits (a cell is 512/3 px, not a whole number).
constexpr int64_t kCellUnits = 2 * kDiceSub * kDiceSize;
constexpr int64_t kBorder = 48;      // 2 px (one pixel is 3 * 2 * kDiceSub = 24 cell units)
constexpr int64_t kPipRadius = 368;  // 0.09 of the cell, about 15 px
constexpr int64_t kLow = kCellUnits / 4, kMid = kCellUnits / 2, kHigh = 3 * kCellUnits / 4;

// As displayed, top to bottom; 0 = blank. Must match dieCell() in shapes.cpp.
constexpr int kDieLayout[3][3] = {{0, 4, 0}, {2, 1, 5}, {0, 3, 6}};

struct Pip {
    int64_t u, v;  // centre in cell units, v downward like the image rows
};

// A real die's layouts, upright as displayed: 2 and 3 on the top-left to bottom-right
// diagonal, 6 as two columns of three.
std::vector<Pip> pipsOf(int number) {
    const Pip c{kMid, kMid}, tl{kLow, kLow}, tr{kHigh, kLow}, bl{kLow, kHigh}, br{kHigh, kHigh};
    switch (number) {
        case 1: return {c};
        case 2: return {tl, br};
        case 3: return {tl, c, br};
        case 4: return {tl, tr, bl, br};
        case 5: return {tl, tr, c, bl, br};
        case 6: return {tl, {kLow, kMid}, bl, tr, {kHigh, kMid}, br};
        default: return {};
    }
}

// Grey level of one sample at (u, v) inside the cell of the given number.
int faceSample(int number, const std::vector<Pip>& pips, int64_t u, int64_t v) {
    if (number == 0) return kGrey;
    if (u < kBorder || v < kBorder || u >= kCellUnits - kBorder || v >= kCellUnits - kBorder)
        return kGrey;  // the thin line that shows the cell's edge on the cube
    for (const Pip& p : pips)
        if ((u - p.u) * (u - p.u) + (v - p.v) * (v - p.v) <= kPipRadius * kPipRadius) return 0;
    return 255;
}

// Box-filtered coverage: the mean of the pixel's 4x4 samples, each in whatever cell it falls.
uint8_t dicePixel(const std::array<std::vector<Pip>, 7>& pips, int x, int y) {
    int sum = 0;
    for (int j = 0; j < kDiceSub; ++j) {
        const int64_t sy = 3 * (2 * kDiceSub * y + 2 * j + 1);
        const int row = int(sy / kCellUnits);
        for (int i = 0; i < kDiceSub; ++i) {
            const int64_t sx = 3 * (2 * kDiceSub * x + 2 * i + 1);
            const int col = int(sx / kCellUnits);
            const int number = kDieLayout[row][col];
            sum += faceSample(number, pips[number], sx - col * kCellUnits, sy - row * kCellUnits);
        }
    }
    constexpr int n = kDiceSub * kDiceSub;
    return uint8_t((sum + n / 2) / n);
}

// ---------------------------------------------------------------- checkerboard

constexpr int kBoardSize = 256;
constexpr int kSquare = 32;
// Each pixel is sampled on a grid of kBoardSub x kBoardSub steps, widened by one step on each
// side: a box filter 10% wider than the pixel, which gives the texels beside an edge a little
// of the other colour while those of a black square stay below 0.1 (even at square corners).
constexpr int kBoardSub = 20;
constexpr int kBoardTaps = kBoardSub + 2;
// Units of 1/(2*kBoardSub) px, so sample centres are integers.
constexpr int kUnitsPerPixel = 2 * kBoardSub;
constexpr int kBoardUnits = kBoardSize * kUnitsPerPixel;

// Square index (0..7) of the k-th sample of pixel p along one axis, wrapping around the image
// so the edge across the seam is softened like the others and the board tiles seamlessly.
int squareOf(int p, int k) {
    const int units = kUnitsPerPixel * p - 1 + 2 * k;
    return ((units + kBoardUnits) % kBoardUnits) / (kSquare * kUnitsPerPixel);
}

uint8_t boardPixel(int x, int y) {
    int white = 0;
    for (int j = 0; j < kBoardTaps; ++j)
        for (int i = 0; i < kBoardTaps; ++i) white += (squareOf(x, i) + squareOf(y, j)) % 2;
    constexpr int n = kBoardTaps * kBoardTaps;
    return uint8_t((255 * white * 2 + n) / (2 * n));  // rounded to nearest
}

}  // namespace

ImageRGBA8 makeDiceAtlas() {
    std::array<std::vector<Pip>, 7> pips;
    for (int number = 1; number <= 6; ++number) pips[number] = pipsOf(number);
    ImageRGBA8 image = blankImage(kDiceSize);
    for (int y = 0; y < kDiceSize; ++y)
        for (int x = 0; x < kDiceSize; ++x) setGrey(image, x, y, dicePixel(pips, x, y));
    return image;
}

ImageRGBA8 makeCheckerboard() {
    ImageRGBA8 image = blankImage(kBoardSize);
    for (int y = 0; y < kBoardSize; ++y)
        for (int x = 0; x < kBoardSize; ++x) setGrey(image, x, y, boardPixel(x, y));
    return image;
}

}  // namespace tp3
