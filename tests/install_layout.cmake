# cmake --install into PREFIX, then the installed tp3-dump (RUN before it: Wine on Windows):
# with no TP3_SHADER_DIR or TP3_TEXTURE_DIR it draws the build's default and die frames, and
# with a broken copy of model.frag.spv, then of de.png, in PREFIX/bin it fails naming that copy.
#   cmake -DBUILD=... -DPREFIX=... -DRUN=... -DEXE=.exe -DCOMPARE=... -DDUMP=... -P install_layout.cmake
include(${CMAKE_CURRENT_LIST_DIR}/run_check.cmake)
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${PREFIX} RESULT_VARIABLE rc
                OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
set(bin ${PREFIX}/bin)
foreach(f tp3${EXE} tp3-dump${EXE} shaders/model.vert.spv shaders/model.frag.spv shaders/lighting.glsl
          textures/de.png textures/echiquier.png)
  if(NOT EXISTS ${bin}/${f})
    message(FATAL_ERROR "${bin}/${f} was not installed")
  endif()
endforeach()
set(installed ${RUN} ${bin}/tp3-dump${EXE})
set(plain ${CMAKE_COMMAND} -E env --unset=TP3_SHADER_DIR --unset=TP3_TEXTURE_DIR)

# run(NAME EXPECT PATTERN args...): the installed program, then, exiting 0, the build's with the
# same arguments, and the two frames compared.
function(run name expect pattern)
  execute_process(COMMAND ${plain} ${installed} ${ARGN} --out ${PREFIX}/${name}.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("installed, ${name}:\n${out}${err}")
  set(PATTERN "${pattern}")
  check_run("${rc}" "${expect}" "${out}${err}" " (installed, ${name})")
  if(NOT expect EQUAL 0)
    return()
  endif()
  execute_process(COMMAND ${plain} ${DUMP} ${ARGN} --out ${PREFIX}/${name}_build.png RESULT_VARIABLE rc)
  set(PATTERN "")
  check_run("${rc}" 0 "" " (the build's, ${name})")
  execute_process(COMMAND ${COMPARE} ${PREFIX}/${name}.png ${PREFIX}/${name}_build.png RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: the installed program's frame differs from the build's")
  endif()
endfunction()

run(default 0 "wrote" --validate)
run(die 0 "wrote" --validate --keys t)
# Its own copies, not the build's: each broken in turn (the build's are untouched).
file(WRITE ${bin}/shaders/model.frag.spv "not SPIR-V")
run(broken_shader 1 "bin/shaders/model.frag.spv: not a SPIR-V file" --validate)
file(COPY ${BUILD}/shaders/model.frag.spv DESTINATION ${bin}/shaders)
file(WRITE ${bin}/textures/de.png "not a PNG")
run(broken_texture 2 "bin/textures/de.png: not a readable image" --validate --keys t)
file(REMOVE_RECURSE ${PREFIX})
