# What expect_exit.cmake, same_frame_threads.cmake and window/window_test.cmake check of one
# run: its exit code is expected (context, e.g. "with LP_NUM_THREADS=2", goes in the message),
# its output matches PATTERN and, when ABSENT is given, does not match it.
function(check_run rc expected output context)
  if(NOT rc EQUAL expected)
    message(FATAL_ERROR "exit code ${rc}${context}, expected ${expected}")
  endif()
  if(PATTERN AND NOT "${output}" MATCHES "${PATTERN}")
    message(FATAL_ERROR "output does not match '${PATTERN}'${context}")
  endif()
  if(ABSENT AND "${output}" MATCHES "${ABSENT}")
    message(FATAL_ERROR "output matches '${ABSENT}'${context}, which it must not")
  endif()
endfunction()
