# remise.zip: made by the remise target, nothing from a build tree in it, and it builds and
# renders on its own. DUMP and COMPARE: this tree's tp3-dump and tp3_png_compare.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}${err}")
  endif()
  set(OUT "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --build ${BUILD_DIR} --target remise)
run(${CMAKE_COMMAND} -E tar tf ${ZIP})
foreach(wanted "Rapport.txt" "CMakeLists.txt" "shaders/lighting.glsl" "textures/de.png" "engine/render/renderer.cpp")
  string(FIND "${OUT}" "${wanted}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "remise.zip lacks ${wanted}")
  endif()
endforeach()
if(OUT MATCHES "(^|\n)build[^/\n]*/|CMakeCache.txt|\\.spv|\\.o\n")
  message(FATAL_ERROR "remise.zip holds build outputs:\n${OUT}")
endif()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/src)
run(${CMAKE_COMMAND} -E chdir ${WORK}/src ${CMAKE_COMMAND} -E tar xf ${ZIP})
run(${CMAKE_COMMAND} -S ${WORK}/src -B ${WORK}/build -G Ninja -DCMAKE_BUILD_TYPE=Release)
# tp3-dump, not the render tests: the same engine, shaders and textures from the zip, for about
# half the compiling (the render tests' sources are this tree's, compiled by its own build).
run(${CMAKE_COMMAND} --build ${WORK}/build --target tp3-dump)
run(${WORK}/build/tp3-dump --validate --keys t --out ${WORK}/unpacked.png)
run(${DUMP} --validate --keys t --out ${WORK}/here.png)
run(${COMPARE} ${WORK}/unpacked.png ${WORK}/here.png 0)
message("remise.zip builds and renders")
