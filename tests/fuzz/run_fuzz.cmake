# One bounded fuzzing run, with cmake -P (the ctests of cmake/fuzz.cmake):
#   FUZZER       the libFuzzer binary
#   CORPUS       the checked-in seed corpus: read only (libFuzzer writes new inputs to the first
#                directory it is given, which is WORK/corpus, never this one)
#   REGRESSIONS  (optional) a folder of inputs that once crashed: each is run once first
#   DICT         (optional) a libFuzzer dictionary
#   WORK         scratch folder (new inputs, crash files), emptied first
#   SECONDS      -max_total_time; the seed is fixed (-seed=1)
# Prints the number of executions; fails on a crash, a leak, a timeout or an out-of-memory, and
# says which input to turn into a regression test.
foreach(v FUZZER CORPUS WORK SECONDS)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "run_fuzz.cmake: ${v} is not set")
  endif()
endforeach()
get_filename_component(name ${FUZZER} NAME)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
# A slow input (seconds) or a huge allocation is a finding too, not only a crash. The limits
# leave room for what loadTexture accepts: a 16384x16384 PNG decodes into 1 GiB of RGBA8, and
# the row-by-row growth of that buffer holds up to 1.5 GiB for a moment.
set(limits -timeout=10 -rss_limit_mb=4096 -malloc_limit_mb=4096)

if(REGRESSIONS)
  file(GLOB inputs ${REGRESSIONS}/*)
  list(FILTER inputs EXCLUDE REGEX "README")
  if(inputs)
    list(LENGTH inputs count)
    execute_process(COMMAND ${FUZZER} ${limits} ${inputs}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message("${out}${err}")
      message(FATAL_ERROR "${name}: a regression input fails again (exit ${rc})")
    endif()
    message("${name}: the ${count} regression input(s) of ${REGRESSIONS} pass")
  endif()
endif()

set(dict)
if(DICT)
  set(dict -dict=${DICT})
endif()
execute_process(
  COMMAND ${FUZZER} -seed=1 -max_total_time=${SECONDS} -print_final_stats=1 ${limits} ${dict}
          -artifact_prefix=${WORK}/ ${WORK}/corpus ${CORPUS}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(log "${out}${err}")
file(WRITE ${WORK}/fuzz.log "${log}")
string(REGEX MATCH "stat::number_of_executed_units: +([0-9]+)" _ "${log}")
set(runs "${CMAKE_MATCH_1}")
string(REGEX MATCH "stat::peak_rss_mb: +([0-9]+)" _ "${log}")
set(rss "${CMAKE_MATCH_1}")
# The last status line has the final coverage and corpus size.
string(REGEX MATCHALL "cov: [0-9]+ ft: [0-9]+ corp: [0-9]+" status "${log}")
list(POP_BACK status last)
string(REGEX MATCH "cov: ([0-9]+) ft: ([0-9]+) corp: ([0-9]+)" _ "${last}")
set(cov "${CMAKE_MATCH_1}")
set(corp "${CMAKE_MATCH_3}")
if(NOT rc EQUAL 0)
  # The report is at the end; the whole log is in WORK/fuzz.log.
  string(LENGTH "${log}" length)
  if(length GREATER 20000)
    math(EXPR from "${length} - 20000")
    string(SUBSTRING "${log}" ${from} -1 log)
  endif()
  message("${log}")
  file(GLOB found ${WORK}/crash-* ${WORK}/leak-* ${WORK}/timeout-* ${WORK}/oom-* ${WORK}/slow-unit-*)
  message(FATAL_ERROR "${name} failed (exit ${rc}) after ${runs} executions; the input: ${found}\n"
          "Reproduce with: ${FUZZER} <input>. Once fixed, copy the input into "
          "${REGRESSIONS} and add a test to tests/unit/regression_test.cpp.")
endif()
if(NOT runs)
  message("${log}")
  message(FATAL_ERROR "${name}: no execution count in the output")
endif()
message("${name}: ${runs} executions in ${SECONDS} s (seed 1), coverage ${cov} edges, "
        "${corp} inputs in the corpus, peak RSS ${rss} MB; no crash")
