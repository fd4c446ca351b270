# libFuzzer targets for the two loaders that read what a user hands the programs: the state file
# (tests/fuzz/fuzz_state.cpp) and texture images (tests/fuzz/fuzz_texture.cpp).
#
# libFuzzer needs clang and the main build uses g++, so tests/fuzz/ is a project of its own,
# built here with clang++ as an ExternalProject into <build>/fuzz/ as part of the normal build.
# ctest runs each target for TP3_FUZZ_SECONDS with a fixed seed, from the checked-in corpus
# (label fuzz); tests/fuzz/README.md says how to run them for longer.
# Debian 12: clang-14 and libclang-rt-14-dev (libFuzzer's and the sanitizers' run-time).
option(TP3_FUZZ "Build the libFuzzer targets (needs clang) and run each briefly in ctest" ON)
set(TP3_FUZZ_SECONDS 5 CACHE STRING "How long each fuzz ctest runs its target")

if(TP3_FUZZ)
  find_program(TP3_FUZZ_CXX NAMES clang++-14 clang++)
  find_program(TP3_FUZZ_CC NAMES clang-14 clang)
  if(NOT TP3_FUZZ_USABLE AND TP3_FUZZ_CXX AND TP3_FUZZ_CC)  # probed once, then cached
    # clang without libclang-rt-14-dev compiles but cannot link -fsanitize=fuzzer.
    set(probe ${CMAKE_BINARY_DIR}/CMakeFiles/tp3_fuzz_probe)
    file(WRITE ${probe}.cpp
      "#include <cstddef>\n#include <cstdint>\n"
      "extern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n")
    execute_process(COMMAND ${TP3_FUZZ_CXX} -fsanitize=fuzzer,address,undefined ${probe}.cpp -o ${probe}
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE probe_err)
    if(rc EQUAL 0)
      set(TP3_FUZZ_USABLE ON CACHE INTERNAL "clang++ links -fsanitize=fuzzer")
    endif()
  endif()
  if(NOT TP3_FUZZ_USABLE)
    message(FATAL_ERROR "TP3_FUZZ: no clang++ that links -fsanitize=fuzzer (${TP3_FUZZ_CXX}: "
                        "${probe_err}); Debian 12: apt-get install clang-14 libclang-rt-14-dev "
                        "(tools/install-deps.sh), or configure with -DTP3_FUZZ=OFF")
  endif()

  include(ExternalProject)
  set(TP3_FUZZ_DIR ${CMAKE_BINARY_DIR}/fuzz)
  ExternalProject_Add(tp3_fuzzers
    SOURCE_DIR ${CMAKE_SOURCE_DIR}/tests/fuzz
    BINARY_DIR ${TP3_FUZZ_DIR}
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS -DCMAKE_CXX_COMPILER=${TP3_FUZZ_CXX} -DCMAKE_C_COMPILER=${TP3_FUZZ_CC}
               -DCMAKE_BUILD_TYPE=RelWithDebInfo
    INSTALL_COMMAND ""
    # The engine sources it compiles are not this project's dependencies: let the inner build
    # decide what is out of date, every time (a no-op when nothing changed).
    BUILD_ALWAYS ON
    BUILD_BYPRODUCTS ${TP3_FUZZ_DIR}/fuzz_state ${TP3_FUZZ_DIR}/fuzz_texture)

  if(TP3_BUILD_TESTS)
    foreach(target state texture)
      add_test(NAME fuzz_${target} COMMAND ${CMAKE_COMMAND}
        -DFUZZER=${TP3_FUZZ_DIR}/fuzz_${target}
        -DCORPUS=${CMAKE_SOURCE_DIR}/tests/fuzz/corpus_${target}
        -DREGRESSIONS=${CMAKE_SOURCE_DIR}/tests/fuzz/regressions_${target}
        -DDICT=${CMAKE_SOURCE_DIR}/tests/fuzz/${target}.dict
        -DWORK=${CMAKE_BINARY_DIR}/fuzz-work/${target}
        -DSECONDS=${TP3_FUZZ_SECONDS}
        -P ${CMAKE_SOURCE_DIR}/tests/fuzz/run_fuzz.cmake)
      set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT 180)
    endforeach()
  endif()
endif()
