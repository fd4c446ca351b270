# tp3-bench (tools/tp3_bench.cpp, tools/bench/accuracy/): error against cost of the illumination
# models, against the exact reference of engine/reference/exact.h. The build does not run it:
# docs/bench/ is the committed output of one run (regenerate with
# `build/tp3-bench --out bench-out`, then copy what docs/bench/README.md lists).

# Run as a script (cmake -DCSV=file -DROWS=n -P cmake/bench.cmake), this file checks a
# results.csv instead: the columns in order, ROWS rows, every numeric field a finite number,
# and each of the comma-separated ILLUMINATIONS in some row.
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_minimum_required(VERSION 3.25)  # script mode starts with no policies set
  set(columns model segments tessellation illumination specular spot width height pixels
      triangles fragments frames gpu_ms_median gpu_ms_q1 gpu_ms_q3 gpu_ms_min gpu_ms_max
      cpu_ms_median cpu_ms_q1 cpu_ms_q3 cpu_ms_min cpu_ms_max interior_px rmse max_err p99_err
      over3_share silhouette_px silhouette_rmse silhouette_over3_share)
  set(text_columns model illumination specular spot)
  file(STRINGS "${CSV}" lines)
  list(LENGTH lines count)
  if(count EQUAL 0)
    message(FATAL_ERROR "${CSV}: empty or missing")
  endif()
  list(POP_FRONT lines header)
  string(REPLACE "," ";" header "${header}")
  if(NOT header STREQUAL columns)
    message(FATAL_ERROR "${CSV}: header is\n  ${header}\nexpected\n  ${columns}")
  endif()
  list(LENGTH lines rows)
  if(DEFINED ROWS AND NOT rows EQUAL ROWS)
    message(FATAL_ERROR "${CSV}: ${rows} rows, expected ${ROWS}")
  endif()
  list(LENGTH columns width)
  foreach(line IN LISTS lines)
    string(REPLACE "," ";" fields "${line}")
    list(LENGTH fields n)
    if(NOT n EQUAL width)
      message(FATAL_ERROR "${CSV}: ${n} fields instead of ${width} in: ${line}")
    endif()
    foreach(name value IN ZIP_LISTS columns fields)
      if(name IN_LIST text_columns)
        if(NOT value MATCHES "^[a-z0-9-]+$")
          message(FATAL_ERROR "${CSV}: ${name} '${value}' is not a name, in: ${line}")
        endif()
      elseif(NOT value MATCHES "^[0-9]+(\\.[0-9]+)?$")
        # nan, inf and negative times all fail here
        message(FATAL_ERROR "${CSV}: ${name} '${value}' is not a finite non-negative number, in: ${line}")
      endif()
    endforeach()
  endforeach()
  if(DEFINED ILLUMINATIONS)
    string(REPLACE "," ";" wanted "${ILLUMINATIONS}")
    foreach(ill IN LISTS wanted)
      set(found FALSE)
      foreach(line IN LISTS lines)
        string(REPLACE "," ";" fields "${line}")
        list(GET fields 3 value)
        if(value STREQUAL ill)
          set(found TRUE)
        endif()
      endforeach()
      if(NOT found)
        message(FATAL_ERROR "${CSV}: no row with illumination ${ill}")
      endif()
    endforeach()
  endif()
  message(STATUS "${CSV}: ${rows} rows, ${width} columns, all finite")
  return()
endif()
file(GLOB TP3_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/bench/accuracy/*.cpp)
add_executable(tp3-bench tools/tp3_bench.cpp ${TP3_BENCH_SOURCES})
target_compile_options(tp3-bench PRIVATE ${TP3_WARNINGS})
target_link_libraries(tp3-bench PRIVATE tp3_cli)

# ---- tests (label "bench") ----
# tests/CMakeLists.txt is added after this file, so TP3_TEST_ENV is not visible here: the
# environment is restated with the same values.
if(TP3_BUILD_TESTS)
  set(TP3_BENCH_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json)
  set(TP3_BENCH_TEST_ENV
    VK_DRIVER_FILES=${TP3_BENCH_ICD} VK_ICD_FILENAMES=${TP3_BENCH_ICD}
    TP3_VALIDATE=1 LP_NUM_THREADS=2)
  set(TP3_BENCH_TEST_DIR ${CMAKE_BINARY_DIR}/bench-test)

  # A tiny run (one model, one tessellation, a small frame: 3 illuminations x 4 light models,
  # and Lambert by derivatives: 13 cases) with validation on, then the CSV's columns and values
  # are checked.
  add_test(NAME bench_quick_run
           COMMAND $<TARGET_FILE:tp3-bench> --quick --only sphere --tess 16 --size 160x120
                   --no-plots --out ${TP3_BENCH_TEST_DIR})
  set_tests_properties(bench_quick_run PROPERTIES LABELS bench ENVIRONMENT "${TP3_BENCH_TEST_ENV}"
                       FIXTURES_SETUP tp3_bench TIMEOUT 120)
  add_test(NAME bench_csv_check
           COMMAND ${CMAKE_COMMAND} -DCSV=${TP3_BENCH_TEST_DIR}/results.csv -DROWS=13
                   -DILLUMINATIONS=lambert,lambert-derivatives,gouraud,phong
                   -P ${CMAKE_CURRENT_LIST_FILE})
  set_tests_properties(bench_csv_check PROPERTIES LABELS bench FIXTURES_REQUIRED tp3_bench TIMEOUT 30)

  # The command-line contract: misuse exits 2 with the message and the usage line.
  function(tp3_bench_cli_test name expect pattern)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${ARGN}" -DEXPECT=${expect}
             "-DPATTERN=${pattern}" -P ${CMAKE_SOURCE_DIR}/tests/expect_exit.cmake)
    set_tests_properties(${name} PROPERTIES LABELS bench ENVIRONMENT "${TP3_BENCH_TEST_ENV}")
  endfunction()
  set(bench $<TARGET_FILE:tp3-bench>)
  tp3_bench_cli_test(bench_help 0 "usage: tp3-bench.*--quick.*--only" ${bench} --help)
  tp3_bench_cli_test(bench_unknown_option 2 "unknown option '--frobnicate'.*usage: tp3-bench" ${bench} --frobnicate)
  tp3_bench_cli_test(bench_missing_value 2 "--out needs a value.*usage: tp3-bench" ${bench} --out)
  tp3_bench_cli_test(bench_bad_model 2 "unknown model 'dodecahedron'.*usage: tp3-bench" ${bench} --only dodecahedron)
  tp3_bench_cli_test(bench_bad_size 2 "--size.*usage: tp3-bench" ${bench} --size 0x0)
  tp3_bench_cli_test(bench_bad_size_overflow 2 "--size: each side must be in 1..16384, got .4294967297x1..*usage: tp3-bench"
                     ${bench} --size 4294967297x1)
  tp3_bench_cli_test(bench_bad_tess 2 "--tess: expected a count in 1..1024, got .x..*usage: tp3-bench" ${bench} --tess 8,x)
endif()
