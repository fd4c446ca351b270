# The on-disk pipeline cache: a corrupt, truncated or foreign file is discarded with a one-line
# warning, the frame is still right, and the file is rebuilt valid.
set(cache_home ${OUT}/pipeline-cache-test)
set(cache_file ${cache_home}/tp3/pipeline-cache.bin)
file(REMOVE_RECURSE ${cache_home})
function(dump out_png expect_warning)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${cache_home}
                  ${DUMP} --validate --keys "i t" --out ${out_png}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tp3-dump failed (${rc}): ${out}${err}")
  endif()
  if(expect_warning AND NOT err MATCHES "warning: pipeline cache .* is ${expect_warning}.*rebuilt")
    message(FATAL_ERROR "no warning naming '${expect_warning}': ${err}")
  endif()
  if(NOT expect_warning AND err MATCHES "warning")
    message(FATAL_ERROR "unexpected warning: ${err}")
  endif()
endfunction()
function(same a b)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a} ${b} RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "${b} differs from ${a}")
  endif()
endfunction()

dump(${OUT}/pc_fresh.png "")
if(NOT EXISTS ${cache_file})
  message(FATAL_ERROR "no pipeline cache was saved at ${cache_file}")
endif()
dump(${OUT}/pc_warm.png "")
same(${OUT}/pc_fresh.png ${OUT}/pc_warm.png)

file(WRITE ${cache_file} "not a pipeline cache, just some text that is long enough to parse")
dump(${OUT}/pc_corrupt.png "corrupt header size|unknown header version|made by another")
same(${OUT}/pc_fresh.png ${OUT}/pc_corrupt.png)

file(WRITE ${cache_file} "short")
dump(${OUT}/pc_truncated.png "truncated")
same(${OUT}/pc_fresh.png ${OUT}/pc_truncated.png)

# After a bad file the cache is rewritten and trusted again.
dump(${OUT}/pc_again.png "")
same(${OUT}/pc_fresh.png ${OUT}/pc_again.png)
