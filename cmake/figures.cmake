# The statement's figures 1 to 7 as this program draws them: tp3-make-figures (tools/) runs
# tp3-dump once per panel and assembles docs/figures/contact-sheet.png. The build does not run
# it: docs/figures/ is its committed output (regenerate with
# `build/tp3-make-figures --dump build/tp3-dump --out docs/figures`).
# The contact sheet's thumbnails and labels: stb_image_resize and stb_easy_font (libstb-dev).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_executable(tp3-make-figures tools/make_figures.cpp)
target_compile_options(tp3-make-figures PRIVATE ${TP3_WARNINGS})
target_link_libraries(tp3-make-figures PRIVATE tp3_cli PkgConfig::STB)
# It finds tp3-dump next to itself, so building it builds tp3-dump too.
add_dependencies(tp3-make-figures tp3-dump)

# ---- tests (label "figures") ----
# The environment of every test (lavapipe pinned, validation on): TP3_TEST_ENV where the
# top-level CMakeLists.txt defines it before this file, else the same values restated.
if(TP3_BUILD_TESTS)
  if(DEFINED TP3_TEST_ENV)
    set(TP3_FIGURES_TEST_ENV ${TP3_TEST_ENV})
  else()
    set(TP3_FIGURES_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json)
    set(TP3_FIGURES_TEST_ENV
      VK_DRIVER_FILES=${TP3_FIGURES_ICD} VK_ICD_FILENAMES=${TP3_FIGURES_ICD}
      TP3_VALIDATE=1 LP_NUM_THREADS=2)
  endif()

  # Reads the panels back (the texture loader) and checks they differ where the statement says so.
  add_executable(tp3_figures_check tests/figures/figures_check.cpp)
  target_compile_options(tp3_figures_check PRIVATE ${TP3_WARNINGS})
  target_link_libraries(tp3_figures_check PRIVATE tp3_test_artifacts)

  set(TP3_FIGURES_TEST_DIR ${CMAKE_BINARY_DIR}/figures-test)
  # Render every panel into the build tree with validation on (any message fails a panel)...
  add_test(NAME figures_render
           COMMAND $<TARGET_FILE:tp3-make-figures> --dump $<TARGET_FILE:tp3-dump>
                   --out ${TP3_FIGURES_TEST_DIR} --validate)
  set_tests_properties(figures_render PROPERTIES LABELS figures ENVIRONMENT "${TP3_FIGURES_TEST_ENV}"
                       FIXTURES_SETUP tp3_figures TIMEOUT 600)
  # ...then check them; skipped when the render failed.
  # (TP3_TEST_NAME: the folder of a failed check's panels, tests/artifacts.h.)
  add_test(NAME figures_check COMMAND tp3_figures_check ${TP3_FIGURES_TEST_DIR})
  set_tests_properties(figures_check PROPERTIES LABELS figures FIXTURES_REQUIRED tp3_figures
                       TIMEOUT 60 ENVIRONMENT TP3_TEST_NAME=figures_check)
  # The committed panels pass the same checks (no rendering: stale pictures that no longer
  # show their point would fail here).
  add_test(NAME figures_committed_check COMMAND tp3_figures_check ${CMAKE_SOURCE_DIR}/docs/figures)
  set_tests_properties(figures_committed_check PROPERTIES LABELS figures TIMEOUT 60
                       ENVIRONMENT TP3_TEST_NAME=figures_committed_check)

  # The command-line contract: misuse exits 2 with the message and the usage line.
  function(tp3_figures_cli_test name expect pattern)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${ARGN}" -DEXPECT=${expect}
             "-DPATTERN=${pattern}" -P ${CMAKE_SOURCE_DIR}/tests/expect_exit.cmake)
    set_tests_properties(${name} PROPERTIES LABELS figures ENVIRONMENT "${TP3_FIGURES_TEST_ENV}")
  endfunction()
  set(make_figures $<TARGET_FILE:tp3-make-figures>)
  tp3_figures_cli_test(figures_help 0 "usage: tp3-make-figures.*--dump.*fig1-lambert.*fig7-transparent"
    ${make_figures} --help)
  tp3_figures_cli_test(figures_unknown_option 2 "unknown option '--frobnicate'.*usage: tp3-make-figures"
    ${make_figures} --frobnicate)
  tp3_figures_cli_test(figures_missing_value 2 "--out needs a value.*usage: tp3-make-figures"
    ${make_figures} --out)
  tp3_figures_cli_test(figures_bad_dump 2 "--dump: '[^']*no_such_dump' is not an executable.*usage"
    ${make_figures} --dump ${CMAKE_BINARY_DIR}/no_such_dump --out ${TP3_FIGURES_TEST_DIR}/unused)
  tp3_figures_cli_test(figures_check_usage 2 "usage: tp3_figures_check"
    $<TARGET_FILE:tp3_figures_check>)
  tp3_figures_cli_test(figures_check_missing 1 "no_such_dir/fig1-lambert.png: cannot read"
    $<TARGET_FILE:tp3_figures_check> ${CMAKE_BINARY_DIR}/no_such_dir)
endif()
