find_package(GTest REQUIRED)
include(GoogleTest)
include(${CMAKE_SOURCE_DIR}/cmake/test_env.cmake)

# TP3_TEST_ENV (top level): lavapipe pinned, validation on, the pipeline cache in the build tree.

# TP3_RUN (top level): the emulator before each program a test script runs (Windows: Wine).

file(GLOB TP3_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
if(WIN32)
  # Linux's own: the resident memory from /proc (heap_reuse_test.cpp).
  list(REMOVE_ITEM TP3_UNIT_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/heap_reuse_test.cpp)
endif()
# texture_art: the drawing of the two textures (tools/, tp3-make-textures), checked against the PNGs.
# platform.cpp: the process calls of the tests, on Linux and Windows.
add_executable(tp3_unit_tests ${TP3_UNIT_TESTS} ${CMAKE_SOURCE_DIR}/tools/texture_art.cpp platform.cpp)
target_compile_options(tp3_unit_tests PRIVATE ${TP3_WARNINGS})
target_link_libraries(tp3_unit_tests PRIVATE tp3_engine tp3_cli GTest::gtest_main)
gtest_discover_tests(tp3_unit_tests PROPERTIES LABELS "unit;${TP3_ASAN_LABEL}" DISCOVERY_TIMEOUT 60)

file(GLOB TP3_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
if(WIN32)
  # Linux's own: llvmpipe's threads found in /proc and pinned with sched_setaffinity; host
  # memory imported for the MIT-SHM present path (std::aligned_alloc, which Windows lacks).
  list(REMOVE_ITEM TP3_RENDER_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/render/rasterizer_threads_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/render/host_import_test.cpp)
endif()
add_executable(tp3_render_tests ${TP3_RENDER_TESTS} platform.cpp)
target_compile_options(tp3_render_tests PRIVATE ${TP3_WARNINGS})
target_include_directories(tp3_render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tp3_render_tests PRIVATE tp3_engine tp3_test_artifacts GTest::gtest_main)
gtest_discover_tests(tp3_render_tests PROPERTIES LABELS "render;${TP3_ASAN_LABEL}" DISCOVERY_TIMEOUT 60)
tp3_gtest_environment(tp3_render_tests ${TP3_TEST_ENV})
add_test(NAME render_tests_environment COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND}
         -DBUILD=${CMAKE_BINARY_DIR} "-DEXPECTED=${TP3_TEST_ENV}" -P ${CMAKE_CURRENT_SOURCE_DIR}/test_environment.cmake)
set_tests_properties(render_tests_environment PROPERTIES LABELS unit TIMEOUT 120)

# The artifacts' sub-processes, the hosted CI file and the docs are checked by the Linux build.
if(NOT WIN32)
# The failure artifacts of the image comparisons (tests/artifacts.h): each kind of comparison
# fails on purpose in a sub-process and leaves its three images. OnPurpose.* are those failures,
# run only by the other tests of the binary, never by ctest itself.
add_executable(tp3_artifacts_tests artifacts_test.cpp render/compare.cpp)
target_compile_options(tp3_artifacts_tests PRIVATE ${TP3_WARNINGS})
target_compile_definitions(tp3_artifacts_tests PRIVATE
  TP3_PNG_COMPARE="$<TARGET_FILE:tp3_png_compare>" TP3_FIGURES_CHECK="$<TARGET_FILE:tp3_figures_check>")
target_link_libraries(tp3_artifacts_tests PRIVATE tp3_test_artifacts GTest::gtest_main)
add_dependencies(tp3_artifacts_tests tp3_png_compare tp3_figures_check)
gtest_discover_tests(tp3_artifacts_tests TEST_FILTER "-OnPurpose.*"
                     PROPERTIES LABELS "unit;${TP3_ASAN_LABEL}" DISCOVERY_TIMEOUT 60)

# The hosted-CI workflow runs .ci/run in debian:12, uploads build/test-artifacts when it fails and
# caches nothing; the checker also proves it refuses workflows that break each of those.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME ci_workflow COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/ci/check_workflow.py
         --self-test ${CMAKE_SOURCE_DIR}/.github/workflows/ci.yml)
set_tests_properties(ci_workflow PROPERTIES LABELS ci TIMEOUT 60)

# README.md and docs/ against the programs: every option they mention is in that program's
# --help, every relative link and #anchor resolves, every source path they (and Rapport.txt)
# name exists; the self-test proves the checker refuses each kind of mistake
# (tests/docs/check_docs.py says how an option is tied to its program).
set(TP3_DOCS_PROGRAMS)
foreach(program tp3 tp3-dump tp3-bench tp3-make-figures tp3-make-textures)
  if(NOT TARGET ${program})
    message(FATAL_ERROR "the docs test needs the program ${program}")
  endif()
  list(APPEND TP3_DOCS_PROGRAMS --program ${program}=$<TARGET_FILE:${program}>)
endforeach()
add_test(NAME docs_options_and_links COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py
         --root ${CMAKE_SOURCE_DIR} ${TP3_DOCS_PROGRAMS})
add_test(NAME docs_checker_self_test COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py --self-test)
set_tests_properties(docs_options_and_links docs_checker_self_test PROPERTIES LABELS docs TIMEOUT 120)
endif()

# The command-line contract of tp3-dump: misuse exits 2 with a message and the usage line.
function(tp3_cli_test name expect pattern)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${TP3_RUN}${ARGN}" -DEXPECT=${expect}
           "-DPATTERN=${pattern}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
  set_tests_properties(${name} PROPERTIES LABELS cli ENVIRONMENT "${TP3_TEST_ENV}")
endfunction()
set(out ${CMAKE_CURRENT_BINARY_DIR})
tp3_cli_test(dump_default_frame 0 "wrote .*900x600" $<TARGET_FILE:tp3-dump> --validate --out ${out}/default.png --state-out ${out}/default.json)
tp3_cli_test(dump_unknown_key 2 "Z9.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --keys "i Z9" --out ${out}/x.png)
tp3_cli_test(dump_bad_size 2 "--size.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --size 0x0 --out ${out}/x.png)
tp3_cli_test(dump_bad_size_text 2 "--size.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --size big --out ${out}/x.png)
tp3_cli_test(dump_unknown_option 2 "--frobnicate.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --frobnicate)
tp3_cli_test(dump_missing_value 2 "--out needs a value.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --out)
tp3_cli_test(dump_broken_state 2 "broken_state.json.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --state ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_state.json --out ${out}/x.png)
tp3_cli_test(dump_missing_state 2 "no_such_state.json.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --state ${out}/no_such_state.json --out ${out}/x.png)
tp3_cli_test(dump_missing_texture 2 "no_textures_here/de.png: cannot open.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --keys t --out ${out}/x.png)
set_property(TEST dump_missing_texture APPEND PROPERTY ENVIRONMENT TP3_TEXTURE_DIR=${out}/no_textures_here)
tp3_cli_test(dump_out_is_a_directory 2 "--out: .* is a directory.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --out ${out})
tp3_cli_test(dump_out_folder_missing 2 "--state-out: the folder .* does not exist.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --out ${out}/x.png --state-out ${out}/no/such/dir/s.json)
tp3_cli_test(dump_bad_shading 2 "--shading: expected uber, specialized or hybrid.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --shading fast)
# The accuracy lens: its line's form and sane numbers; the teapot (no exact shape) and a bad
# choice are refused with a message.
add_test(NAME dump_lens_stats COMMAND ${CMAKE_COMMAND} "-DDUMP=${TP3_RUN}$<TARGET_FILE:tp3-dump>" -DOUT=${out}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/lens_stats.cmake)
set_tests_properties(dump_lens_stats PROPERTIES LABELS cli ENVIRONMENT "${TP3_TEST_ENV}")
tp3_cli_test(dump_lens_teapot 2 "--lens: the teapot has no exact shape.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --keys "m m m" --lens exact --out ${out}/x.png)
tp3_cli_test(dump_lens_stats_teapot 2 "--lens-stats: the teapot has no exact shape.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --keys "m m m" --lens-stats --out ${out}/x.png)
tp3_cli_test(dump_lens_bad_choice 2 "--lens: expected frame, exact or error.*usage: tp3-dump" $<TARGET_FILE:tp3-dump> --lens truth --out ${out}/x.png)
# --lambert: the geometry shader by default, derivatives on request or where the device has no
# geometry shader (TP3_NO_GEOMETRY_SHADER=1 stands for one), with a console line saying so.
tp3_cli_test(dump_lambert_default_geometry 0 "specialized\\[0,[^]]*\\]\\+geometry"
             $<TARGET_FILE:tp3-dump> --validate --keys i --list-pipelines --out ${out}/lambert_geometry.png)
add_test(NAME dump_lambert_derivatives COMMAND ${CMAKE_COMMAND}
         "-DCMD=${TP3_RUN}$<TARGET_FILE:tp3-dump>;--validate;--lambert;derivatives;--keys;i;--list-pipelines;--out;${out}/lambert_derivatives.png"
         -DEXPECT=0 "-DPATTERN=specialized\\[0,[0-9,-]*\\]" "-DABSENT=\\+geometry"
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set_tests_properties(dump_lambert_derivatives PROPERTIES LABELS cli ENVIRONMENT "${TP3_TEST_ENV}")
tp3_cli_test(dump_bad_lambert 2 "--lambert: expected geometry or derivatives, got 'flat'.*usage: tp3-dump"
             $<TARGET_FILE:tp3-dump> --lambert flat --out ${out}/x.png)
tp3_cli_test(bench_bad_lambert 2 "--lambert: expected geometry or derivatives, got 'flat'.*usage: tp3-bench"
             $<TARGET_FILE:tp3-bench> --lambert flat)
if(TARGET tp3-make-figures)  # not in the Windows build
  tp3_cli_test(figures_bad_lambert 2 "--lambert: expected geometry or derivatives, got 'flat'.*usage: tp3-make-figures"
               $<TARGET_FILE:tp3-make-figures> --lambert flat)
endif()
add_test(NAME dump_no_geometry_shader COMMAND ${CMAKE_COMMAND}
         "-DCMD=${TP3_RUN}$<TARGET_FILE:tp3-dump>;--validate;--keys;i;--list-pipelines;--out;${out}/no_geometry.png"
         -DEXPECT=0 "-DPATTERN=has no geometry shader: Lambert's face normal comes from derivatives"
         "-DABSENT=\\+geometry" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set_tests_properties(dump_no_geometry_shader PROPERTIES LABELS cli
                     ENVIRONMENT "${TP3_TEST_ENV};TP3_NO_GEOMETRY_SHADER=1")
# Normals as colours with transparent texels: alpha is 1, so the frame takes the opaque path and
# builds no layer pipeline (no list pass for an opaque image).
add_test(NAME dump_normals_no_layers COMMAND ${CMAKE_COMMAND}
         "-DCMD=${TP3_RUN}$<TARGET_FILE:tp3-dump>;--validate;--keys;t o o n;--list-pipelines;--out;${out}/normals_transparent.png"
         -DEXPECT=0 "-DPATTERN=specialized\\[[^]]*\\]" "-DABSENT=\\+(opaque|partial) layer" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
set_tests_properties(dump_normals_no_layers PROPERTIES LABELS cli ENVIRONMENT "${TP3_TEST_ENV}")
if(TARGET tp3_png_compare)  # the window's comparer: not in the Windows build
# The transparency lists cut into bands (the node limit lowered so that a small frame needs
# about ten): the same frame with 1 and 2 llvmpipe threads, byte for byte, and no warning.
add_test(NAME dump_layers_bands_threads COMMAND ${CMAKE_COMMAND}
         "-DCMD=${TP3_RUN}$<TARGET_FILE:tp3-dump>;--validate;--state;${CMAKE_CURRENT_SOURCE_DIR}/window/half_transparent_teapot.json;--size;600x400;--max-layer-nodes;40000;--out;%OUT%"
         -DOUT=${out}/layers_bands "-DCOMPARE=${TP3_RUN}$<TARGET_FILE:tp3_png_compare>" -DABSENT=warning
         -P ${CMAKE_CURRENT_SOURCE_DIR}/same_frame_threads.cmake)
set_tests_properties(dump_layers_bands_threads PROPERTIES LABELS cli ENVIRONMENT "${TP3_TEST_ENV}")
endif()
# Review F4: hybrid's off-screen first draws of a banded frame draw one band of the small
# target; before, they set the frame's bands as render areas outside it (VUID-06079/06080).
tp3_cli_test(dump_hybrid_banded_first_draws 0 "wrote .*600x400"
             $<TARGET_FILE:tp3-dump> --validate --shading hybrid --state ${CMAKE_CURRENT_SOURCE_DIR}/window/half_transparent_teapot.json
             --size 600x400 --max-layer-nodes 40000 --frames 5 --out ${out}/hybrid_banded.png)
# Where a single row needs more nodes than the limit, no band can help: the frame is shown with
# a warning that says which fragments are kept (and the run ends: no endless redraw).
tp3_cli_test(dump_layers_row_beyond_limit 0 "warning: [0-9]+ partly transparent fragments in rows [0-9]+-[0-9]+, room for 16: only the first 16 shaded are kept"
             $<TARGET_FILE:tp3-dump> --validate --state ${CMAKE_CURRENT_SOURCE_DIR}/window/half_transparent_teapot.json
             --size 64x48 --max-layer-nodes 16 --out ${out}/layers_row_beyond_limit.png)
# A full-screen 4K frame of the same scene asks for more nodes than lavapipe's largest storage
# buffer holds (9.7 million, room for 8.4): two bands, and the frame is the same with 1 and 2
# threads, with no warning (5-10 s a run on two cores). Not under the sanitizers: the banded
# code is theirs through the small test above, and a 4K frame there is only time.
if(NOT TP3_SANITIZE AND TARGET tp3_png_compare)
  add_test(NAME dump_layers_4k_threads COMMAND ${CMAKE_COMMAND}
           "-DCMD=${TP3_RUN}$<TARGET_FILE:tp3-dump>;--validate;--state;${CMAKE_CURRENT_SOURCE_DIR}/window/half_transparent_teapot.json;--size;3840x2160;--out;%OUT%"
           -DOUT=${out}/layers_4k "-DCOMPARE=${TP3_RUN}$<TARGET_FILE:tp3_png_compare>" -DABSENT=warning
           -P ${CMAKE_CURRENT_SOURCE_DIR}/same_frame_threads.cmake)
  set_tests_properties(dump_layers_4k_threads PROPERTIES LABELS "cli;large" ENVIRONMENT "${TP3_TEST_ENV}" TIMEOUT 300)
endif()
tp3_cli_test(dump_bench_runs 0 "uber first frame.*normals as colour.*Mode change.*first variant frame.*first draw off-screen.*uber.*first draw costs.*Lambert.*guards cost.*per-pixel lists.*teapot, checkerboard" $<TARGET_FILE:tp3-dump> --bench --frames 2)
tp3_cli_test(dump_help 0 "usage: tp3-dump.*--keys" $<TARGET_FILE:tp3-dump> --help)
add_test(NAME dump_state_roundtrip COMMAND ${CMAKE_COMMAND} "-DDUMP=${TP3_RUN}$<TARGET_FILE:tp3-dump>"
         -DOUT=${out} -P ${CMAKE_CURRENT_SOURCE_DIR}/state_roundtrip.cmake)
set_tests_properties(dump_state_roundtrip PROPERTIES LABELS cli ENVIRONMENT "${TP3_TEST_ENV}")
add_test(NAME dump_pipeline_cache COMMAND ${CMAKE_COMMAND} "-DDUMP=${TP3_RUN}$<TARGET_FILE:tp3-dump>"
         -DOUT=${out} -P ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_cache.cmake)
set_tests_properties(dump_pipeline_cache PROPERTIES LABELS cli ENVIRONMENT "${TP3_TEST_ENV}")

if(COMMAND tp3_label_sanitized_tests)
  tp3_label_sanitized_tests()
endif()
