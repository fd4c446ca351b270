# Runs CMD (a ;-list whose "%OUT%" becomes the PNG path) with LP_NUM_THREADS=1, then 2, then
# checks with COMPARE (png_compare) that the two frames are identical byte for byte: llvmpipe's
# threads shade in another order, and the result must not depend on it. PATTERN, when given,
# must match each run's output, ABSENT must not.
include(${CMAKE_CURRENT_LIST_DIR}/run_check.cmake)
foreach(threads 1 2)
  set(png ${OUT}_${threads}threads.png)
  file(REMOVE ${png})
  string(REPLACE "%OUT%" "${png}" cmd "${CMD}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env LP_NUM_THREADS=${threads} ${cmd}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("LP_NUM_THREADS=${threads}:\n${out}${err}")
  check_run("${rc}" 0 "${out}${err}" " with LP_NUM_THREADS=${threads}")
endforeach()
execute_process(COMMAND ${COMPARE} ${OUT}_2threads.png ${OUT}_1threads.png 0 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the frame differs between 1 and 2 llvmpipe threads")
endif()
