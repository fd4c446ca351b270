cmake_minimum_required(VERSION 3.25)
project(tp3 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TP3_BUILD_TESTS "Build the test suite" ON)

# glslang's exported targets name Threads::Threads, so Threads must come first.
find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 2.1 REQUIRED CONFIG)  # header-only (libcli11-dev): the programs' options
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)

# Vulkan structs are written `VkFooInfo info{VK_STRUCTURE_TYPE_FOO}` (the rest zeroed on purpose),
# which -Wmissing-field-initializers would flag on every line.
set(TP3_WARNINGS -Wall -Wextra -Wno-missing-field-initializers)

# Every test pins lavapipe (so a machine with another driver still tests the same thing), runs
# with the validation layer, and keeps its pipeline cache inside the build tree.
set(TP3_LAVAPIPE_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json)
set(TP3_TEST_ENV
  VK_DRIVER_FILES=${TP3_LAVAPIPE_ICD}
  VK_ICD_FILENAMES=${TP3_LAVAPIPE_ICD}
  TP3_VALIDATE=1
  LP_NUM_THREADS=2
  XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache)

# Sanitizer builds (TP3_SANITIZE): flags that must apply to every target, so before them.
include(cmake/sanitizers.cmake OPTIONAL)

# ---- shaders: one custom command per stage, includes as dependencies ----
set(TP3_SHADER_DIR ${CMAKE_BINARY_DIR}/shaders)
file(GLOB TP3_SHADER_INCLUDES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*.glsl)
file(GLOB TP3_SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/shaders/*.vert
  ${CMAKE_SOURCE_DIR}/shaders/*.geom
  ${CMAKE_SOURCE_DIR}/shaders/*.frag)
set(TP3_SPIRV)
foreach(src ${TP3_SHADER_SOURCES})
  get_filename_component(name ${src} NAME)
  set(spv ${TP3_SHADER_DIR}/${name}.spv)
  add_custom_command(
    OUTPUT ${spv}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${TP3_SHADER_DIR}
    COMMAND Vulkan::glslangValidator --target-env vulkan1.3 -I${CMAKE_SOURCE_DIR}/shaders
            -o ${spv} ${src}
    DEPENDS ${src} ${TP3_SHADER_INCLUDES}
    COMMENT "glslang ${name}"
    VERBATIM)
  list(APPEND TP3_SPIRV ${spv})
endforeach()
add_custom_target(tp3_shaders ALL DEPENDS ${TP3_SPIRV})

# ---- engine ----
file(GLOB TP3_ENGINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/engine/*/*.cpp)
add_library(tp3_engine STATIC ${TP3_ENGINE_SOURCES})
target_include_directories(tp3_engine PUBLIC ${CMAKE_SOURCE_DIR}/engine)
target_compile_options(tp3_engine PRIVATE ${TP3_WARNINGS})
# The programs find their SPIR-V through an absolute build-tree path (overridable with
# TP3_SHADER_DIR at run time), so nothing depends on the working directory.
target_compile_definitions(tp3_engine PUBLIC
  TP3_SHADER_DIR="${TP3_SHADER_DIR}"
  TP3_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GLM_FORCE_RADIANS)
target_link_libraries(tp3_engine PUBLIC
  Vulkan::Vulkan glm::glm nlohmann_json::nlohmann_json PkgConfig::SPNG
  Threads::Threads)
add_dependencies(tp3_engine tp3_shaders)
# The run-time shader compiler (engine/gpu/shader_compiler.cpp, key v) is part of the engine so
# the unit tests can call it headless. Threads was found first (glslang's targets name it).
find_package(glslang REQUIRED)
target_link_libraries(tp3_engine PUBLIC
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)

# ---- tools ----
# The command-line reader of the five programs (CLI11 behind it, compiled here once).
add_library(tp3_cli STATIC tools/cli_args.cpp)
target_include_directories(tp3_cli PUBLIC ${CMAKE_SOURCE_DIR}/tools)
target_compile_options(tp3_cli PRIVATE ${TP3_WARNINGS})
target_link_libraries(tp3_cli PUBLIC tp3_engine PRIVATE CLI11::CLI11)

add_executable(tp3-dump tools/tp3_dump.cpp tools/bench/dump_bench.cpp)
target_compile_options(tp3-dump PRIVATE ${TP3_WARNINGS})
target_link_libraries(tp3-dump PRIVATE tp3_cli)

# On Windows (tools/build-windows.sh) the programs run through Wine: TP3_RUN goes before each
# program a test script runs (CMake adds the emulator itself to gtest's and add_test's own).
set(TP3_RUN "")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  set(TP3_RUN "${CMAKE_CROSSCOMPILING_EMULATOR};")
endif()

include(cmake/artifacts.cmake)          # failed image comparisons' images, for the tests below
include(cmake/textures.cmake)
include(cmake/window.cmake)
include(cmake/bench.cmake OPTIONAL)    # tp3-bench: accuracy against time
include(cmake/remise.cmake)            # remise.zip, the course's hand-in
include(cmake/badinput.cmake OPTIONAL)  # bad-input, display-loss and soak tests
include(cmake/install.cmake)           # cmake --install: the programs with their files beside them
# The Windows build (tools/build-windows.sh) leaves out what needs Linux: tinyexr (not built
# for it), the figures' maker (posix_spawn) and libFuzzer (clang).
if(NOT WIN32)
  include(cmake/exr.cmake)               # OpenEXR output of float frames (tinyexr)
  include(cmake/figures.cmake OPTIONAL)  # the statement's figures, rendered
  include(cmake/fuzz.cmake OPTIONAL)     # libFuzzer targets for the loaders
endif()

if(TP3_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COMMAND tp3_label_sanitized_tests)
  tp3_label_sanitized_tests()  # label asan in the sanitizer build (cmake/sanitizers.cmake)
endif()
