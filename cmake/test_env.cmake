# tp3_gtest_environment(TARGET VAR=value...): the environment of every test gtest_discover_tests
# finds in TARGET. Not through its PROPERTIES: CMake 3.25 writes a list value there as separate
# arguments, so ENVIRONMENT would get only the first variable (CMake issues 17812, 23120). This
# file, included by ctest after the discovered tests, sets the whole list on ${TARGET}_TESTS
# (gtest_discover_tests' default TEST_LIST) in one bracket argument.
function(tp3_gtest_environment target)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/${target}_environment.cmake)
  file(GENERATE OUTPUT ${file} CONTENT
    "if(${target}_TESTS)\n  set_tests_properties(\${${target}_TESTS} PROPERTIES ENVIRONMENT [==[${ARGN}]==])\nendif()\n")
  # After gtest_discover_tests' own include, which defines ${target}_TESTS.
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})
endfunction()
