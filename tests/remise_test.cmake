# remise.zip: made by the remise target, nothing from a build tree in it, every relative link
# of its README.md to a file in it, and it builds and renders on its own. DUMP and COMPARE:
# this tree's tp3-dump and tp3_png_compare. LINKS_ONLY: stop after the links (no build).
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

# What the unpacked README.md links to must be unpacked too: inline links and images
# ([text](target), the text may span lines) and reference definitions ([name]: target). Links
# with a scheme (https:, mailto:) and anchors within the README are not files.
file(READ ${WORK}/src/README.md readme)
# CMake's lists do not split inside square brackets, nor keep a ";": both go first.
string(REPLACE ";" " " readme "${readme}")
string(REPLACE "[" "{" readme "${readme}")
string(REPLACE "]" "}" readme "${readme}")
string(REGEX MATCHALL "}\\([^)]+\\)" inline "${readme}")
string(REGEX MATCHALL "\n{[^}\n]+}:[ ]*[^ \n]+" defined "${readme}")
set(dead "")
set(checked 0)
foreach(link IN LISTS inline defined)
  string(REGEX REPLACE "^(}\\(|\n{[^}]+}:[ ]*)" "" target "${link}")
  string(REGEX REPLACE "\\)$" "" target "${target}")
  string(REGEX REPLACE "[ ].*" "" target "${target}")     # a title after the target
  string(REGEX REPLACE "[#?].*" "" target "${target}")    # the anchor within the file
  if(target STREQUAL "" OR target MATCHES "^[a-zA-Z][a-zA-Z0-9+.-]*:")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  if(NOT EXISTS "${WORK}/src/${target}" OR target MATCHES "(^|/)\\.\\./")
    list(APPEND dead "${target}")
  endif()
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "remise.zip's README.md has no relative link: the check read nothing")
endif()
if(dead)
  list(REMOVE_DUPLICATES dead)
  string(REPLACE ";" "\n  " dead "${dead}")
  message(FATAL_ERROR "remise.zip's README.md links to what the zip lacks:\n  ${dead}")
endif()
message("each of the ${checked} relative links of remise.zip's README.md resolves inside it")
if(LINKS_ONLY)
  return()
endif()

run(${CMAKE_COMMAND} -S ${WORK}/src -B ${WORK}/build -G Ninja -DCMAKE_BUILD_TYPE=Release)
# tp3-dump, not the render tests: the same engine, shaders and textures from the zip, for about
# half the compiling (the render tests' sources are this tree's, compiled by its own build).
run(${CMAKE_COMMAND} --build ${WORK}/build --target tp3-dump)
run(${WORK}/build/tp3-dump --validate --keys t --out ${WORK}/unpacked.png)
run(${DUMP} --validate --keys t --out ${WORK}/here.png)
run(${COMPARE} ${WORK}/unpacked.png ${WORK}/here.png 0)
message("remise.zip builds and renders")
