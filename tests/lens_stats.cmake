# tp3-dump --lens-stats: the line's exact form, and numbers that make sense: a finely tessellated
# Phong sphere is within a few 1/255 of its true shape, Lambert's flat facets far from it, and
# both count the same covered pixels (the same silhouette). The Direct3D spot (key s): the
# OpenGL spot's hard edge falls on other pixels for a mesh, at any tessellation, so its max is
# that edge's. DUMP is tp3-dump, OUT a folder.
function(lens_stats result)
  execute_process(COMMAND ${DUMP} ${ARGN} --lens-stats --out ${OUT}/lens_stats.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "tp3-dump exited ${rc}")
  endif()
  set(num "[0-9]+\\.[0-9][0-9]")
  set(line "lens: RMSE (${num}), max ([0-9]+) \\(1/255\\) over ([0-9]+) covered pixels; frame (${num}) ms, exact (${num}) ms")
  string(REGEX MATCHALL "\nlens: " lines "\n${out}")  # the prefix only: the line holds a ;
  list(LENGTH lines count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "expected exactly one lens line, found ${count}")
  endif()
  if(NOT "${out}" MATCHES "wrote [^\n]*\n${line}\n$")
    message(FATAL_ERROR "the lens line is not the last line or not of the form 'lens: RMSE 2.28, max 17 (1/255) over 123456 covered pixels; frame 1.62 ms, exact 3.10 ms'")
  endif()
  set(${result} "${CMAKE_MATCH_1};${CMAKE_MATCH_2};${CMAKE_MATCH_3};${CMAKE_MATCH_4};${CMAKE_MATCH_5}" PARENT_SCOPE)
endfunction()

set(common --size 320x240 --keys "m m s" --state-out ${OUT}/lens_stats.json)
lens_stats(phong ${common} --keys "2 2 2")  # tessellation 256
lens_stats(lambert ${common} --keys "i")      # Lambert, the default tessellation
list(GET phong 1 phongMax)
list(GET phong 2 phongPixels)
list(GET lambert 0 lambertRmse)
list(GET lambert 1 lambertMax)
list(GET lambert 2 lambertPixels)
list(GET lambert 4 exactMs)
if(phongPixels LESS 10000)
  message(FATAL_ERROR "the sphere covers ${phongPixels} pixels off the silhouette, expected a good part of 320x240")
endif()
if(phongMax GREATER 3)
  message(FATAL_ERROR "Phong at tessellation 256: max ${phongMax}/255, expected a few 1/255 at most")
endif()
if(lambertMax LESS 20 OR lambertMax LESS_EQUAL phongMax)
  message(FATAL_ERROR "Lambert at tessellation 32: max ${lambertMax}/255, expected well above Phong's ${phongMax}")
endif()
if(lambertRmse LESS 1.0)
  message(FATAL_ERROR "Lambert's RMSE ${lambertRmse} is too small for flat facets")
endif()
math(EXPR spread "${phongPixels} - ${lambertPixels}")
if(spread GREATER 2000 OR spread LESS -2000)
  message(FATAL_ERROR "covered pixels differ too much: ${phongPixels} and ${lambertPixels}")
endif()
if(exactMs STREQUAL "0.00")
  message(FATAL_ERROR "the exact image's time is 0: no timestamps?")
endif()
