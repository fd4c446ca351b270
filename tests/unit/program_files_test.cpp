// Where the programs find their files (engine/io/program_files.h): the variable, else the
// folder beside the executable if it holds the marker, else the build's.
#include "io/program_files.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "../platform.h"

namespace tp3 {
namespace {

namespace fs = std::filesystem;

struct ProgramFiles : ::testing::Test {
    fs::path beside = fs::temp_directory_path() / ("tp3-program-files-" + std::to_string(test::processId()));
    FilesLookup lookup{"TP3_TEST_FILES_DIR", "shaders", "model.vert.spv", "/built/shaders"};
    void SetUp() override {
        fs::remove_all(beside);
        fs::create_directories(beside / "shaders");
        test::unsetEnv(lookup.variable);
    }
    void TearDown() override {
        test::unsetEnv(lookup.variable);
        fs::remove_all(beside);
    }
    void mark() { std::ofstream(beside / "shaders" / "model.vert.spv") << "x"; }
};

TEST_F(ProgramFiles, TheBuildsFolderWhereNothingBesideHoldsTheMarker) {
    EXPECT_EQ(filesDirectory(lookup, beside.generic_string()), "/built/shaders");  // shaders/ is empty
    EXPECT_EQ(filesDirectory(lookup, ""), "/built/shaders");
}

TEST_F(ProgramFiles, TheFolderBesideTheExecutableWhenItHoldsTheMarker) {
    mark();
    EXPECT_EQ(filesDirectory(lookup, beside.generic_string()), (beside / "shaders").generic_string());
}

TEST_F(ProgramFiles, TheVariableFirst) {
    mark();
    test::setEnv(lookup.variable, "/from/the/variable");
    EXPECT_EQ(filesDirectory(lookup, beside.generic_string()), "/from/the/variable");
    test::setEnv(lookup.variable, "");  // empty: as if unset
    EXPECT_EQ(filesDirectory(lookup, beside.generic_string()), (beside / "shaders").generic_string());
}

TEST_F(ProgramFiles, NoVariableWhenNoneIsNamed) {
    mark();
    FilesLookup optionOnly = lookup;
    optionOnly.variable = nullptr;
    EXPECT_EQ(filesDirectory(optionOnly, beside.generic_string()), (beside / "shaders").generic_string());
}

TEST(ExecutableDirectory, HoldsThisTestProgram) {
    const std::string dir = executableDirectory();
    ASSERT_FALSE(dir.empty());
    EXPECT_TRUE(fs::exists(fs::path(dir) / "tp3_unit_tests") || fs::exists(fs::path(dir) / "tp3_unit_tests.exe")) << dir;
}

}  // namespace
}  // namespace tp3
