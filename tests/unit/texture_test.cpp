// The two textures (texture_art.h), their committed PNGs, the loader and the mip chain
// (texture_io.h).
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include "../platform.h"
#include "io/image_io.h"
#include "io/texture_io.h"
#include "scene/shapes.h"
#include "texture_art.h"

namespace tp3 {
namespace {

// The committed files themselves, whatever TP3_TEXTURE_DIR says.
const std::string kDicePng = TP3_SOURCE_DIR "/textures/de.png";
const std::string kBoardPng = TP3_SOURCE_DIR "/textures/echiquier.png";

// Per test and per process, since ctest may run the tests side by side.
std::string tempPath(const std::string& name) {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    return (std::filesystem::path(::testing::TempDir()) /
            ("tp3_texture_" + std::to_string(tp3::test::processId()) + "_" + test + "_" + name))
        .string();
}

std::string readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

int red(const ImageRGBA8& image, int x, int y) {
    return image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
}

// REFERENCE.md: r, g and b all below about 0.1.
bool isBlackTexel(const ImageRGBA8& image, int x, int y) {
    const uint8_t* p = &image.rgba[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
    return p[0] < 25.5 && p[1] < 25.5 && p[2] < 25.5;
}

bool allOpaqueGrey(const ImageRGBA8& image) {
    for (size_t i = 0; i < image.rgba.size(); i += 4)
        if (image.rgba[i + 3] != 255 || image.rgba[i] != image.rgba[i + 1] || image.rgba[i] != image.rgba[i + 2])
            return false;
    return true;
}

// The message of the TextureError that loading path throws ("" if it loads).
std::string loadError(const std::string& path) {
    try {
        loadTexture(path);
    } catch (const TextureError& e) {
        return e.what();
    }
    return "";
}

// ---------------------------------------------------------------- die: pips as components

constexpr int kCells = 3;
const int kLayout[3][3] = {{0, 4, 0}, {2, 1, 5}, {0, 3, 6}};  // as displayed, top to bottom

struct Component {
    double x = 0, y = 0;  // centroid, in cell fractions (y downward, like the rows)
    int area = 0;
    int minX = 1 << 30, maxX = -1, minY = 1 << 30, maxY = -1;
};

// Cell (column, row from the top) of a texel, by its centre.
std::pair<int, int> cellOf(int size, double x, double y) {
    return {int((x + 0.5) * kCells / size), int((y + 0.5) * kCells / size)};
}

// 4-connected components of black texels, found by flood fill.
std::vector<Component> blackComponents(const ImageRGBA8& image) {
    const int w = image.width, h = image.height;
    std::vector<char> seen(size_t(w) * size_t(h), 0);
    std::vector<Component> out;
    for (int y0 = 0; y0 < h; ++y0)
        for (int x0 = 0; x0 < w; ++x0) {
            if (seen[size_t(y0) * w + x0] || !isBlackTexel(image, x0, y0)) continue;
            Component c;
            std::vector<std::pair<int, int>> stack{{x0, y0}};
            seen[size_t(y0) * w + x0] = 1;
            while (!stack.empty()) {
                auto [x, y] = stack.back();
                stack.pop_back();
                c.x += x + 0.5;
                c.y += y + 0.5;
                ++c.area;
                c.minX = std::min(c.minX, x), c.maxX = std::max(c.maxX, x);
                c.minY = std::min(c.minY, y), c.maxY = std::max(c.maxY, y);
                const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
                for (int k = 0; k < 4; ++k) {
                    if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h) continue;
                    char& s = seen[size_t(ny[k]) * w + nx[k]];
                    if (!s && isBlackTexel(image, nx[k], ny[k])) s = 1, stack.push_back({nx[k], ny[k]});
                }
            }
            c.x /= c.area;
            c.y /= c.area;
            out.push_back(c);
        }
    return out;
}

// The pips of each cell, keyed by (column, row), centroids made relative to the cell.
std::map<std::pair<int, int>, std::vector<Component>> pipsByCell(const ImageRGBA8& image) {
    std::map<std::pair<int, int>, std::vector<Component>> cells;
    const double cell = double(image.width) / kCells;
    for (Component c : blackComponents(image)) {
        const auto key = cellOf(image.width, c.x - 0.5, c.y - 0.5);
        c.x = c.x / cell - key.first;
        c.y = c.y / cell - key.second;
        cells[key].push_back(c);
    }
    return cells;
}

class TextureDiceAtlas : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        image_ = new ImageRGBA8(makeDiceAtlas());
        pips_ = new std::map<std::pair<int, int>, std::vector<Component>>(pipsByCell(*image_));
    }
    static void TearDownTestSuite() {
        delete pips_;
        delete image_;
    }
    // The pips of number n, found through the layout.
    static std::vector<Component> pipsOf(int n) {
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 3; ++col)
                if (kLayout[row][col] == n) return (*pips_)[{col, row}];
        return {};
    }
    static ImageRGBA8* image_;
    static std::map<std::pair<int, int>, std::vector<Component>>* pips_;
};
ImageRGBA8* TextureDiceAtlas::image_ = nullptr;
std::map<std::pair<int, int>, std::vector<Component>>* TextureDiceAtlas::pips_ = nullptr;

}  // namespace

// ---------------------------------------------------------------- committed files

TEST(TextureFiles, CommittedFilesDecodeToTheirSizes) {
    const ImageRGBA8 dice = loadTexture(kDicePng), board = loadTexture(kBoardPng);
    EXPECT_EQ(dice.width, 512);
    EXPECT_EQ(dice.height, 512);
    EXPECT_EQ(board.width, 256);
    EXPECT_EQ(board.height, 256);
    EXPECT_TRUE(allOpaqueGrey(dice));  // alpha 255 everywhere, and no colour
    EXPECT_TRUE(allOpaqueGrey(board));
}

TEST(TextureFiles, RegeneratedPixelsMatchCommittedFiles) {
    EXPECT_TRUE(loadTexture(kDicePng).rgba == makeDiceAtlas().rgba);
    EXPECT_TRUE(loadTexture(kBoardPng).rgba == makeCheckerboard().rgba);
}

// Byte for byte: the committed PNGs are exactly tp3-make-textures' output. (If the pixel test
// above passes and this one fails, the PNG encoder (libspng / zlib) changed, not the art.)
TEST(TextureFiles, RegeneratedBytesMatchCommittedFiles) {
    const ImageRGBA8 dice = makeDiceAtlas(), board = makeCheckerboard();
    writePng(tempPath("de.png"), dice.width, dice.height, dice.rgba);
    writePng(tempPath("echiquier.png"), board.width, board.height, board.rgba);
    EXPECT_TRUE(readBytes(tempPath("de.png")) == readBytes(kDicePng)) << "rerun tp3-make-textures";
    EXPECT_TRUE(readBytes(tempPath("echiquier.png")) == readBytes(kBoardPng)) << "rerun tp3-make-textures";
}

TEST(TextureFiles, PathsFollowTheEnvironment) {
    const char* saved = std::getenv("TP3_TEXTURE_DIR");
    const std::string restore = saved ? saved : "";
    tp3::test::unsetEnv("TP3_TEXTURE_DIR");
    EXPECT_EQ(textureDirectory(), TP3_SOURCE_DIR "/textures");
    EXPECT_EQ(texturePath(TextureDice), kDicePng);
    EXPECT_EQ(texturePath(TextureCheckerboard), kBoardPng);
    tp3::test::setEnv("TP3_TEXTURE_DIR", "/elsewhere");
    EXPECT_EQ(texturePath(TextureDice), "/elsewhere/de.png");
    EXPECT_EQ(texturePath(TextureCheckerboard), "/elsewhere/echiquier.png");
    EXPECT_THROW(texturePath(TextureNone), std::invalid_argument);
    if (saved) tp3::test::setEnv("TP3_TEXTURE_DIR", restore.c_str());
    else tp3::test::unsetEnv("TP3_TEXTURE_DIR");
}

// ---------------------------------------------------------------- die

TEST_F(TextureDiceAtlas, EachCellHasItsNumberOfPips) {
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            EXPECT_EQ(((*pips_)[{col, row}].size()), size_t(kLayout[row][col])) << "cell " << col << "," << row;
}

TEST_F(TextureDiceAtlas, BlankCellsAreOpaqueGreyWithoutBlackTexels) {
    const int size = image_->width;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            // Only texels wholly inside a blank cell (the cell edges fall inside texels).
            const auto [col, row] = cellOf(size, x, y);
            if (kLayout[row][col] != 0 || cellOf(size, x - 0.5, y - 0.5) != cellOf(size, x + 0.5, y + 0.5))
                continue;
            ASSERT_EQ(red(*image_, x, y), 128) << x << "," << y;
        }
}

// White faces, framed by a thin grey line that shows the cell edges on the cube.
TEST_F(TextureDiceAtlas, FacesAreWhiteWithAThinGreyBorder) {
    const double cell = image_->width / 3.0;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) {
            if (kLayout[row][col] == 0) continue;
            const int x0 = int(std::ceil(col * cell)), x1 = int((col + 1) * cell) - 1;
            const int yMid = int(row * cell + cell * 0.1);  // a row with no pips
            EXPECT_EQ(red(*image_, x0, yMid), 128) << "left border of " << kLayout[row][col];
            EXPECT_EQ(red(*image_, x1, yMid), 128) << "right border of " << kLayout[row][col];
            for (int x = x0 + 4; x <= x1 - 4; ++x) ASSERT_EQ(red(*image_, x, yMid), 255) << kLayout[row][col];
        }
}

TEST_F(TextureDiceAtlas, PipsAreRoundAndAntiAliased) {
    int edgeTexels = 0;
    for (int i = 0; i < image_->width * image_->height; ++i) {
        const int v = image_->rgba[size_t(i) * 4];
        edgeTexels += v > 0 && v < 128;  // between pip black and the border grey: pip edges only
    }
    EXPECT_GT(edgeTexels, 21 * 40);  // 21 pips, each with a soft rim
    for (const auto& [cell, comps] : *pips_)
        for (const Component& c : comps) {
            const int w = c.maxX - c.minX + 1, h = c.maxY - c.minY + 1;
            EXPECT_LE(std::abs(w - h), 1);
            EXPECT_NEAR(c.area, M_PI * w * h / 4, 0.06 * c.area);  // a disc fills pi/4 of its box
            EXPECT_GE(w, 20);
        }
}

// The cube maps +z 1, -z 6, -x 2, +x 5, +y 4, -y 3 (shapes.h): read each face's number from the
// texture through its texture coordinates, then opposite faces must sum to 7.
TEST_F(TextureDiceAtlas, OppositeFacesOfTheCubeSumToSeven) {
    const Mesh cube = makeCube(1.0f, TextureDice);
    ASSERT_EQ(cube.vertices.size(), 24u);
    std::map<std::tuple<int, int, int>, int> numberByNormal;
    for (size_t f = 0; f < 24; f += 4) {
        glm::vec2 st(0);
        for (size_t k = 0; k < 4; ++k) st += cube.vertices[f + k].texCoord / 4.0f;
        // t = 0 is the bottom row of the displayed image.
        const auto cell = cellOf(image_->width, st.x * image_->width, (1 - st.y) * image_->height);
        const glm::ivec3 n = glm::ivec3(glm::round(cube.vertices[f].normal));
        numberByNormal[{n.x, n.y, n.z}] = int((*pips_)[cell].size());
    }
    const std::map<std::tuple<int, int, int>, int> expected = {
        {{0, 0, 1}, 1}, {{0, 0, -1}, 6}, {{-1, 0, 0}, 2}, {{1, 0, 0}, 5}, {{0, 1, 0}, 4}, {{0, -1, 0}, 3}};
    EXPECT_EQ(numberByNormal, expected);
    for (const auto& [n, number] : numberByNormal) {
        const auto [x, y, z] = n;
        EXPECT_EQ((number + numberByNormal[{-x, -y, -z}]), 7);
    }
}

// Centroids in cell fractions: a real die's layouts, upright as displayed.
TEST_F(TextureDiceAtlas, PipArrangementsAreThoseOfARealDie) {
    auto near = [](const Component& c, double x, double y) { return std::hypot(c.x - x, c.y - y) < 0.02; };
    auto has = [&](const std::vector<Component>& pips, double x, double y) {
        return std::any_of(pips.begin(), pips.end(), [&](const Component& c) { return near(c, x, y); });
    };
    EXPECT_TRUE(has(pipsOf(1), 0.5, 0.5));
    for (int n : {2, 3}) {  // the top-left to bottom-right diagonal
        for (const Component& c : pipsOf(n)) EXPECT_NEAR(c.x, c.y, 0.02) << n;
        EXPECT_TRUE(has(pipsOf(n), 0.25, 0.25) && has(pipsOf(n), 0.75, 0.75)) << n;
    }
    EXPECT_TRUE(has(pipsOf(3), 0.5, 0.5));
    for (int n : {4, 5})
        for (double x : {0.25, 0.75})
            for (double y : {0.25, 0.75}) EXPECT_TRUE(has(pipsOf(n), x, y)) << n;
    EXPECT_TRUE(has(pipsOf(5), 0.5, 0.5));
    for (double x : {0.25, 0.75})  // two columns of three
        for (double y : {0.25, 0.5, 0.75}) EXPECT_TRUE(has(pipsOf(6), x, y)) << x << "," << y;
}

// ---------------------------------------------------------------- checkerboard

TEST(TextureChecker, TopLeftIsBlackAndSquaresAre32Texels) {
    const ImageRGBA8 board = makeCheckerboard();
    ASSERT_EQ(board.width, 256);
    EXPECT_TRUE(isBlackTexel(board, 0, 0));  // the file's first texel (top-left as displayed)
    EXPECT_TRUE(isBlackTexel(board, 31, 0));
    EXPECT_GT(red(board, 32, 0), 229);       // white: above 0.9
    EXPECT_GT(red(board, 0, 255 - 16), 229);  // so the bottom-left square (t = 0) is white
    for (int k = 0; k < 8; ++k)  // 8 squares across and down, pure in their interiors
        for (int j = 0; j < 8; ++j) {
            const int expected = (k + j) % 2 ? 255 : 0;
            for (int d = 2; d < 30; d += 3) {
                ASSERT_EQ(red(board, 32 * k + d, 32 * j + 16), expected) << k << "," << j;
                ASSERT_EQ(red(board, 32 * k + 16, 32 * j + d), expected) << k << "," << j;
            }
        }
}

// Soft edges, but at most two texels wide, and every texel of a black square stays a black
// texel (REFERENCE.md's black / transparent modes see whole squares).
TEST(TextureChecker, EdgesAreSoftButNarrow) {
    const ImageRGBA8 board = makeCheckerboard();
    int soft = 0;
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            const int v = red(board, x, y);
            const bool onEdge = x % 32 == 0 || x % 32 == 31 || y % 32 == 0 || y % 32 == 31;
            if (v != 0 && v != 255) {
                ++soft;
                ASSERT_TRUE(onEdge) << x << "," << y << " = " << v;  // the texels either side only
            }
            if ((x / 32 + y / 32) % 2 == 0) ASSERT_TRUE(isBlackTexel(board, x, y)) << x << "," << y;
            else ASSERT_GT(v, 229) << x << "," << y;
        }
    EXPECT_GT(soft, 1000);
}

// The wrap-around seam is softened like the inner edges, so the board tiles under REPEAT.
TEST(TextureChecker, TilesSeamlessly) {
    const ImageRGBA8 board = makeCheckerboard();
    for (int y = 0; y < 256; ++y) {
        EXPECT_EQ(red(board, 255, y), 255 - red(board, 31, y)) << y;
        EXPECT_EQ(red(board, 0, y), 255 - red(board, 32, y)) << y;
    }
}

// ---------------------------------------------------------------- loader errors

namespace {

uint32_t crc32(const std::string& bytes) {
    uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        crc ^= b;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

std::string bigEndian(uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

// A PNG signature and a valid IHDR chunk, and nothing else: a header and no image.
std::string pngHeader(uint32_t width, uint32_t height, uint8_t colorType) {
    const std::string ihdr = "IHDR" + bigEndian(width) + bigEndian(height) +
                             std::string{char(8), char(colorType), 0, 0, 0};
    return std::string("\x89PNG\r\n\x1a\n", 8) + bigEndian(13) + ihdr + bigEndian(crc32(ihdr));
}

void expectError(const std::string& path, const std::string& reason) {
    const std::string message = loadError(path);
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(reason), std::string::npos) << message;
}

}  // namespace

TEST(TextureLoader, MissingFile) { expectError(tempPath("absent.png"), "No such file or directory"); }

TEST(TextureLoader, Directory) { expectError(::testing::TempDir(), "Is a directory"); }

TEST(TextureLoader, EmptyFile) {
    writeBytes(tempPath("empty.png"), "");
    expectError(tempPath("empty.png"), "empty file");
}

TEST(TextureLoader, TruncatedPng) {
    writeBytes(tempPath("truncated.png"), readBytes(kDicePng).substr(0, 100));
    expectError(tempPath("truncated.png"), "cannot decode");
}

TEST(TextureLoader, TextFile) {
    writeBytes(tempPath("notes.png"), "This is not a picture.\n");
    expectError(tempPath("notes.png"), "not a readable image");
}

// 100000x100000 RGBA: refused from the header, like any side beyond the limit (stb_image, the
// decoder before libspng, refused this one itself, as "not a readable image").
TEST(TextureLoader, HugeHeader) {
    writeBytes(tempPath("huge.png"), pngHeader(100000, 100000, 6));
    expectError(tempPath("huge.png"), "100000x100000, each side must be in 1..16384");
}

// 20000x20000 grey: libspng's image limits refuse it from the header, before decoding.
TEST(TextureLoader, SideBeyondTheLimit) {
    writeBytes(tempPath("wide.png"), pngHeader(20000, 20000, 0));
    expectError(tempPath("wide.png"), "20000x20000, each side must be in 1..16384");
}

TEST(TextureLoader, ZeroSide) {
    writeBytes(tempPath("zero.png"), pngHeader(0, 64, 6));
    expectError(tempPath("zero.png"), "not a readable image");
}

// Found by fuzz_texture: an IDAT that claims up to 2^31-1 bytes made stb_image allocate that
// much before reading it. libspng reads the chunk from the file's bytes as they come, and
// refuses a length beyond the PNG specification's 2^31-1.
TEST(TextureLoader, ChunkLongerThanTheFile) {
    const std::string idat = "IDAT" + std::string(16, '\0');
    writeBytes(tempPath("forged.png"), pngHeader(64, 64, 6) + bigEndian(0x7fff0000u) + idat);
    expectError(tempPath("forged.png"), "cannot decode (truncated or corrupt data): the file ends before the PNG does");
    writeBytes(tempPath("forged.png"), pngHeader(64, 64, 6) + bigEndian(2300000000u) + idat);
    expectError(tempPath("forged.png"), "cannot decode (truncated or corrupt data): chunk exceeds maximum standard length");
}

// A chunk header at the very end, with neither data nor CRC.
TEST(TextureLoader, ChunkHeaderAtTheEnd) {
    writeBytes(tempPath("cut.png"), pngHeader(64, 64, 6) + bigEndian(100) + "IDAT");
    expectError(tempPath("cut.png"), "cannot decode (truncated or corrupt data): the file ends before the PNG does");
}

// Every row is there, the end is not: the chunks after the image are read through IEND.
TEST(TextureLoader, NoEndChunk) {
    std::string dice = readBytes(kDicePng);
    dice.resize(dice.size() - 12);  // IEND is the last 12 bytes
    writeBytes(tempPath("no_iend.png"), dice);
    expectError(tempPath("no_iend.png"), "cannot decode (truncated or corrupt data): the file ends before the PNG does");
}

TEST(TextureLoader, NonPowerOfTwoRoundTrips) {
    ImageRGBA8 image{3, 5, {}};
    for (int i = 0; i < 3 * 5 * 4; ++i) image.rgba.push_back(uint8_t(i * 17));
    writePng(tempPath("odd.png"), image.width, image.height, image.rgba);
    const ImageRGBA8 back = loadTexture(tempPath("odd.png"));
    EXPECT_EQ(back.width, 3);
    EXPECT_EQ(back.height, 5);
    EXPECT_TRUE(back.rgba == image.rgba);
}

// ---------------------------------------------------------------- mip chain

TEST(TextureMips, DiceChainHasTenLevelsDownToOneTexel) {
    const std::vector<ImageRGBA8> chain = buildMipChain(makeDiceAtlas());
    ASSERT_EQ(chain.size(), 10u);
    for (size_t i = 0; i < chain.size(); ++i) {
        EXPECT_EQ(chain[i].width, 512 >> i);
        EXPECT_EQ(chain[i].height, 512 >> i);
        EXPECT_EQ(chain[i].rgba.size(), size_t(chain[i].width) * chain[i].height * 4);
    }
    EXPECT_TRUE(chain[0].rgba == makeDiceAtlas().rgba);
    EXPECT_EQ(chain.back().rgba[3], 255);  // alpha stays opaque
}

TEST(TextureMips, TwoByTwoCheckerAveragesToGrey) {
    const ImageRGBA8 checker{2, 2, {0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 255}};
    const std::vector<ImageRGBA8> chain = buildMipChain(checker);
    ASSERT_EQ(chain.size(), 2u);
    ASSERT_EQ(chain[1].width, 1);
    ASSERT_EQ(chain[1].height, 1);
    for (int c = 0; c < 3; ++c) {
        EXPECT_GE(chain[1].rgba[c], 127);
        EXPECT_LE(chain[1].rgba[c], 128);
    }
    EXPECT_EQ(chain[1].rgba[3], 255);
}

// Vulkan's sizes (halved, rounded down, at least 1), odd sides clamping the filter.
TEST(TextureMips, OddAndOblongSizes) {
    ImageRGBA8 image{5, 3, std::vector<uint8_t>(5 * 3 * 4, 200)};
    std::vector<ImageRGBA8> chain = buildMipChain(image);
    ASSERT_EQ(chain.size(), 3u);
    EXPECT_EQ(std::make_pair(chain[1].width, chain[1].height), std::make_pair(2, 1));
    EXPECT_EQ(std::make_pair(chain[2].width, chain[2].height), std::make_pair(1, 1));
    for (const ImageRGBA8& level : chain)
        for (uint8_t v : level.rgba) ASSERT_EQ(v, 200);  // a uniform image stays uniform
    chain = buildMipChain(ImageRGBA8{1, 8, std::vector<uint8_t>(8 * 4, 9)});
    ASSERT_EQ(chain.size(), 4u);
    EXPECT_EQ(std::make_pair(chain[3].width, chain[3].height), std::make_pair(1, 1));
    EXPECT_THROW(buildMipChain(ImageRGBA8{}), std::invalid_argument);
}

}  // namespace tp3
