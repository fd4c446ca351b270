# `cmake --build <dir> --target remise`: remise.zip with what the course's `make remise` hands in
# (sources, shaders, CMake files, textures, Rapport.txt), taken from the source tree only, and
# README.md with docs/, which it links to (pages and figures: 1.8 MB), so no link in it is dead.
set(TP3_REMISE_ZIP ${CMAKE_BINARY_DIR}/remise.zip)
set(TP3_REMISE_CONTENT CMakeLists.txt cmake engine shaders textures tools tests Rapport.txt README.md docs)
add_custom_target(remise
  COMMAND ${CMAKE_COMMAND} -E rm -f ${TP3_REMISE_ZIP}
  COMMAND ${CMAKE_COMMAND} -E tar cf ${TP3_REMISE_ZIP} --format=zip ${TP3_REMISE_CONTENT}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "remise.zip: sources, shaders, CMake files, textures, Rapport.txt, README.md and docs"
  VERBATIM)

# Not in the sanitizer build: the unpacked copy is built without sanitizers either way, so there
# it would only repeat the normal build's test (a whole second build of the engine).
if(TP3_BUILD_TESTS AND NOT TP3_SANITIZE AND NOT WIN32)  # Windows: the Linux build checks the hand-in
  # Unpacks the zip elsewhere, builds tp3-dump there, and its textured frame must be this
  # tree's tp3-dump's byte for byte: the hand-in is whole.
  add_test(NAME remise_builds_and_renders
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DZIP=${TP3_REMISE_ZIP}
            -DWORK=${CMAKE_BINARY_DIR}/remise-test -DDUMP=$<TARGET_FILE:tp3-dump>
            -DCOMPARE=$<TARGET_FILE:tp3_png_compare> -P ${CMAKE_SOURCE_DIR}/tests/remise_test.cmake)
  set_tests_properties(remise_builds_and_renders PROPERTIES
    LABELS remise TIMEOUT 1800 ENVIRONMENT "${TP3_TEST_ENV}" RESOURCE_LOCK tp3_remise_zip)
  # The same up to the README's links, without the build (a minute, not half an hour).
  add_test(NAME remise_readme_links
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DZIP=${TP3_REMISE_ZIP}
            -DWORK=${CMAKE_BINARY_DIR}/remise-links -DLINKS_ONLY=ON
            -P ${CMAKE_SOURCE_DIR}/tests/remise_test.cmake)
  # Both remake the one remise.zip.
  set_tests_properties(remise_readme_links PROPERTIES
    LABELS remise TIMEOUT 300 RESOURCE_LOCK tp3_remise_zip)
endif()
