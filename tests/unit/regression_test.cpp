// Regression tests: inputs that once crashed (or nearly did) a loader, found by the fuzz targets
// (tests/fuzz/) or while reading their reports. Each input is also in
// tests/fuzz/regressions_*/ where one was found by a fuzzer, so the fuzz ctests replay it under
// ASan and UBSan; here it runs in the ordinary build, against the library the programs link.
#include <gtest/gtest.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <nlohmann/json.hpp>
#include "../platform.h"
#include "io/state_json.h"
#include "io/texture_io.h"

namespace tp3 {
namespace {

// A file in the test's temporary folder, removed at the end of the test.
struct TempFile {
    std::string path;
    TempFile(const std::string& name, const std::string& bytes)
        : path((std::filesystem::path(::testing::TempDir()) /
                ("tp3_regression_" + std::to_string(tp3::test::processId()) + "_" + name))
                   .string()) {
        std::ofstream(path, std::ios::binary) << bytes;
    }
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;
    ~TempFile() { std::remove(path.c_str()); }
};

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string source(const std::string& relative) { return std::string(TP3_SOURCE_DIR) + "/" + relative; }

template <class Error, class F>
std::string errorOf(F&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
}

// ---- textures (fuzz_texture) ----

// fuzz_texture, seed 1, within 100 executions: a PGM with maxval 2555 (16 bits a channel) made
// stb_image 2.27 convert it to RGBA as 8-bit data, then read it as 16-bit: a heap read of twice
// the buffer (ASan: heap-buffer-overflow in stbi__convert_16_to_8). libstb.so was not
// instrumented, so the ordinary build read past the buffer silently and "loaded" garbage. The
// loader, libspng now, reads PNG only: the textures are PNG.
TEST(RegressionTexture, SixteenBitPnmIsRefusedBeforeDecoding) {
    const std::string bytes = readFile(source("tests/fuzz/regressions_texture/pnm16_overread.pgm"));
    ASSERT_EQ(bytes.size(), 18u);
    const TempFile file("pnm16.png", bytes);
    const std::string& path = file.path;
    const std::string e = errorOf<TextureError>([&] { loadTexture(path); });
    EXPECT_EQ(e.rfind(path + ": not a readable image", 0), 0u) << e;
}

// The same decoder family: a TGA header for 2x2 with no pixel data. stb_image 2.27 "decoded" it
// (zeros for the missing bytes) instead of reporting a truncated file.
TEST(RegressionTexture, TruncatedTgaIsRefused) {
    const std::string header("\0\0\2\0\0\0\0\0\0\0\0\0\2\0\2\0\30\0", 18);
    const TempFile file("truncated_tga.png", header);
    const std::string& path = file.path;
    const std::string e = errorOf<TextureError>([&] { loadTexture(path); });
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
}

// fuzz_texture, seed 2: a PNG whose first IDAT chunk is empty (UBSan: NULL + 0 inside stb_image,
// harmless, in the decoder before libspng). The loader must answer with a TextureError, not an
// image.
TEST(RegressionTexture, PngWithAnEmptyFirstIdatIsAnError) {
    const TempFile file("empty_idat.png", readFile(source("tests/fuzz/regressions_texture/png_empty_idat.png")));
    const std::string& path = file.path;
    const std::string e = errorOf<TextureError>([&] { loadTexture(path); });
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
}

// fuzz_texture, seed 3, after 16,000 executions: 70 bytes of PNG whose second IDAT chunk claims
// ~2.3 GB. stb_image grew its IDAT buffer to 2 GiB before it found the bytes missing (a
// libFuzzer out-of-memory under a 2 GiB limit). The answer must still be a TextureError.
TEST(RegressionTexture, IdatClaimingGigabytesIsAnError) {
    const TempFile file("idat_2gib.png",
                        readFile(source("tests/fuzz/regressions_texture/png_idat_length_2gib.png")));
    const std::string e = errorOf<TextureError>([&] { loadTexture(file.path); });
    EXPECT_EQ(e.rfind(file.path + ": ", 0), 0u) << e;
}

// ---- state files (fuzz_state) ----

// A state file of 100,000 nested arrays: the error message printed the offending value with
// nlohmann's recursive dump(), one stack frame a level (ASan: stack-overflow in
// serializer::dump). 200 kB of brackets crashed tp3-dump --state.
TEST(RegressionState, DeeplyNestedFileIsAnError) {
    const int depth = 100000;
    const TempFile file("deep.json", std::string(depth, '[') + std::string(depth, ']'));
    const std::string& path = file.path;
    const std::string e = errorOf<StateError>([&] { loadStateFile(path); });
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
}

// Nested objects: the duplicate-key guard kept each level's full path (a.a.a...), memory in the
// square of the depth: 200,000 levels (1.2 MB) took tens of gigabytes (20,000 here, so a
// regression costs hundreds of megabytes, not the machine). Refused early, in little memory.
TEST(RegressionState, DeeplyNestedObjectsFileIsAnError) {
    const int depth = 20000;
    std::string text;
    for (int i = 0; i < depth; ++i) text += "{\"a\":";
    text += "1" + std::string(depth, '}');
    const TempFile file("deep_objects.json", text);
    const std::string& path = file.path;
    const std::string e = errorOf<StateError>([&] { loadStateFile(path); });
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
}

// The same values handed to stateFromJson directly (as fuzz_state's in-memory half does):
// the message about the value must not recurse through it either.
TEST(RegressionState, DeeplyNestedValueInMemoryIsAnError) {
    const int depth = 100000;
    const std::string brackets = std::string(depth, '[') + std::string(depth, ']');
    const nlohmann::json root = nlohmann::json::parse(brackets);
    EXPECT_THROW(stateFromJson(root), StateError);
    nlohmann::json j = stateToJson(State{});
    j["LightSource"]["ambient"] = nlohmann::json::parse(brackets);
    const std::string e = errorOf<StateError>([&] { stateFromJson(j); });
    EXPECT_EQ(e.rfind("LightSource.ambient: ", 0), 0u) << e;
}

}  // namespace
}  // namespace tp3
