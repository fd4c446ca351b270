// The variants first drawn before on this machine (engine/render/drawn_before.h): kept beside
// the pipeline cache per shaders and driver, across runs and key v, and never trusted when
// the file is not one.
#include "render/drawn_before.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "../platform.h"

namespace tp3 {
namespace {

namespace fs = std::filesystem;

PipelineKey variant(int32_t illumination) {
    PipelineKey k;
    k.constants[0] = illumination;
    return k;
}

struct DrawnBeforeFile : ::testing::Test {
    fs::path dir = fs::temp_directory_path() / ("tp3-drawn-before-" + std::to_string(test::processId()));
    std::string path = drawnBeforePath((dir / "tp3" / "pipeline-cache.bin").string());
    void SetUp() override { fs::remove_all(dir); }
    void TearDown() override { fs::remove_all(dir); }
};

TEST_F(DrawnBeforeFile, BesideThePipelineCacheAndOnlyWithIt) {
    EXPECT_EQ(fs::path(path).filename(), "first-draws.txt");
    EXPECT_EQ(fs::path(path).parent_path(), dir / "tp3");
    EXPECT_EQ(drawnBeforePath(""), "") << "--no-pipeline-cache keeps nothing either";
}

TEST_F(DrawnBeforeFile, WhatOneRunDrewTheNextKnowsForTheSameShaders) {
    DrawnBefore first = openDrawnBefore(path, "shaders-a");
    EXPECT_FALSE(wasDrawnBefore(first, variant(0))) << "no file yet";
    noteDrawn(first, variant(0));
    noteDrawn(first, variant(2));
    EXPECT_TRUE(allDrawnBefore(first, {variant(0), variant(2)}));
    EXPECT_FALSE(allDrawnBefore(first, {variant(0), variant(1)}));
    saveDrawnBefore(first);
    ASSERT_TRUE(fs::exists(path));
    const DrawnBefore second = openDrawnBefore(path, "shaders-a");
    EXPECT_TRUE(wasDrawnBefore(second, variant(0)));
    EXPECT_TRUE(wasDrawnBefore(second, variant(2)));
    EXPECT_FALSE(wasDrawnBefore(second, variant(1)));
    EXPECT_FALSE(second.changed);
    const DrawnBefore other = openDrawnBefore(path, "shaders-b");
    EXPECT_FALSE(wasDrawnBefore(other, variant(0))) << "other shaders' variants compile again";
}

// Key v with shaders compiled at run time (other SPIR-V): their list comes first, the build's
// is kept for the next run; at most kDrawnBeforeLists lists, the oldest dropped.
TEST_F(DrawnBeforeFile, AReloadKeepsTheBuildsListAndTheListsAreBounded) {
    DrawnBefore d = openDrawnBefore(path, "built");
    noteDrawn(d, variant(0));
    restartDrawnBefore(d, "reloaded");
    EXPECT_FALSE(wasDrawnBefore(d, variant(0)));
    noteDrawn(d, variant(1));
    saveDrawnBefore(d);
    DrawnBefore next = openDrawnBefore(path, "built");
    EXPECT_TRUE(wasDrawnBefore(next, variant(0)));
    EXPECT_FALSE(wasDrawnBefore(next, variant(1)));
    restartDrawnBefore(next, "reloaded");
    EXPECT_TRUE(wasDrawnBefore(next, variant(1))) << "back to shaders drawn before";
    for (const char* identity : {"c", "d", "e", "f"}) restartDrawnBefore(next, identity);
    EXPECT_EQ(next.lists.size(), kDrawnBeforeLists);
    restartDrawnBefore(next, "built");
    EXPECT_FALSE(wasDrawnBefore(next, variant(0))) << "the oldest list was not dropped";
}

TEST_F(DrawnBeforeFile, AFileThatIsNotOneIsIgnoredAndRewritten) {
    for (const std::string& text : {std::string("garbage\n"), std::string("tp3 first draws 2\n0123456789abcdef\n"),
                                    std::string("tp3 first draws 2\nshaders x\n0123456789abcdeg\n"),
                                    std::string("tp3 first draws 2\nshaders x\n12345\n")}) {
        fs::create_directories(fs::path(path).parent_path());
        std::ofstream(path) << text;
        testing::internal::CaptureStderr();
        DrawnBefore d = openDrawnBefore(path, "x");
        const std::string said = testing::internal::GetCapturedStderr();
        EXPECT_NE(said.find("is not a list of first draws"), std::string::npos) << text;
        EXPECT_FALSE(wasDrawnBefore(d, variant(0))) << text;
        EXPECT_TRUE(d.lists.front().keys.empty()) << text;
        saveDrawnBefore(d);
        EXPECT_EQ(openDrawnBefore(path, "x").lists.size(), 1u) << "not rewritten: " << text;
    }
}

TEST_F(DrawnBeforeFile, NothingIsWrittenWithoutAPathOrAChange) {
    DrawnBefore memory = openDrawnBefore("", "x");
    noteDrawn(memory, variant(0));
    EXPECT_TRUE(wasDrawnBefore(memory, variant(0))) << "known for this run still";
    saveDrawnBefore(memory);
    DrawnBefore unchanged = openDrawnBefore(path, "x");
    saveDrawnBefore(unchanged);
    EXPECT_FALSE(fs::exists(path));
}

TEST(DrawnBeforeIdentity, NamesTheDriverAndEveryStagesSpirv) {
    VkPhysicalDeviceProperties device{};
    device.driverVersion = 7;
    const std::vector<std::vector<uint32_t>> spirv{{1, 2, 3}, {4}};
    const std::string id = drawnBeforeIdentity(device, spirv);
    EXPECT_EQ(drawnBeforeIdentity(device, spirv), id);
    EXPECT_NE(drawnBeforeIdentity(device, {{1, 2, 3}, {5}}), id) << "one word of one stage";
    EXPECT_NE(drawnBeforeIdentity(device, {{1, 2}, {3, 4}}), id) << "the same words, split otherwise";
    VkPhysicalDeviceProperties other = device;
    other.driverVersion = 8;
    EXPECT_NE(drawnBeforeIdentity(other, spirv), id);
    other = device;
    other.pipelineCacheUUID[3] = 1;
    EXPECT_NE(drawnBeforeIdentity(other, spirv), id);
}

}  // namespace
}  // namespace tp3
