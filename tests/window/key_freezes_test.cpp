// The key table's freeze rule (tools/bench/window/key_freezes.h) on synthetic frame logs.
#include <gtest/gtest.h>
#include <cstdio>
#include <string>
#include <vector>
#include "bench/window/key_freezes.h"

namespace {

using tp3w::keyFreezes;
using tp3w::LoggedFrame;

// Frames every `interval` ms from `from` to before `to`, each `frameMs` to draw.
void addFrames(std::vector<LoggedFrame>& f, double from, double to, double interval, double frameMs) {
    for (double t = from; t < to - 1e-9; t += interval)
        f.push_back({int(f.size()) + 1, t, frameMs, ""});
}

// Appends the key's frame `delay` ms after the last frame.
void addKey(std::vector<LoggedFrame>& f, const std::string& key, double delay, double frameMs) {
    f.push_back({int(f.size()) + 1, f.back().presentMs + delay, frameMs, key});
}

TEST(KeyFreezes, AFrameOfHalfASecondAtTheKeyIsAFreeze) {
    std::vector<LoggedFrame> f;
    f.push_back({1, 100, 90, "m m m"});  // --keys: the first frame is no key
    addFrames(f, 116, 2000, 16, 5);
    addKey(f, "t", 500, 480);
    addFrames(f, f.back().presentMs + 16, 3000, 16, 6);
    const auto k = keyFreezes(f);
    ASSERT_EQ(k.size(), 1u);
    EXPECT_EQ(k[0].key, "t");
    EXPECT_DOUBLE_EQ(k[0].worstMs, 500);
    EXPECT_DOUBLE_EQ(k[0].steadyMs, 6);
    EXPECT_DOUBLE_EQ(k[0].beforeMs, 5);
    EXPECT_TRUE(k[0].froze);
}

TEST(KeyFreezes, ASlowFrameIsNoFreezeWhenTheNewStateIsAsSlow) {
    std::vector<LoggedFrame> f;
    f.push_back({1, 0, 10, ""});
    addFrames(f, 16, 1000, 16, 5);
    addKey(f, "o", 60, 55);
    addFrames(f, f.back().presentMs + 50, 2000, 50, 45);  // steady 45 ms: 60 < 2 x 45
    const auto k = keyFreezes(f);
    ASSERT_EQ(k.size(), 1u);
    EXPECT_DOUBLE_EQ(k[0].worstMs, 60);
    EXPECT_DOUBLE_EQ(k[0].steadyMs, 45);
    EXPECT_FALSE(k[0].froze);
}

TEST(KeyFreezes, UnderTwoFramesIsNoFreeze) {
    std::vector<LoggedFrame> f;
    f.push_back({1, 0, 10, ""});
    addFrames(f, 16, 1000, 16, 2);
    addKey(f, "i", 33, 30);  // 33 is not over 33, however small the steady frame
    addFrames(f, f.back().presentMs + 16, 2000, 16, 2);
    const auto k = keyFreezes(f);
    ASSERT_EQ(k.size(), 1u);
    EXPECT_FALSE(k[0].froze);
}

// The window: intervals ending at frames presented from the key's frame to 300 ms after it.
TEST(KeyFreezes, TheIntervalWindowsEdges) {
    std::vector<LoggedFrame> f;
    f.push_back({1, 0, 10, ""});
    addFrames(f, 16, 1000, 16, 4);
    const double t = f.back().presentMs + 16;
    addKey(f, "g", 16, 4);
    f.push_back({0, t + 260, 4, ""});   // a 260 ms gap ending at t + 260: in
    f.push_back({0, t + 300, 4, ""});   // ending exactly at t + 300: in
    f.push_back({0, t + 700, 4, ""});   // 400 ms ending after t + 300: out
    addFrames(f, t + 716, t + 1400, 16, 7);
    addKey(f, "n", 16, 4);
    addFrames(f, f.back().presentMs + 16, t + 3000, 16, 4);
    const auto k = keyFreezes(f);
    ASSERT_EQ(k.size(), 2u);
    EXPECT_DOUBLE_EQ(k[0].worstMs, 260);
    EXPECT_TRUE(k[0].froze);
    // steady: from t + 350 to the next key, so the 400 ms frame's own frame_ms (4) and the 7s.
    EXPECT_GT(k[0].steadyMs, 6.9);
    EXPECT_FALSE(k[1].froze);
    EXPECT_DOUBLE_EQ(k[1].worstMs, 16);
}

// Only inputs more than 0.5 s after the first frame are keys; the first frame never is.
TEST(KeyFreezes, KeysTooEarlyAreNotKeys) {
    std::vector<LoggedFrame> f;
    f.push_back({1, 50, 10, "i"});
    addFrames(f, 66, 400, 16, 4);
    addKey(f, "r", 16, 4);  // before 550 ms
    addFrames(f, f.back().presentMs + 16, 1000, 16, 4);
    EXPECT_TRUE(keyFreezes(f).empty());
}

TEST(KeyFreezes, BeforeIsTheMedianOfTheFramesJustBeforeTheKeysFrame) {
    std::vector<LoggedFrame> f;
    f.push_back({1, 0, 10, ""});
    addFrames(f, 16, 800, 100, 50);  // older than 350 ms before the last frame before the key: out
    // The 350 ms up to the frame before the key's (which may be long: a freeze).
    const double t = 1600;
    f.push_back({0, t - 700, 8, ""});
    f.push_back({0, t - 600, 10, ""});
    f.push_back({0, t - 500, 12, ""});
    f.push_back({0, t - 400, 20, ""});
    f.push_back({0, t, 395, "x"});  // its own frame left out
    addFrames(f, t + 16, t + 1000, 16, 3);
    const auto k = keyFreezes(f);
    ASSERT_EQ(k.size(), 1u);
    EXPECT_DOUBLE_EQ(k[0].beforeMs, 11);  // the mean of the middle two, as Python's median
    EXPECT_DOUBLE_EQ(k[0].steadyMs, 3);
}

// The keys line tools/bench/measure/freezes.py prints for log (its second, without the indent),
// run by the Python found at configure time; "" when it fails.
std::string freezesPy(const std::string& log) {
    const std::string command = std::string("'") + TP3_PYTHON + "' '" + TP3_SOURCE_DIR +
                                "/tools/bench/measure/freezes.py' '" + log + "' 2>&1";
    std::FILE* p = popen(command.c_str(), "r");
    if (!p) return "";
    std::string out;
    char buf[4096];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    if (pclose(p) != 0) {
        ADD_FAILURE() << command << " failed:\n" << out;
        return "";
    }
    const size_t line = out.find("\n   ");
    if (line == std::string::npos) return "";
    const size_t end = out.find('\n', line + 1);
    return out.substr(line + 4, end == std::string::npos ? std::string::npos : end - line - 4);
}

// A real run's log (the teapot, hybrid, cold caches, the key table's sequence on a loaded
// machine): each key's worst interval and freeze as tools/bench/measure/freezes.py prints them for
// the same file ("key worst" with a * for a freeze), so the two stay the same rule.
TEST(KeyFreezes, AgreesWithFreezesPyOnARealLog) {
    const std::string log = std::string(TP3_SOURCE_DIR) + "/tests/window/key_run_frames.tsv";
    const auto k = keyFreezes(tp3w::readFrameLog(log));
    std::string printed;
    for (const auto& f : k) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s%s %.0f%s", printed.empty() ? "" : "  ", f.key.c_str(), f.worstMs,
                      f.froze ? "*" : "");
        printed += buf;
    }
    EXPECT_EQ(k.size(), 32u);  // the key table's sequence, every key late enough to count
    EXPECT_EQ(printed, freezesPy(log));
}

}  // namespace
