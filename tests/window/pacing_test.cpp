// How often the window draws (tools/window/pacing.h): the rule, not the clock.
#include <gtest/gtest.h>
#include "controls/controls.h"
#include "window/pacing.h"

namespace {

using tp3w::frameInterval;

TEST(WindowPacing, InteractiveFollowsTheMonitor) {
    EXPECT_DOUBLE_EQ(frameInterval(std::nullopt, 0, 75), 1.0 / 75);
    EXPECT_DOUBLE_EQ(frameInterval(std::nullopt, 0, 0), 1.0 / tp3w::kDefaultRefreshRate);  // unknown
    EXPECT_EQ(tp3w::describePacing(std::nullopt, 0, 75),
              "pacing: at most 75 frames a second (the monitor's refresh rate)");
}

TEST(WindowPacing, FramesAreUnpacedUnlessMaxFpsSays) {
    EXPECT_EQ(frameInterval(std::nullopt, 321, 60), 0.0);
    EXPECT_DOUBLE_EQ(frameInterval(10, 321, 60), 0.1);
    EXPECT_EQ(tp3w::describePacing(std::nullopt, 321, 60), "pacing: none (--frames)");
}

TEST(WindowPacing, MaxFpsZeroIsUnpaced) {
    EXPECT_EQ(frameInterval(0, 0, 60), 0.0);
    EXPECT_DOUBLE_EQ(frameInterval(30, 0, 60), 1.0 / 30);
    EXPECT_EQ(tp3w::describePacing(0, 0, 60), "pacing: none (--max-fps 0)");
}

TEST(WindowPacing, DueTimesKeepTheRateAndNeverCatchUp) {
    const double interval = 0.1;
    EXPECT_DOUBLE_EQ(tp3w::nextDue(1.0, 1.02, interval), 1.1);  // on time: one interval on
    EXPECT_DOUBLE_EQ(tp3w::nextDue(1.0, 1.35, interval), 1.35);  // late: now, not 1.1 then 1.2
    EXPECT_DOUBLE_EQ(tp3w::nextDue(1.0, 1.35, 0.0), 1.35);       // unpaced: always now
}

// The idle time's first draws: taken at once where the next frame waits a refresh at most, else
// only once nothing on screen moves or a frame has waited kLongestFirstDrawWait for the
// variant; unpaced, always.
TEST(WindowPacing, SlowFirstDrawsWaitForAStillScene) {
    const double refresh = 1.0 / 60;
    EXPECT_TRUE(tp3w::firstDrawNow(0.005, 0.010, refresh, false, 0.1)) << "fits in the idle time";
    EXPECT_TRUE(tp3w::firstDrawNow(0.012, 0.001, refresh, false, 0.1)) << "delays the next frame less than a refresh";
    EXPECT_FALSE(tp3w::firstDrawNow(0.060, 0.010, refresh, false, 0.1)) << "a cold first draw right after a key";
    EXPECT_TRUE(tp3w::firstDrawNow(0.060, 0.010, refresh, true, 0.4)) << "nothing moves";
    EXPECT_TRUE(tp3w::firstDrawNow(0.060, 0.010, refresh, false, tp3w::kLongestFirstDrawWait))
        << "the frame waited long enough for it";
    EXPECT_LE(tp3w::kLongestFirstDrawWait, 0.5) << "a moving heavy state stays on über too long after each key";
    EXPECT_TRUE(tp3w::firstDrawNow(0.060, 0.0, 0.0, false, 0.0)) << "unpaced: between two frames, always";
    const tp3::State still;
    EXPECT_FALSE(tp3w::sceneStill(still, 0.1)) << "input just came";
    EXPECT_TRUE(tp3w::sceneStill(still, tp3w::kStillSeconds));
    EXPECT_FALSE(tp3w::sceneStill(tp3::withKeys(still, "SPACE"), 10.0)) << "the animation moves it";
    // Review F5: key k slides the texture every frame; the picture moves without the animation.
    EXPECT_FALSE(tp3w::sceneStill(tp3::withKeys(still, "t k"), 10.0)) << "the sliding texture moves it";
}

}  // namespace
