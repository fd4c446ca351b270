#include "io/texture_io.h"
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <spng.h>
#include "io/program_files.h"

namespace tp3 {
namespace {

// What libspng may inflate for the compressed ancillary chunks (zTXt, iTXt, iCCP), one and all:
// 10 kB of zTXt inflates to 10 MB, so without a bound a small file could claim gigabytes. The
// textures carry none; 1 MiB leaves room for an ICC profile. Beyond it the file is refused.
constexpr size_t kMaxChunkBytes = size_t(1) << 20;
constexpr size_t kMaxChunkCacheBytes = size_t(8) << 20;

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
    throw TextureError(path + ": " + reason);
}

// The whole file, read before decoding so libspng only sees memory (one error path).
std::vector<unsigned char> readFile(const std::string& path) {
    // Said before opening: Linux opens a folder and fails the read (EISDIR), Windows refuses to
    // open it (EACCES, "Permission denied"); the message is Linux's everywhere.
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail(path, "cannot read: Is a directory");
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), std::fclose);
    if (!file) fail(path, std::string("cannot open: ") + std::strerror(errno));
    std::vector<unsigned char> bytes;
    unsigned char chunk[65536];
    size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, file.get())) > 0) bytes.insert(bytes.end(), chunk, chunk + n);
    if (std::ferror(file.get())) fail(path, std::string("cannot read: ") + std::strerror(errno));
    if (bytes.empty()) fail(path, "empty file");
    return bytes;
}

uint32_t bigEndian32(const unsigned char* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

std::string spngReason(int error) {
    // libspng's own words for these two are "end of stream" and "reached chunk/cache limits".
    if (error == SPNG_IO_EOF || error == SPNG_EOF) return "the file ends before the PNG does";
    if (error == SPNG_ECHUNK_LIMITS)
        return "a compressed chunk inflates beyond " + std::to_string(kMaxChunkBytes >> 20) + " MiB";
    return spng_strerror(error);
}

// libspng refused the signature or the IHDR chunk.
[[noreturn]] void headerError(const std::string& path, const std::vector<unsigned char>& bytes, int error) {
    static const unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (error == SPNG_EUSER_WIDTH || error == SPNG_EUSER_HEIGHT) {
        // Refused past the signature and the IHDR's length and type: its width and height are
        // the file's bytes 16 to 23.
        fail(path, "image is " + std::to_string(bigEndian32(&bytes[16])) + "x" +
                       std::to_string(bigEndian32(&bytes[20])) + ", each side must be in 1.." +
                       std::to_string(kMaxTextureSide));
    }
    if (bytes.size() < 8 || !std::equal(kPngSignature, kPngSignature + 8, bytes.begin()))
        fail(path, "not a readable image (not a PNG file)");
    fail(path, "not a readable image (damaged PNG header: " + spngReason(error) + ")");
}

[[noreturn]] void dataError(const std::string& path, int error) {
    fail(path, "cannot decode (truncated or corrupt data): " + spngReason(error));
}

using SpngContext = std::unique_ptr<spng_ctx, void (*)(spng_ctx*)>;

// Every chunk's CRC checked (ancillary ones too), the sides and the chunks bounded before
// anything is allocated for them.
SpngContext decoderFor(const std::string& path, const std::vector<unsigned char>& bytes) {
    SpngContext ctx(spng_ctx_new(0), spng_ctx_free);
    if (!ctx) fail(path, "cannot decode: out of memory");
    spng_set_crc_action(ctx.get(), SPNG_CRC_ERROR, SPNG_CRC_ERROR);
    spng_set_image_limits(ctx.get(), kMaxTextureSide, kMaxTextureSide);
    spng_set_chunk_limits(ctx.get(), kMaxChunkBytes, kMaxChunkCacheBytes);
    spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size());
    return ctx;
}

// Row by row, the pixels growing with the rows decoded: a header that promises 16384x16384 over
// a few bytes of data costs one row, not a gigabyte. Interlaced images come back pass by pass,
// each row of a pass written into its place in the full-width row.
std::vector<uint8_t> decodeRows(const std::string& path, spng_ctx* ctx, const spng_ihdr& ihdr) {
    const size_t rowBytes = size_t(ihdr.width) * 4;
    const size_t total = rowBytes * ihdr.height;
    int err = spng_decode_image(ctx, nullptr, 0, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS | SPNG_DECODE_PROGRESSIVE);
    if (err) dataError(path, err);
    std::vector<uint8_t> rgba;
    do {
        spng_row_info row{};
        err = spng_get_row_info(ctx, &row);
        if (err) break;
        const size_t end = (size_t(row.row_num) + 1) * rowBytes;
        if (end > rgba.size()) rgba.resize(std::min(total, std::max(end, 2 * rgba.size())));
        err = spng_decode_row(ctx, rgba.data() + size_t(row.row_num) * rowBytes, rowBytes);
    } while (err == 0);
    if (err != SPNG_EOI) dataError(path, err);
    rgba.resize(total);  // every row was decoded: a no-op, unless a pass skipped the last row
    // The chunks after the image, through IEND: a file cut after its last IDAT is truncated.
    err = spng_decode_chunks(ctx);
    if (err) dataError(path, err);
    return rgba;
}

// 2x2 box filter of one channel, clamping at the last row or column of an odd side.
uint8_t boxTexel(const ImageRGBA8& src, int x, int y, int c) {
    const int x0 = std::min(2 * x, src.width - 1), x1 = std::min(2 * x + 1, src.width - 1);
    const int y0 = std::min(2 * y, src.height - 1), y1 = std::min(2 * y + 1, src.height - 1);
    auto at = [&](int xx, int yy) { return int(src.rgba[(size_t(yy) * size_t(src.width) + size_t(xx)) * 4 + c]); };
    return uint8_t((at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1) + 2) / 4);
}

ImageRGBA8 halve(const ImageRGBA8& src) {
    ImageRGBA8 dst;
    dst.width = std::max(1, src.width / 2);
    dst.height = std::max(1, src.height / 2);
    dst.rgba.resize(size_t(dst.width) * size_t(dst.height) * 4);
    for (int y = 0; y < dst.height; ++y)
        for (int x = 0; x < dst.width; ++x)
            for (int c = 0; c < 4; ++c)
                dst.rgba[(size_t(y) * size_t(dst.width) + size_t(x)) * 4 + c] = boxTexel(src, x, y, c);
    return dst;
}

}  // namespace

ImageRGBA8 loadTexture(const std::string& path) {
    const std::vector<unsigned char> bytes = readFile(path);
    SpngContext ctx = decoderFor(path, bytes);
    spng_ihdr ihdr{};
    if (int err = spng_get_ihdr(ctx.get(), &ihdr)) headerError(path, bytes, err);
    ImageRGBA8 image;
    image.width = int(ihdr.width);
    image.height = int(ihdr.height);
    image.rgba = decodeRows(path, ctx.get(), ihdr);
    return image;
}

std::string textureDirectory() {
    return filesDirectory({"TP3_TEXTURE_DIR", "textures", "de.png", TP3_SOURCE_DIR "/textures"});
}

std::string texturePath(int texnumero) {
    switch (texnumero) {
        case 1: return textureDirectory() + "/de.png";
        case 2: return textureDirectory() + "/echiquier.png";
        default: throw std::invalid_argument("texturePath: no texture file for texnumero " + std::to_string(texnumero));
    }
}

std::vector<ImageRGBA8> buildMipChain(const ImageRGBA8& base) {
    if (base.width <= 0 || base.height <= 0 || base.rgba.size() != size_t(base.width) * size_t(base.height) * 4)
        throw std::invalid_argument("buildMipChain: image size does not match its pixels");
    std::vector<ImageRGBA8> chain{base};
    while (chain.back().width > 1 || chain.back().height > 1) chain.push_back(halve(chain.back()));
    return chain;
}

}  // namespace tp3

namespace tp3 {
ImageRGBA8 flipRows(const ImageRGBA8& image) {
    ImageRGBA8 out{image.width, image.height, std::vector<uint8_t>(image.rgba.size())};
    const size_t row = size_t(image.width) * 4;
    for (int y = 0; y < image.height; ++y)
        std::copy_n(image.rgba.begin() + ptrdiff_t(size_t(y) * row), row,
                    out.rgba.begin() + ptrdiff_t(size_t(image.height - 1 - y) * row));
    return out;
}
}  // namespace tp3
