// The texture loader's decoding by libspng (texture_io.cpp): interlaced images put back in
// place, transparency applied, every CRC checked, compressed chunks bounded. The PNGs are built
// here byte by byte (deflate by hand, no zlib), so each test shows exactly what the file holds.
#include <gtest/gtest.h>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include "../platform.h"
#include "io/texture_io.h"

namespace tp3 {
namespace {

uint32_t crc32(const std::string& bytes) {
    uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        crc ^= b;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

uint32_t adler32(const std::string& bytes) {
    uint32_t a = 1, b = 0;
    for (unsigned char c : bytes) {
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    return b << 16 | a;
}

std::string bigEndian(uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }

std::string chunk(const std::string& type, const std::string& data) {
    return bigEndian(uint32_t(data.size())) + type + data + bigEndian(crc32(type + data));
}

const std::string kSignature("\x89PNG\r\n\x1a\n", 8);

std::string ihdr(uint32_t width, uint32_t height, int colorType, bool interlaced) {
    return chunk("IHDR", bigEndian(width) + bigEndian(height) +
                             std::string{char(8), char(colorType), 0, 0, char(interlaced ? 1 : 0)});
}

// A zlib stream of stored (uncompressed) deflate blocks.
std::string zlibStored(const std::string& data) {
    std::string z = "\x78\x01";
    size_t at = 0;
    do {
        const size_t n = std::min<size_t>(65535, data.size() - at);
        const bool last = at + n == data.size();
        z += char(last ? 1 : 0);
        z += {char(n & 0xff), char(n >> 8), char(~n & 0xff), char((~n >> 8) & 0xff)};
        z += data.substr(at, n);
        at += n;
    } while (at < data.size());
    return z + bigEndian(adler32(data));
}

// A zlib stream of one fixed-Huffman block: 'x', then `copies` back-references of 258 bytes at
// distance 1: 13 bits for every 258 bytes inflated.
std::string zlibRepeatedX(int copies) {
    std::string out;
    uint32_t buffer = 0;
    int bits = 0;
    auto put = [&](uint32_t value, int n) {  // deflate packs bits from the least significant
        for (int i = 0; i < n; ++i) {
            buffer |= ((value >> i) & 1u) << bits;
            if (++bits == 8) {
                out += char(buffer);
                buffer = 0;
                bits = 0;
            }
        }
    };
    auto huffman = [&](uint32_t code, int n) {  // Huffman codes go most significant bit first
        for (int i = n - 1; i >= 0; --i) put((code >> i) & 1u, 1);
    };
    put(1, 1);                 // final block
    put(1, 2);                 // fixed Huffman codes
    huffman(0x30 + 'x', 8);    // literal 'x'
    for (int i = 0; i < copies; ++i) {
        huffman(0xC0 + 5, 8);  // length code 285: 258 bytes
        huffman(0, 5);         // distance code 0: 1 byte back
    }
    huffman(0, 7);  // end of block
    if (bits) out += char(buffer);
    return "\x78\x01" + out + bigEndian(adler32(std::string(1 + size_t(copies) * 258, 'x')));
}

// RGBA8 pixel (x, y) of the test image: every byte different from its neighbours'.
uint8_t sample(int x, int y, int c) { return uint8_t(x * 17 + y * 59 + c * 83 + 7); }

std::string scanline(int y, int x0, int dx, int width) {
    std::string row(1, '\0');  // filter: none
    for (int x = x0; x < width; x += dx)
        for (int c = 0; c < 4; ++c) row += char(sample(x, y, c));
    return row;
}

// Raw IDAT data: the seven Adam7 passes one after the other, or the rows in order.
std::string imageData(int width, int height, bool interlaced) {
    std::string raw;
    if (!interlaced) {
        for (int y = 0; y < height; ++y) raw += scanline(y, 0, 1, width);
        return raw;
    }
    struct Pass {
        int x0, y0, dx, dy;
    };
    const Pass passes[7] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                            {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
    for (const Pass& p : passes) {
        if (p.x0 >= width) continue;  // an empty pass has no rows at all
        for (int y = p.y0; y < height; y += p.dy) raw += scanline(y, p.x0, p.dx, width);
    }
    return raw;
}

std::string rgbaPng(int width, int height, bool interlaced, const std::string& extraChunks = "") {
    return kSignature + ihdr(uint32_t(width), uint32_t(height), 6, interlaced) + extraChunks +
           chunk("IDAT", zlibStored(imageData(width, height, interlaced))) + chunk("IEND", "");
}

std::string tempPath(const std::string& name) {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    return (std::filesystem::path(::testing::TempDir()) /
            ("tp3_png_" + std::to_string(tp3::test::processId()) + "_" + test + "_" + name))
        .string();
}

ImageRGBA8 loadBytes(const std::string& name, const std::string& bytes) {
    const std::string path = tempPath(name);
    std::ofstream(path, std::ios::binary) << bytes;
    ImageRGBA8 image;
    try {
        image = loadTexture(path);
    } catch (...) {
        std::filesystem::remove(path);
        throw;
    }
    std::filesystem::remove(path);
    return image;
}

std::string errorOf(const std::string& name, const std::string& bytes) {
    try {
        loadBytes(name, bytes);
    } catch (const TextureError& e) {
        return e.what();
    }
    return "";
}

void expectTestImage(const ImageRGBA8& image, int width, int height) {
    ASSERT_EQ(image.width, width);
    ASSERT_EQ(image.height, height);
    ASSERT_EQ(image.rgba.size(), size_t(width) * size_t(height) * 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c)
                ASSERT_EQ(image.rgba[(size_t(y) * size_t(width) + size_t(x)) * 4 + size_t(c)], sample(x, y, c))
                    << x << "," << y << " channel " << c;
}

TEST(PngDecode, RowsInOrder) { expectTestImage(loadBytes("plain.png", rgbaPng(13, 11, false)), 13, 11); }

// Adam7 sizes where some passes are empty or one pixel wide, and rows are visited out of order.
TEST(PngDecode, InterlacedRowsGoBackInPlace) {
    for (const auto& [w, h] : {std::pair{13, 11}, {1, 1}, {3, 2}, {1, 9}, {9, 1}, {64, 3}}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        expectTestImage(loadBytes("adam7.png", rgbaPng(w, h, true)), w, h);
    }
}

// Grey with a tRNS chunk: the transparent grey level gets alpha 0, the others 255.
TEST(PngDecode, TransparencyIsApplied) {
    const std::string rows = std::string("\0\x10\x80", 3) + std::string("\0\x80\xff", 3);
    const std::string png = kSignature + ihdr(2, 2, 0, false) + chunk("tRNS", std::string("\0\x80", 2)) +
                            chunk("IDAT", zlibStored(rows)) + chunk("IEND", "");
    const ImageRGBA8 image = loadBytes("trns.png", png);
    ASSERT_EQ(image.rgba.size(), 16u);
    EXPECT_EQ(image.rgba[3], 255);   // 0x10
    EXPECT_EQ(image.rgba[7], 0);     // 0x80, the transparent level
    EXPECT_EQ(image.rgba[4], 0x80);  // its grey stays
    EXPECT_EQ(image.rgba[15], 255);  // 0xff
}

// A chunk whose CRC does not match its bytes: refused, critical chunk or not (libspng would skip
// a damaged ancillary chunk by default; a damaged file is refused whole).
TEST(PngDecode, EveryCrcIsChecked) {
    std::string png = rgbaPng(4, 4, false);
    const size_t iend = png.find("IEND");
    png[iend - 5] ^= 0x01;  // the IDAT's CRC (before IEND's length): its data, zlib's checksum too, intact
    const std::string e = errorOf("idat_crc.png", png);
    EXPECT_NE(e.find("cannot decode (truncated or corrupt data): invalid chunk checksum"), std::string::npos) << e;

    std::string text = rgbaPng(4, 4, false, chunk("tEXt", std::string("Comment\0hello", 13)));
    text[text.find("hello")] ^= 0x20;
    EXPECT_NE(errorOf("text_crc.png", text).find("invalid chunk checksum"), std::string::npos);
    // The same chunk intact loads.
    expectTestImage(loadBytes("text.png", rgbaPng(4, 4, false, chunk("tEXt", std::string("Comment\0hello", 13)))), 4, 4);
}

// A 13 kB zTXt chunk that inflates to 2 MiB: beyond the chunk limit, refused without inflating
// it all. One that inflates to 64 kB is within it.
TEST(PngDecode, CompressedChunksAreBounded) {
    const std::string bomb = chunk("zTXt", std::string("Comment\0\0", 9) + zlibRepeatedX(8128));
    ASSERT_LT(bomb.size(), 14000u);
    const std::string e = errorOf("bomb.png", rgbaPng(4, 4, false, bomb));
    EXPECT_NE(e.find("cannot decode (truncated or corrupt data): a compressed chunk inflates beyond 1 MiB"),
              std::string::npos)
        << e;
    const std::string small = chunk("zTXt", std::string("Comment\0\0", 9) + zlibRepeatedX(254));
    expectTestImage(loadBytes("small_ztxt.png", rgbaPng(4, 4, false, small)), 4, 4);
}

// The header promises 16384x16384 and nothing follows: refused at the first row.
TEST(PngDecode, HeaderWithoutDataIsTruncated) {
    const std::string png = kSignature + ihdr(16384, 16384, 6, false) + chunk("IDAT", zlibStored("")) + chunk("IEND", "");
    EXPECT_NE(errorOf("header_only.png", png).find("cannot decode (truncated or corrupt data)"), std::string::npos);
}

}  // namespace
}  // namespace tp3
