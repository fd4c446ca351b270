// readFrameLog (tools/window/frame_log.h) on small logs: a line with fewer than the four
// fields is refused, naming its line, never read as something else.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include "window/frame_log.h"

namespace {

using tp3w::readFrameLog;

// A log with FrameLog's header and then `body`, in a file of this test's own.
std::string writeLog(const std::string& body) {
    const auto* info = testing::UnitTest::GetInstance()->current_test_info();
    const std::string path = testing::TempDir() + "frame_log_" + info->name() + ".tsv";
    std::ofstream(path) << "frame\tpresent_ms\tframe_ms\tinputs\n" << body;
    return path;
}

// The message readFrameLog throws for `body`, or "" when it reads it.
std::string refusal(const std::string& body) {
    const std::string path = writeLog(body);
    try {
        readFrameLog(path);
    } catch (const std::runtime_error& e) {
        std::filesystem::remove(path);
        return e.what();
    }
    std::filesystem::remove(path);
    return "";
}

TEST(FrameLog, ReadsWholeLines) {
    const std::string path = writeLog("1\t100.5\t20.25\tm m\n2\t116.000\t4.500\t\n");
    const auto f = readFrameLog(path);
    std::filesystem::remove(path);
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].frame, 1);
    EXPECT_DOUBLE_EQ(f[0].presentMs, 100.5);
    EXPECT_DOUBLE_EQ(f[0].frameMs, 20.25);
    EXPECT_EQ(f[0].inputs, "m m");
    EXPECT_EQ(f[1].frame, 2);
    EXPECT_EQ(f[1].inputs, "");
}

// With one tab, the search for the second started from npos + 1 (0) and found the first again,
// so "2\t116" was read as a frame with inputs "116".
TEST(FrameLog, ALineWithOneTabIsRefused) {
    const std::string why = refusal("1\t100\t20\t\n2\t116\n");
    EXPECT_NE(why.find(":3: malformed line"), std::string::npos) << why;
}

TEST(FrameLog, ALineWithNoTabOrTwoIsRefused) {
    EXPECT_NE(refusal("1 100 20\n").find(":2: malformed line"), std::string::npos);
    EXPECT_NE(refusal("1\t100\t20\n").find(":2: malformed line"), std::string::npos);
}

}  // namespace
