# `cmake --build <dir> --target remise`: remise.zip with what the course's `make remise` hands in
# (sources, shaders, CMake files, textures, Rapport.txt), taken from the source tree only.
set(TP3_REMISE_ZIP ${CMAKE_BINARY_DIR}/remise.zip)
set(TP3_REMISE_CONTENT CMakeLists.txt cmake engine shaders textures tools tests Rapport.txt README.md)
add_custom_target(remise
  COMMAND ${CMAKE_COMMAND} -E rm -f ${TP3_REMISE_ZIP}
  COMMAND ${CMAKE_COMMAND} -E tar cf ${TP3_REMISE_ZIP} --format=zip ${TP3_REMISE_CONTENT}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "remise.zip: sources, shaders, CMake files, textures, Rapport.txt"
  VERBATIM)

if(TP3_BUILD_TESTS)
  # Unpacks the zip elsewhere, builds it there and runs one render test: the hand-in is whole.
  add_test(NAME remise_builds_and_renders
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DZIP=${TP3_REMISE_ZIP}
            -DWORK=${CMAKE_BINARY_DIR}/remise-test -P ${CMAKE_SOURCE_DIR}/tests/remise_test.cmake)
  set_tests_properties(remise_builds_and_renders PROPERTIES
    LABELS remise TIMEOUT 1800 ENVIRONMENT "${TP3_TEST_ENV}")
endif()
