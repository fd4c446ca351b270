// The failure artifacts (tests/artifacts.h) are there when a comparison fails: each kind of
// comparison is made to fail on purpose in a sub-process (the OnPurpose tests of this binary,
// which ctest does not run itself; the window comparison; the figure checks), and the three
// images must then be in the folder the failure printed, the difference of 1/255 plainly marked.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include "artifacts.h"
#include "io/image_io.h"
#include "io/texture_io.h"
#include "render/compare.h"

namespace tp3::test {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 32, kH = 24;
constexpr int kOffX = 3, kOffY = 4;    // 20/255 off: the comparison fails there
constexpr int kOneX = 10, kOneY = 10;  // 1/255 off: it must still show in diff.png

ImageRGBA8 grey(int w, int h, uint8_t v) {
    ImageRGBA8 img{w, h, std::vector<uint8_t>(size_t(w) * size_t(h) * 4, v)};
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    return img;
}

void add(ImageRGBA8& img, int x, int y, int delta) {
    uint8_t* p = &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
    for (int c = 0; c < 3; ++c) p[c] = uint8_t(p[c] + delta);
}

const uint8_t* at(const ImageRGBA8& img, int x, int y) {
    return &img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4];
}

// A marked pixel is bright and far, in some channel, from the dimmed pixels around it.
void expectMarked(const ImageRGBA8& diff, int x, int y, int equalX, int equalY) {
    const uint8_t *m = at(diff, x, y), *e = at(diff, equalX, equalY);
    int far = 0, bright = 0;
    for (int c = 0; c < 3; ++c) {
        far = std::max(far, std::abs(int(m[c]) - int(e[c])));
        bright = std::max(bright, int(m[c]));
    }
    EXPECT_GE(bright, 200) << "at " << x << "," << y;
    EXPECT_GE(far, 150) << "at " << x << "," << y << " against " << equalX << "," << equalY;
    EXPECT_LE(std::max({e[0], e[1], e[2]}), 64) << "equal pixels are dimmed";
}

// ---- the comparisons that fail on purpose, run only as a sub-process of the tests below ----

// The oracle criterion: a 32x24 grey frame against a grey oracle, 20/255 off at one pixel and
// 1/255 at another; one oracle edge pixel, which diff.png shows as skipped.
TEST(OnPurpose, OracleComparisonFails) {
    OracleImage oracle;
    oracle.width = kW;
    oracle.height = kH;
    oracle.color.assign(size_t(kW) * kH, glm::dvec4(0.5, 0.5, 0.5, 1.0));  // 128 as UNORM
    oracle.covered.assign(size_t(kW) * kH, 1);
    oracle.edge.assign(size_t(kW) * kH, 0);
    oracle.edge[size_t(kH - 1) * kW + (kW - 1)] = 1;
    ImageRGBA8 gpu = grey(kW, kH, 128);
    add(gpu, kOffX, kOffY, 20);
    add(gpu, kOneX, kOneY, 1);
    EXPECT_TRUE(oracleMatch(compareToOracle(FrameRGBA8{gpu.width, gpu.height, gpu.rgba}, oracle)));
}

// Two comparisons of one test, told apart by their labels.
TEST(OnPurpose, FramesDifferTwice) {
    const FrameRGBA8 a{kW, kH, grey(kW, kH, 100).rgba};
    ImageRGBA8 b = grey(kW, kH, 100);
    add(b, kOneX, kOneY, 1);
    EXPECT_TRUE(sameFrame(a, FrameRGBA8{kW, kH, b.rgba}, 0, "first"));
    EXPECT_TRUE(sameFrame(a, FrameRGBA8{kW + 1, kH, grey(kW + 1, kH, 100).rgba}, 0, "second"));
}

// ---- the tests ----

struct Outcome {
    int status = -1;
    std::string output;
};

// The command through the shell, stdout and stderr together; the artifact root set to root.
Outcome run(const std::string& command, const fs::path& root, const std::string& testName = "") {
    std::string line = "TP3_TEST_ARTIFACTS='" + root.string() + "' ";
    if (!testName.empty()) line += "TP3_TEST_NAME='" + testName + "' ";
    line += command + " 2>&1";
    Outcome r;
    FILE* pipe = popen(line.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    size_t n = 0;
    while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
    const int status = pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    return r;
}

// An empty scratch root for this test.
fs::path scratch() {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const fs::path root = fs::path(::testing::TempDir()) / ("tp3_artifacts_" + std::to_string(getpid()) + "_" + test);
    fs::remove_all(root);
    return root;
}

std::string self() { return fs::read_symlink("/proc/self/exe").string(); }

// The three files are in folder, which the output names; returns diff.png.
ImageRGBA8 expectThreeImages(const Outcome& r, const fs::path& folder) {
    EXPECT_NE(r.output.find(folder.string()), std::string::npos) << "the folder is not printed:\n" << r.output;
    for (const char* name : {"expected.png", "actual.png", "diff.png"})
        EXPECT_TRUE(fs::is_regular_file(folder / name)) << (folder / name) << "\n" << r.output;
    if (!fs::is_regular_file(folder / "diff.png")) return {};
    return loadTexture((folder / "diff.png").string());
}

TEST(DiffImage, OneLevelIsPlainlyMarked) {
    const ImageRGBA8 a = grey(kW, kH, 128);
    ImageRGBA8 b = a;
    add(b, kOneX, kOneY, 1);
    const ImageRGBA8 diff = diffImage(a, b);
    expectMarked(diff, kOneX, kOneY, 0, 0);
    EXPECT_GT(diff.height, kH) << "a legend below the image";
    EXPECT_GE(diff.width, kW);
}

TEST(DiffImage, TheScaleTellsSmallDifferencesApart) {
    const ImageRGBA8 a = grey(8, 1, 100);
    ImageRGBA8 b = a;
    const int deltas[] = {1, 2, 4, 16, 64, 155};
    for (int i = 0; i < 6; ++i) add(b, i, 0, deltas[i]);
    const ImageRGBA8 diff = diffImage(a, b);
    for (int i = 1; i < 6; ++i) {
        const uint8_t *p = at(diff, i - 1, 0), *q = at(diff, i, 0);
        int apart = 0;
        for (int c = 0; c < 3; ++c) apart = std::max(apart, std::abs(int(p[c]) - int(q[c])));
        EXPECT_GE(apart, 40) << deltas[i - 1] << "/255 and " << deltas[i] << "/255 look alike";
    }
}

TEST(Artifacts, FailedOracleComparisonInASubprocessLeavesItsImages) {
    const fs::path root = scratch();
    const Outcome r = run("'" + self() + "' --gtest_filter=OnPurpose.OracleComparisonFails", root);
    EXPECT_EQ(r.status, 1) << r.output;
    const fs::path folder = root / "OnPurpose.OracleComparisonFails";
    const ImageRGBA8 diff = expectThreeImages(r, folder);
    ASSERT_FALSE(diff.rgba.empty());
    expectMarked(diff, kOffX, kOffY, 0, 0);
    expectMarked(diff, kOneX, kOneY, 0, 0);
    const uint8_t* edge = at(diff, kW - 1, kH - 1);
    EXPECT_TRUE(edge[0] == 90 && edge[1] == 0 && edge[2] == 90) << "the skipped edge pixel is marked as such";
    EXPECT_EQ(at(loadTexture((folder / "expected.png").string()), kOffX, kOffY)[0], 128) << "the oracle";
    EXPECT_EQ(at(loadTexture((folder / "actual.png").string()), kOffX, kOffY)[0], 148) << "the GPU frame";
}

TEST(Artifacts, EachComparisonOfATestHasItsFolder) {
    const fs::path root = scratch();
    // A stale file of an earlier run goes: the test's folder is emptied first.
    fs::create_directories(root / "OnPurpose.FramesDifferTwice");
    writePng((root / "OnPurpose.FramesDifferTwice" / "stale.png").string(), 1, 1, {0, 0, 0, 255});
    const Outcome r = run("'" + self() + "' --gtest_filter=OnPurpose.FramesDifferTwice", root);
    EXPECT_EQ(r.status, 1) << r.output;
    const ImageRGBA8 first = expectThreeImages(r, root / "OnPurpose.FramesDifferTwice" / "first");
    ASSERT_FALSE(first.rgba.empty());
    expectMarked(first, kOneX, kOneY, 0, 0);
    const ImageRGBA8 second = expectThreeImages(r, root / "OnPurpose.FramesDifferTwice" / "second");
    ASSERT_FALSE(second.rgba.empty());
    expectMarked(second, kW, 0, 0, 0);  // the column only the wider frame has
    EXPECT_FALSE(fs::exists(root / "OnPurpose.FramesDifferTwice" / "stale.png"));
}

TEST(Artifacts, FailedWindowComparisonLeavesItsImages) {
    const fs::path root = scratch();
    fs::create_directories(root);
    ImageRGBA8 window = grey(kW, kH, 90), dump = grey(kW, kH, 90);
    add(window, kOneX, kOneY, 1);
    writePng((root / "window.png").string(), kW, kH, window.rgba);
    writePng((root / "dump.png").string(), kW, kH, dump.rgba);
    const Outcome r = run(std::string("'") + TP3_PNG_COMPARE + "' '" + (root / "window.png").string() + "' '" +
                          (root / "dump.png").string() + "' 0",
                      root, "window_on_purpose");
    EXPECT_EQ(r.status, 1) << r.output;
    const fs::path folder = root / "window_on_purpose";
    const ImageRGBA8 diff = expectThreeImages(r, folder);
    ASSERT_FALSE(diff.rgba.empty());
    expectMarked(diff, kOneX, kOneY, 0, 0);
    EXPECT_EQ(at(loadTexture((folder / "actual.png").string()), kOneX, kOneY)[0], 91) << "the window's frame";
}

// Twenty identical panels: every check that two panels differ fails.
TEST(Artifacts, FailedFigureCheckLeavesItsPanels) {
    const fs::path root = scratch();
    const fs::path panels = root / "panels";
    fs::create_directories(panels);
    const ImageRGBA8 panel = grey(kW, kH, 60);
    for (const char* name :
         {"fig1-lambert", "fig1-gouraud", "fig1-phong", "fig2-gouraud-blinn", "fig2-phong-blinn",
          "fig2-phong-phong", "fig3-spot-opengl", "fig3-spot-direct3d", "fig3-spot-exponent",
          "fig4-die-opaque", "fig4-die-transparent", "fig5-teapot-opaque", "fig5-teapot-transparent",
          "fig6-cube-colour", "fig6-cube-no-colour", "fig6-torus-colour", "fig6-torus-no-colour",
          "fig7-black", "fig7-half-coloured", "fig7-transparent"})
        writePng((panels / (std::string(name) + ".png")).string(), kW, kH, panel.rgba);
    const Outcome r = run(std::string("'") + TP3_FIGURES_CHECK + "' '" + panels.string() + "'", root, "figures_on_purpose");
    EXPECT_EQ(r.status, 1) << r.output;
    expectThreeImages(r, root / "figures_on_purpose" / "fig1-lambert_differs_from_fig1-gouraud");
}

}  // namespace
}  // namespace tp3::test
