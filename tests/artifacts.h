// What a failed image comparison leaves for a maintainer to open (as Filament's renderdiff and
// wgpu's image tests do): expected.png, actual.png and diff.png in one folder per test, under
// build/test-artifacts/, the folder's path printed with the failure. Every image comparison of
// the suite writes through here: the oracle and über-vs-specialized comparisons
// (tests/render/compare.h), window against tp3-dump (tests/window/png_compare.cpp) and the
// figures (tests/figures/figures_check.cpp).
#pragma once
#include <filesystem>
#include <string>
#include <vector>
#include "io/image.h"

namespace tp3::test {

// $TP3_TEST_ARTIFACTS when set and not empty (the self-test points it at a scratch folder), else
// TP3_TEST_ARTIFACT_DIR, set by CMake (cmake/artifacts.cmake): build/test-artifacts.
std::filesystem::path artifactRoot();

// The name under which a program (not a gtest) files its artifacts: $TP3_TEST_NAME, which
// CMake sets per test to the ctest name, else `fallback` (the program run by hand).
std::string testNameFromEnvironment(const std::string& fallback);

// Per pixel, the largest difference of the four channels, on a colour scale that makes 1/255
// plainly visible: blue (1), cyan (about 4), green (16), yellow (64), red (255). Equal pixels show
// the expected image dimmed to a quarter (at most 64 a channel), so the scene stays legible;
// `ignored` pixels (those a comparison skips, e.g. the oracle's edges; may be null) are dark
// magenta; a pixel only one image has (sizes differ) is red. A legend strip below labels the
// scale. The image is as wide as the wider input, or the legend.
ImageRGBA8 diffImage(const ImageRGBA8& expected, const ImageRGBA8& actual,
                     const std::vector<bool>* ignored = nullptr);

// Writes expected.png, actual.png and diff.png into artifactRoot()/test[/label] and returns that
// folder. The test's folder is emptied by its first write in a process, so what is there is
// this run's; `label` tells apart the comparisons of one test (a test that compares several
// images). Characters other than letters, digits, '.', '-' and '_' become '_'. Never throws:
// a folder that cannot be written is reported in the returned note instead.
struct Artifacts {
    std::filesystem::path folder;
    std::string note;  // "expected.png, actual.png and diff.png are in FOLDER", or why not
};
Artifacts writeComparisonArtifacts(const std::string& test, const std::string& label,
                                   const ImageRGBA8& expected, const ImageRGBA8& actual,
                                   const std::vector<bool>* ignored = nullptr);

}  // namespace tp3::test
