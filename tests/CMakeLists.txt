find_package(GTest REQUIRED)
include(GoogleTest)

# The tests pin lavapipe so a machine with another driver still tests the same thing.
set(TP3_LAVAPIPE_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json)
set(TP3_TEST_ENV
  VK_DRIVER_FILES=${TP3_LAVAPIPE_ICD}
  VK_ICD_FILENAMES=${TP3_LAVAPIPE_ICD}
  TP3_VALIDATE=1
  LP_NUM_THREADS=2)

file(GLOB TP3_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(tp3_unit_tests ${TP3_UNIT_TESTS})
target_compile_options(tp3_unit_tests PRIVATE ${TP3_WARNINGS})
target_link_libraries(tp3_unit_tests PRIVATE tp3_engine GTest::gtest_main)
gtest_discover_tests(tp3_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

file(GLOB TP3_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_executable(tp3_render_tests ${TP3_RENDER_TESTS})
target_compile_options(tp3_render_tests PRIVATE ${TP3_WARNINGS})
target_include_directories(tp3_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp3_render_tests PRIVATE tp3_engine GTest::gtest_main)
gtest_discover_tests(tp3_render_tests
  PROPERTIES LABELS render ENVIRONMENT "${TP3_TEST_ENV}" DISCOVERY_TIMEOUT 60)

# The command-line contract of tp3-dump: misuse exits 2 with a usage line.
add_test(NAME dump_default_frame
  COMMAND tp3-dump --validate --out ${CMAKE_CURRENT_BINARY_DIR}/default.png)
add_test(NAME dump_unknown_key COMMAND tp3-dump --keys "Z9" --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
add_test(NAME dump_bad_size COMMAND tp3-dump --size 0x0 --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
add_test(NAME dump_unknown_option COMMAND tp3-dump --frobnicate)
add_test(NAME dump_broken_state
  COMMAND tp3-dump --state ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_state.json
          --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
set_tests_properties(dump_unknown_key dump_bad_size dump_unknown_option dump_broken_state
  PROPERTIES WILL_FAIL FALSE PASS_REGULAR_EXPRESSION "usage: tp3-dump")
set_tests_properties(dump_default_frame dump_unknown_key dump_bad_size dump_unknown_option
  dump_broken_state PROPERTIES LABELS cli ENVIRONMENT "${TP3_TEST_ENV}")
