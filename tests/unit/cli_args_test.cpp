// The programs' option reader (tools/cli_args.h): what each declaration accepts, the messages of
// misuse (those the bad-input tests pin come from here), and the usage and help it makes.
#include <gtest/gtest.h>
#include <optional>
#include <string>
#include <vector>
#include "cli_args.h"

namespace tp3cli {
namespace {

enum class Colour { Red, Green, Blue };

struct Parsed {
    std::string out = "default.png";
    std::string keys;
    int frames = 1;
    bool validate = false, cache = true, aid = false;
    std::optional<std::pair<int, int>> size;
    Colour colour = Colour::Red;
    std::string secret;
};

// A reader like a program's, with one option of each kind.
struct Reader {
    Parsed p;
    OptionReader cli{"prog", "Does a thing.", "Exit status: 0.\n"};
    Reader() {
        cli.text("--out", p.out, "FILE.png", "where to write");
        cli.value("--keys", "\"...\"", "inputs", [this](const std::string& v) { p.keys += " " + v; });
        cli.count("--frames", p.frames, 1, 100, "how many frames");
        cli.size("--size", p.size, "the frame's size");
        cli.flag("--validate", p.validate, "validation on");
        cli.flag("--no-cache", p.cache, "no cache", false);
        cli.choice("--colour", p.colour, {{"red", Colour::Red}, {"green", Colour::Green}, {"blue", Colour::Blue}},
                   "the colour");
        cli.section("Test aids", false);
        cli.flag("--aid", p.aid, "a test aid");
        cli.hidden();
        cli.text("--secret", p.secret, "S", "");
    }
    bool parse(std::vector<std::string> args) {
        args.insert(args.begin(), "prog");
        std::vector<char*> argv;
        for (std::string& a : args) argv.push_back(a.data());
        return cli.parse(int(argv.size()), argv.data());
    }
    std::string error(const std::vector<std::string>& args) {
        try {
            parse(args);
        } catch (const UsageError& e) {
            return e.what();
        }
        return "";
    }
};

TEST(OptionReader, EachKindOfOption) {
    Reader r;
    ASSERT_TRUE(r.parse({"--out", "a.png", "--keys", "i r", "--frames", "7", "--size", "320x240", "--validate",
                         "--no-cache", "--colour", "blue", "--aid", "--secret", "x"}));
    EXPECT_EQ(r.p.out, "a.png");
    EXPECT_EQ(r.p.keys, " i r");
    EXPECT_EQ(r.p.frames, 7);
    EXPECT_EQ(r.p.size, std::make_pair(320, 240));
    EXPECT_TRUE(r.p.validate);
    EXPECT_FALSE(r.p.cache);
    EXPECT_EQ(r.p.colour, Colour::Blue);
    EXPECT_TRUE(r.p.aid);
    EXPECT_EQ(r.p.secret, "x");
}

TEST(OptionReader, NothingGivenKeepsTheDefaults) {
    Reader r;
    ASSERT_TRUE(r.parse({}));
    EXPECT_EQ(r.p.out, "default.png");
    EXPECT_EQ(r.p.frames, 1);
    EXPECT_FALSE(r.p.size);
    EXPECT_TRUE(r.p.cache);
}

// Each occurrence is applied in order: the last value wins, a value() option sees them all.
TEST(OptionReader, RepeatedOptionsApplyInOrder) {
    Reader r;
    ASSERT_TRUE(r.parse({"--out", "a.png", "--keys", "i", "--out", "b.png", "--keys", "r"}));
    EXPECT_EQ(r.p.out, "b.png");
    EXPECT_EQ(r.p.keys, " i r");
}

// A value is the next argument whatever it looks like: a key "-", a negative number, a dash.
TEST(OptionReader, ValuesMayStartWithADash) {
    Reader r;
    ASSERT_TRUE(r.parse({"--keys", "-", "--out", "--validate"}));
    EXPECT_EQ(r.p.keys, " -");
    EXPECT_EQ(r.p.out, "--validate");
    EXPECT_FALSE(r.p.validate);
    EXPECT_EQ(Reader().error({"--frames", "-1"}), "--frames: expected a count in 1..100, got '-1'");
}

TEST(OptionReader, MisuseMessages) {
    EXPECT_EQ(Reader().error({"--frobnicate"}), "unknown option '--frobnicate'");
    EXPECT_EQ(Reader().error({"stray"}), "unknown option 'stray'");
    EXPECT_EQ(Reader().error({"--validate", "--out"}), "--out needs a value");
    EXPECT_EQ(Reader().error({"--frames", "0"}), "--frames: expected a count in 1..100, got '0'");
    EXPECT_EQ(Reader().error({"--size", "0x0"}), "--size: each side must be in 1..16384, got '0x0'");
    EXPECT_EQ(Reader().error({"--size", "4294967297x1"}), "--size: each side must be in 1..16384, got '4294967297x1'");
    EXPECT_EQ(Reader().error({"--colour", "pink"}), "--colour: expected red, green or blue, got 'pink'");
    EXPECT_EQ(Reader().error({"--validate=yes"}), "--validate takes no value, got '--validate=yes'");
}

TEST(OptionReader, HelpIsAnsweredWhereItComes) {
    Reader r;
    ::testing::internal::CaptureStdout();
    const bool go = r.parse({"--help", "--frobnicate"});
    const std::string help = ::testing::internal::GetCapturedStdout();
    EXPECT_FALSE(go) << "the program should exit";
    EXPECT_EQ(help.rfind("usage: prog ", 0), 0u) << help;
    EXPECT_NE(help.find("Does a thing."), std::string::npos);
    EXPECT_NE(help.find("--colour red|green|blue"), std::string::npos) << help;
    EXPECT_NE(help.find("Test aids:\n  --aid"), std::string::npos) << help;
    EXPECT_EQ(help.find("--secret"), std::string::npos) << "hidden options are not in the help";
    EXPECT_NE(help.find("Exit status: 0."), std::string::npos);
    // An option before --help that is wrong is still an error.
    EXPECT_EQ(Reader().error({"--frames", "0", "--help"}), "--frames: expected a count in 1..100, got '0'");
}

TEST(OptionReader, UsageListsTheOptionsInOrderAndWraps) {
    Reader r;
    const std::string usage = r.cli.usage();
    EXPECT_EQ(usage,
              "usage: prog [--out FILE.png] [--keys \"...\"] [--frames N] [--size WxH] [--validate] [--no-cache]\n"
              "            [--colour red|green|blue] [--help]\n");
}

}  // namespace
}  // namespace tp3cli
