#include "scene/texture_io.h"
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <climits>
#include <cstring>
#include <memory>
#include <stb_image.h>

namespace tp3 {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
    throw TextureError(path + ": " + reason);
}

// The whole file, read before decoding so stb_image only sees memory (one error path).
std::vector<unsigned char> readFile(const std::string& path) {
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

std::string stbReason() {
    const char* reason = stbi_failure_reason();
    return reason ? reason : "unknown reason";
}

uint32_t bigEndian32(const unsigned char* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// Every chunk (8-byte header, data, 4-byte CRC) must fit in the file: stb_image grows its IDAT
// buffer to the length a chunk claims before reading it, so one forged length (it takes up to
// 2^31-1, the PNG specification's limit) made it allocate up to 2 GiB.
void checkChunks(const std::string& path, const std::vector<unsigned char>& bytes) {
    size_t at = 8;  // past the signature
    while (at + 8 <= bytes.size()) {
        const uint32_t length = bigEndian32(&bytes[at]);
        const std::string type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
        const size_t after = bytes.size() - at - 8;  // what follows the chunk's header
        if (length > 0x7fffffffu || size_t(length) + 4 > after)
            fail(path, "cannot decode (truncated or corrupt data): chunk '" + type + "' at byte " +
                           std::to_string(at) + " claims " + std::to_string(length) +
                           " bytes and a 4-byte CRC, " + std::to_string(after) +
                           " bytes follow its header");
        if (type == "IEND") return;
        at += 12 + size_t(length);
    }
    fail(path, "cannot decode (truncated or corrupt data): the file ends before its IEND chunk");
}

// From the header only: a corrupt or hostile header must not make stb_image allocate gigabytes.
void checkHeader(const std::string& path, const std::vector<unsigned char>& bytes) {
    // The textures are PNG; stb_image's other decoders are not trusted with arbitrary files
    // (a 16-bit PGM reads past its buffer in stb_image 2.27, a truncated TGA "decodes").
    static const unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() < 8 || !std::equal(kPngSignature, kPngSignature + 8, bytes.begin()))
        fail(path, "not a readable image (not a PNG file)");
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels))
        fail(path, "not a readable image (unknown format or damaged header): " + stbReason());
    if (w <= 0 || h <= 0 || w > kMaxTextureSide || h > kMaxTextureSide)
        fail(path, "image is " + std::to_string(w) + "x" + std::to_string(h) + ", each side must be in 1.." +
                       std::to_string(kMaxTextureSide));
    checkChunks(path, bytes);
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
    if (bytes.size() > size_t(INT_MAX)) fail(path, "file too large");  // stb_image takes an int length
    checkHeader(path, bytes);
    int w = 0, h = 0, channels = 0;
    std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 4), stbi_image_free);
    if (!pixels) fail(path, "cannot decode (truncated or corrupt data): " + stbReason());
    ImageRGBA8 image;
    image.width = w;
    image.height = h;
    image.rgba.assign(pixels.get(), pixels.get() + size_t(w) * size_t(h) * 4);
    return image;
}

std::string textureDirectory() {
    const char* dir = std::getenv("TP3_TEXTURE_DIR");
    if (dir && *dir) return dir;
    return TP3_SOURCE_DIR "/textures";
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
