# Runs CMD (a ;-list) and checks its exit code is EXPECT, its output matches PATTERN and, when
# given, does not match ABSENT.
# ctest alone can check either the exit code or the output, not both.
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL EXPECT)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT}")
endif()
if(PATTERN AND NOT "${out}${err}" MATCHES "${PATTERN}")
  message(FATAL_ERROR "output does not match '${PATTERN}'")
endif()
if(ABSENT AND "${out}${err}" MATCHES "${ABSENT}")
  message(FATAL_ERROR "output matches '${ABSENT}', which it must not")
endif()
