# TP3_SANITIZE=ON: every target of the tree (engine, tools, tests) is built with
# AddressSanitizer + UndefinedBehaviorSanitizer, and ctest runs each test with the options and
# suppressions of tests/sanitizers/. Included by CMakeLists.txt before any target, so the flags
# apply to all of them. `cmake --preset asan` (CMakePresets.json) or tools/run-sanitizers.sh.
#
# Only our code is instrumented: Mesa (lavapipe and its LLVM JIT), the Vulkan loader, the
# validation layer, GLFW and X11 are the system's uninstrumented libraries. ASan still sees
# their heap (malloc is intercepted process-wide), so LeakSanitizer reports what they keep
# at exit: tests/sanitizers/lsan.supp names those libraries, and only those.
option(TP3_SANITIZE "Build with -fsanitize=address,undefined and run the tests under them" OFF)

# In the sanitizer build every test also has the label asan (`ctest -L asan` there is the whole
# suite under the sanitizers): TP3_ASAN_LABEL goes into gtest_discover_tests' LABELS, whose tests
# exist only at ctest time, and tp3_label_sanitized_tests() labels the add_test() tests of the
# directory it is called from, at its end (CMake 3.25 sets test properties per directory).
set(TP3_ASAN_LABEL "")
if(TP3_SANITIZE)
  set(TP3_ASAN_LABEL asan)
endif()
function(tp3_label_sanitized_tests)
  get_property(tests DIRECTORY PROPERTY TESTS)
  if(TP3_SANITIZE AND tests)
    set_property(TEST ${tests} APPEND PROPERTY LABELS asan)
  endif()
endfunction()

if(TP3_SANITIZE)
  set(TP3_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer)
  add_compile_options(${TP3_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 under -fsanitize=address sees "maybe uninitialized" std::function members inside
  # libstdc++'s std::regex (engine/gpu/shader_compiler.cpp), a false positive of the
  # instrumentation that the normal build does not have (GCC's manual warns that sanitizers can
  # cause such warnings). The normal build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)

  set(TP3_SANITIZER_DIR ${CMAKE_SOURCE_DIR}/tests/sanitizers)
  # dlclose kept from unloading the Vulkan driver and layer (tests/sanitizers/keep_loaded.c says
  # why), compiled into every executable (an object, not an archive member: libasan's own dlclose
  # would satisfy the link first) and exported, so the loader's calls bind to it rather than to
  # libasan's.
  add_library(tp3_keep_loaded OBJECT ${TP3_SANITIZER_DIR}/keep_loaded.c)
  target_compile_options(tp3_keep_loaded PRIVATE -fno-sanitize=all)
  link_libraries(tp3_keep_loaded)
  add_link_options(-Wl,--export-dynamic-symbol=dlclose)
  # halt_on_error: the first report ends the process with a failure, so no test passes over
  # one. detect_leaks: LeakSanitizer at exit. print_stacktrace: UBSan gives the call chain.
  # The options are an environment variable because they must reach every process a test starts
  # (tp3 under xvfb-run, tp3-dump under cmake -P), not only the test's own.
  set(TP3_ASAN_OPTIONS
    "halt_on_error=1:abort_on_error=0:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:print_suppressions=0")
  set(TP3_LSAN_OPTIONS "suppressions=${TP3_SANITIZER_DIR}/lsan.supp:print_suppressions=0")
  set(TP3_UBSAN_OPTIONS
    "halt_on_error=1:print_stacktrace=1:suppressions=${TP3_SANITIZER_DIR}/ubsan.supp")
  # For a test that wants them in its ENVIRONMENT property (list form, as TP3_TEST_ENV).
  set(TP3_SANITIZER_ENV
    ASAN_OPTIONS=${TP3_ASAN_OPTIONS} LSAN_OPTIONS=${TP3_LSAN_OPTIONS}
    UBSAN_OPTIONS=${TP3_UBSAN_OPTIONS})

  # ctest reads this file with the build tree's test list and sets the variables in its own
  # environment, which every test inherits: no test definition needs to know about sanitizers.
  # A value already in the caller's environment wins (to try other options by hand).
  set(TP3_SANITIZER_CTEST ${CMAKE_BINARY_DIR}/tp3_sanitizer_env.cmake)
  file(WRITE ${TP3_SANITIZER_CTEST}
    "# Written by cmake/sanitizers.cmake: the sanitizer options for every test of this tree.\n"
    "if(NOT DEFINED ENV{ASAN_OPTIONS})\n  set(ENV{ASAN_OPTIONS} \"${TP3_ASAN_OPTIONS}\")\nendif()\n"
    "if(NOT DEFINED ENV{LSAN_OPTIONS})\n  set(ENV{LSAN_OPTIONS} \"${TP3_LSAN_OPTIONS}\")\nendif()\n"
    "if(NOT DEFINED ENV{UBSAN_OPTIONS})\n  set(ENV{UBSAN_OPTIONS} \"${TP3_UBSAN_OPTIONS}\")\nendif()\n")
  set_property(DIRECTORY ${CMAKE_SOURCE_DIR} APPEND PROPERTY TEST_INCLUDE_FILES ${TP3_SANITIZER_CTEST})
  message(STATUS "TP3_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on every target")

  # The canaries (label sanitize): a heap overflow, a signed overflow and a leak must each be
  # reported and fail their process, and a clean run must say nothing.
  if(TP3_BUILD_TESTS)
    add_executable(tp3_sanitizer_canary ${TP3_SANITIZER_DIR}/canary.cpp)
    foreach(case "heap|heap-buffer-overflow" "ub|signed integer overflow"
                 "leak|detected memory leaks" "clean|")
      string(REPLACE "|" ";" case "${case}")
      list(GET case 0 mode)
      list(GET case 1 pattern)
      add_test(NAME sanitizer_canary_${mode} COMMAND ${CMAKE_COMMAND}
        "-DCMD=$<TARGET_FILE:tp3_sanitizer_canary>;${mode}" "-DPATTERN=${pattern}"
        -P ${TP3_SANITIZER_DIR}/expect_report.cmake)
      set_tests_properties(sanitizer_canary_${mode} PROPERTIES LABELS sanitize)
    endforeach()
  endif()
endif()
