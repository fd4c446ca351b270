# The libFuzzer targets, a project of their own because libFuzzer needs clang while the main
# build uses g++. cmake/fuzz.cmake builds it (ExternalProject, clang++) into <build>/fuzz/ and
# runs each target a few seconds in ctest (label fuzz); tests/fuzz/README.md runs them longer.
#
# The scene library (engine/scene/*.cpp, which holds the state-file and texture loaders and what
# they call) and stb_image are compiled here with coverage, ASan and UBSan; any UBSan report is
# fatal so libFuzzer records it like a crash.
cmake_minimum_required(VERSION 3.25)
project(tp3_fuzz LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "tests/fuzz needs clang (libFuzzer); configure it with "
                      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
get_filename_component(TP3_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)

set(TP3_FUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

file(GLOB TP3_SCENE_SOURCES CONFIGURE_DEPENDS ${TP3_SOURCE_DIR}/engine/scene/*.cpp)
add_library(tp3_fuzz_scene STATIC ${TP3_SCENE_SOURCES} stb_image_impl.c)
target_include_directories(tp3_fuzz_scene PUBLIC ${TP3_SOURCE_DIR}/engine)
target_include_directories(tp3_fuzz_scene SYSTEM PRIVATE /usr/include/stb)
target_compile_definitions(tp3_fuzz_scene PUBLIC TP3_SOURCE_DIR="${TP3_SOURCE_DIR}" GLM_FORCE_RADIANS)
target_compile_options(tp3_fuzz_scene PRIVATE -fsanitize=fuzzer-no-link ${TP3_FUZZ_SAN})
target_link_libraries(tp3_fuzz_scene PUBLIC glm::glm nlohmann_json::nlohmann_json PkgConfig::SPNG)
# For a PNG whose first IDAT chunk is empty (regressions_texture/png_empty_idat.png), stb_image
# 2.27 computes NULL + 0 and calls memcpy(NULL, p, 0) before anything was allocated: undefined in
# the letter of C, harmless in practice, and not ours. Those two checks are off for stb_image
# only; every other UBSan check, and ASan, stay on for it.
set_source_files_properties(stb_image_impl.c PROPERTIES
  COMPILE_OPTIONS "-fno-sanitize=pointer-overflow,nonnull-attribute")

foreach(name fuzz_state fuzz_texture)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -Wall -Wextra -fsanitize=fuzzer ${TP3_FUZZ_SAN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${TP3_FUZZ_SAN})
  target_link_libraries(${name} PRIVATE tp3_fuzz_scene)
endforeach()
