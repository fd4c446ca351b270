# Runs CMD (a ;-list) and checks its exit code is EXPECT, its output matches PATTERN and, when
# given, does not match ABSENT.
# ctest alone can check either the exit code or the output, not both.
include(${CMAKE_CURRENT_LIST_DIR}/run_check.cmake)
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
check_run("${rc}" "${EXPECT}" "${out}${err}" "")
