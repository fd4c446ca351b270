# The libFuzzer targets, a project of their own because libFuzzer needs clang while the main
# build uses g++. cmake/fuzz.cmake builds it (ExternalProject, clang++) into <build>/fuzz/ and
# runs each target a few seconds in ctest (label fuzz); tests/fuzz/README.md runs them longer.
#
# The scene and file libraries (engine/scene/*.cpp and engine/io/*.cpp: the state-file and
# texture loaders and what they call) is compiled here with coverage, ASan and UBSan; any UBSan report is fatal so
# libFuzzer records it like a crash. libspng, which decodes the textures, is Debian's shared
# library, uninstrumented: the fuzzer steers by our side of it (the limits, the error paths, the
# row-by-row decoding, the mip chain); libspng itself is fuzzed upstream (OSS-Fuzz).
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

file(GLOB TP3_SCENE_SOURCES CONFIGURE_DEPENDS ${TP3_SOURCE_DIR}/engine/scene/*.cpp ${TP3_SOURCE_DIR}/engine/io/*.cpp)
add_library(tp3_fuzz_scene STATIC ${TP3_SCENE_SOURCES})
target_include_directories(tp3_fuzz_scene PUBLIC ${TP3_SOURCE_DIR}/engine)
target_compile_definitions(tp3_fuzz_scene PUBLIC TP3_SOURCE_DIR="${TP3_SOURCE_DIR}" GLM_FORCE_RADIANS)
target_compile_options(tp3_fuzz_scene PRIVATE -fsanitize=fuzzer-no-link ${TP3_FUZZ_SAN})
target_link_libraries(tp3_fuzz_scene PUBLIC glm::glm nlohmann_json::nlohmann_json PkgConfig::SPNG)

foreach(name fuzz_state fuzz_texture)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -Wall -Wextra -fsanitize=fuzzer ${TP3_FUZZ_SAN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${TP3_FUZZ_SAN})
  target_link_libraries(${name} PRIVATE tp3_fuzz_scene)
endforeach()
