# The failure artifacts of the image comparisons (tests/artifacts.h): one writer, linked by every
# test program that compares images. Included by CMakeLists.txt before the files that define
# those programs (cmake/window.cmake, cmake/figures.cmake, tests/).
if(NOT TP3_BUILD_TESTS)
  return()
endif()
# build/test-artifacts/<test name>/ in build/ and, through CMakePresets.json, in build-asan/ too:
# CI uploads that one folder when a run fails (.github/workflows/ci.yml). Another build tree
# keeps its own, under itself.
set(TP3_TEST_ARTIFACT_DIR ${CMAKE_BINARY_DIR}/test-artifacts CACHE PATH
    "Where failed image comparisons write expected.png, actual.png and diff.png")
add_library(tp3_test_artifacts STATIC ${CMAKE_SOURCE_DIR}/tests/artifacts.cpp)
target_include_directories(tp3_test_artifacts PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_compile_options(tp3_test_artifacts PRIVATE ${TP3_WARNINGS})
target_compile_definitions(tp3_test_artifacts PRIVATE TP3_TEST_ARTIFACT_DIR="${TP3_TEST_ARTIFACT_DIR}")
target_link_libraries(tp3_test_artifacts PUBLIC tp3_engine)
