# One bad-input test, with cmake -P (cmake/badinput.cmake):
#   CMD        the command (a ;-list); a leading VAR=value... is passed through `cmake -E env`
#   EXPECT     its exit code
#   PATTERN    a regex its output (stdout then stderr) must match
#   PREFIX     (optional) the program's message prefix, e.g. "tp3-dump: ": exactly one line of
#              the output may start with it (one clear message, not a cascade)
#   UNCHANGED  (optional) files the user gave (inputs, and outputs that already existed): each
#              must be byte for byte what it was before the run
#   SENTINELS  (optional) output files to create first with known content, then check UNCHANGED
#              like the others (a failed run must not truncate or overwrite them)
# Any sanitizer report or validation message in the output fails the test too.
foreach(v CMD SENTINELS UNCHANGED)
  list(REMOVE_ITEM ${v} "")
endforeach()

foreach(f ${SENTINELS})
  get_filename_component(dir ${f} DIRECTORY)
  file(MAKE_DIRECTORY ${dir})
  file(WRITE ${f} "sentinel: a run that fails must leave this file alone\n")
endforeach()
set(files ${UNCHANGED} ${SENTINELS})
foreach(f ${files})
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "${f} does not exist before the run")
  endif()
  file(SHA256 ${f} before_${f})
endforeach()

execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
message("${all}")
if(NOT rc EQUAL EXPECT)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT}")
endif()
if(PATTERN AND NOT all MATCHES "${PATTERN}")
  message(FATAL_ERROR "output does not match '${PATTERN}'")
endif()
if(PREFIX)
  string(REGEX MATCHALL "(^|\n)${PREFIX}" lines "${all}")
  list(LENGTH lines count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "${count} lines start with '${PREFIX}', expected one message")
  endif()
endif()
foreach(bad "AddressSanitizer" "LeakSanitizer" "runtime error:" "\\[validation ")
  if(all MATCHES "${bad}")
    message(FATAL_ERROR "the output has '${bad}'")
  endif()
endforeach()
foreach(f ${files})
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "${f} was deleted by the run")
  endif()
  file(SHA256 ${f} after)
  if(NOT "${after}" STREQUAL "${before_${f}}")
    message(FATAL_ERROR "${f} was modified by the run")
  endif()
endforeach()
