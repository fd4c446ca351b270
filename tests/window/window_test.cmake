# One window test, run with cmake -P:
#   BREAK_SHADERS  (optional) copy SHADERS there and append a syntax error to its lighting.glsl;
#                  "@LINE@" in PATTERN becomes that error's line number
#   WINDOW         the command (a ;-list); its exit code must be EXPECT and its output
#                  (stdout then stderr) must match PATTERN and (optional) must not match REJECT
#   DUMP           (optional) the reference command, which must exit 0
#   COMPARE        (optional) png_compare A B, which must exit 0; A and B are deleted first so a
#                  file left by an earlier run cannot pass for this run's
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
  list(SUBLIST COMPARE 1 2 images)
  file(REMOVE ${images})
endif()

execute_process(COMMAND ${WINDOW} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
include(${CMAKE_CURRENT_LIST_DIR}/../run_check.cmake)
set(ABSENT "${REJECT}")  # run_check's name for it
check_run("${rc}" "${EXPECT}" "${out}${err}" "")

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
