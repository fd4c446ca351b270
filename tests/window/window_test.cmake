# One window test, run with cmake -P:
#   BREAK_SHADERS  (optional) copy SHADERS there and append a syntax error to its lighting.glsl;
#                  "@LINE@" in PATTERN becomes that error's line number
#   WINDOW         the command (a ;-list); its exit code must be EXPECT and its output
#                  (stdout then stderr) must match PATTERN and (optional) must not match REJECT
#   DUMP           (optional) the reference command, which must exit 0
#   COMPARE        (optional) [emulator] png_compare A B, which must exit 0; A and B are deleted first so a
#                  file left by an earlier run cannot pass for this run's
#   RASTERIZER_THREADS (optional, ON) the output must hold the rasterizer-thread line of the
#                  case this run is in (engine/gpu/rasterizer_threads.cpp), not any of its forms:
#                  a refusal, or threads left alone where they should be kept apart, fail
foreach(v WINDOW DUMP COMPARE)
  # Empty list elements (unset options) must not become empty arguments.
  list(REMOVE_ITEM ${v} "")
endforeach()

if(BREAK_SHADERS)
  file(REMOVE_RECURSE ${BREAK_SHADERS})
  file(COPY ${SHADERS}/ DESTINATION ${BREAK_SHADERS})
  file(READ ${BREAK_SHADERS}/lighting.glsl text)
  string(REGEX MATCHALL "\n" newlines "${text}")
  list(LENGTH newlines count)
  math(EXPR line "${count} + 1")
  file(APPEND ${BREAK_SHADERS}/lighting.glsl "this is not GLSL;\n")
  string(REPLACE "@LINE@" "${line}" PATTERN "${PATTERN}")
endif()

if(COMPARE)
  # The last two (an emulator may come before the comparer).
  list(LENGTH COMPARE n)
  math(EXPR first "${n} - 2")
  list(SUBLIST COMPARE ${first} 2 images)
  file(REMOVE ${images})
endif()

execute_process(COMMAND ${WINDOW} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
include(${CMAKE_CURRENT_LIST_DIR}/../run_check.cmake)
set(ABSENT "${REJECT}")  # run_check's name for it
check_run("${rc}" "${EXPECT}" "${out}${err}" "")

if(RASTERIZER_THREADS)
  if(NOT "${out}${err}" MATCHES "\n([0-9]+) rasterizer threads?[ ,:]")
    message(FATAL_ERROR "no rasterizer-thread line")
  endif()
  set(threads ${CMAKE_MATCH_1})
  if(DEFINED ENV{LP_NUM_THREADS} AND NOT threads EQUAL "$ENV{LP_NUM_THREADS}")
    message(FATAL_ERROR "${threads} rasterizer threads, but LP_NUM_THREADS=$ENV{LP_NUM_THREADS}")
  endif()
  # nproc counts the cores this process may run on, as tp3's sched_getaffinity does.
  execute_process(COMMAND nproc OUTPUT_VARIABLE cores OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(count "${threads} rasterizer threads?")
  if("$ENV{TP3_PIN_THREADS}" STREQUAL "0")
    set(want "${count} left to the scheduler \\(TP3_PIN_THREADS=0\\)")
  elseif(threads LESS 2 OR threads GREATER cores)
    set(want "${count} for ${cores} cores?: left to the scheduler")
  else()
    # One CPU per thread, each named (CMake's regexes have no {n}).
    math(EXPR more "${threads} - 1")
    string(REPEAT ", [0-9]+" ${more} others)
    set(want "${count}, llvmpipe-N kept on the N-th core \\(CPUs [0-9]+${others}; ")
  endif()
  if(NOT "${out}${err}" MATCHES "\n${want}")
    message(FATAL_ERROR "with ${threads} rasterizer threads, ${cores} cores and TP3_PIN_THREADS="
                        "'$ENV{TP3_PIN_THREADS}', the output lacks the line '${want}'")
  endif()
endif()

if(DUMP)
  execute_process(COMMAND ${DUMP} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "reference command failed (${rc}):\n${out}${err}")
  endif()
endif()
if(COMPARE)
  execute_process(COMMAND ${COMPARE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the window's frame differs from tp3-dump's")
  endif()
endif()
