# The interactive window program tp3 (GLFW), its runtime shader compiler and its tests.

# The runtime shader compiler (engine/gpu/shader_compiler.cpp, key v) is part of the engine so
# the unit tests can call it headless. Threads was found first (glslang's targets name it).
find_package(glslang REQUIRED)
target_link_libraries(tp3_engine PUBLIC
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)

find_package(glfw3 REQUIRED)
set(TP3_WINDOW_SOURCES
  tools/window/app.cpp tools/window/input.cpp tools/window/options.cpp
  tools/window/presenter.cpp tools/window/soak.cpp tools/window/title.cpp)
add_executable(tp3 tools/tp3_window.cpp ${TP3_WINDOW_SOURCES})
target_compile_options(tp3 PRIVATE ${TP3_WARNINGS})
target_link_libraries(tp3 PRIVATE tp3_cli glfw)

# ---- tests (label "window") ----
# tests/CMakeLists.txt is added after this file, so its tp3_cli_test is not visible here:
# tests/window/window_test.cmake plays expect_exit.cmake's part, plus the screenshot comparison.
if(TP3_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(TP3_WINDOW_TEST_ENV ${TP3_TEST_ENV})

  # The window's event-to-token mapping, without a display.
  add_executable(tp3_window_input_tests tests/window/input_test.cpp tools/window/input.cpp)
  target_include_directories(tp3_window_input_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools)
  target_compile_options(tp3_window_input_tests PRIVATE ${TP3_WARNINGS})
  target_link_libraries(tp3_window_input_tests PRIVATE tp3_engine glfw GTest::gtest_main)
  gtest_discover_tests(tp3_window_input_tests PROPERTIES LABELS "window;${TP3_ASAN_LABEL}"
                       DISCOVERY_TIMEOUT 60)

  add_executable(tp3_png_compare tests/window/png_compare.cpp)
  target_compile_options(tp3_png_compare PRIVATE ${TP3_WARNINGS})
  target_link_libraries(tp3_png_compare PRIVATE tp3_test_artifacts)

  set(w ${CMAKE_BINARY_DIR}/window-tests)
  file(MAKE_DIRECTORY ${w})
  set(tp3 $<TARGET_FILE:tp3>)
  set(dump $<TARGET_FILE:tp3-dump>)
  set(compare $<TARGET_FILE:tp3_png_compare>)

  # tp3_window_test(name [EXPECT code] [PATTERN regex] [BREAK_SHADERS dir]
  #                 [WINDOW cmd...] [DUMP cmd...] [COMPARE a.png b.png])
  function(tp3_window_test name)
    cmake_parse_arguments(PARSE_ARGV 1 T "" "EXPECT;PATTERN;BREAK_SHADERS" "WINDOW;DUMP;COMPARE")
    if(NOT DEFINED T_EXPECT)
      set(T_EXPECT 0)
    endif()
    if(T_COMPARE)
      set(T_COMPARE ${compare} ${T_COMPARE})
    endif()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND}
      "-DWINDOW=${T_WINDOW}" -DEXPECT=${T_EXPECT} "-DPATTERN=${T_PATTERN}"
      "-DDUMP=${T_DUMP}" "-DCOMPARE=${T_COMPARE}"
      -DBREAK_SHADERS=${T_BREAK_SHADERS} -DSHADERS=${CMAKE_SOURCE_DIR}/shaders
      -P ${CMAKE_SOURCE_DIR}/tests/window/window_test.cmake)
    # One X server at a time: xvfb-run -a picks its display number racily. TP3_TEST_NAME names
    # the folder of png_compare's images if the frames differ (tests/artifacts.h).
    set_tests_properties(${name} PROPERTIES LABELS window
                         ENVIRONMENT "${TP3_WINDOW_TEST_ENV};TP3_TEST_NAME=${name}"
                         RESOURCE_LOCK tp3_xvfb TIMEOUT 60)
  endfunction()

  # Without a display, only the command line can be tested.
  tp3_window_test(window_help PATTERN "usage: tp3.*--screenshot.*Keys and mouse:.*SPACE"
    WINDOW ${tp3} --help)
  tp3_window_test(window_unknown_option EXPECT 2 PATTERN "unknown option '--frobnicate'.*usage: tp3"
    WINDOW ${tp3} --frobnicate)
  tp3_window_test(window_bad_key EXPECT 2 PATTERN "Z9.*usage: tp3"
    WINDOW ${tp3} --keys "i Z9" --frames 1)
  tp3_window_test(window_no_display EXPECT 1 PATTERN "cannot open a window"
    WINDOW ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${tp3} --frames 1)

  find_program(TP3_XVFB_RUN xvfb-run)
  if(NOT TP3_XVFB_RUN)
    message(STATUS "xvfb-run not found: the window rendering tests are left out")
  endif()
endif()

# The rendering tests run the real window on an X server of their own (Xvfb).
if(TP3_BUILD_TESTS AND TP3_XVFB_RUN)
  set(x ${TP3_XVFB_RUN} -a -s "-screen 0 1280x1024x24")
  set(keys "i m p LMB:30,-10 MMB:5,5 RMB:-20,10 WHEEL:3 a d j SPACE")

  tp3_window_test(window_default_frame PATTERN "wrote [^ ]*default.png \\(900x600"
    WINDOW ${x} ${tp3} --validate --frames 3 --screenshot ${w}/default.png
    DUMP ${dump} --validate --out ${w}/default_dump.png
    COMPARE ${w}/default.png ${w}/default_dump.png)
  tp3_window_test(window_keys PATTERN "model = torus.*animate = true.*wrote"
    WINDOW ${x} ${tp3} --validate --keys ${keys} --frames 5 --screenshot ${w}/keys.png
    DUMP ${dump} --validate --keys ${keys} --frames 5 --out ${w}/keys_dump.png
    COMPARE ${w}/keys.png ${w}/keys_dump.png)
  tp3_window_test(window_resize PATTERN "wrote [^ ]*resize.png \\(640x480"
    WINDOW ${x} ${tp3} --validate --resize-at 2:640x480 --frames 4 --screenshot ${w}/resize.png
    DUMP ${dump} --validate --size 640x480 --out ${w}/resize_dump.png
    COMPARE ${w}/resize.png ${w}/resize_dump.png)
  tp3_window_test(window_reload_shaders PATTERN "shaders reloaded.*wrote"
    WINDOW ${x} ${tp3} --validate --keys v --frames 2 --screenshot ${w}/reload.png
    DUMP ${dump} --validate --out ${w}/reload_dump.png
    COMPARE ${w}/reload.png ${w}/reload_dump.png)
  # The script breaks line @LINE@ of the copy's lighting.glsl (appended after the last line).
  tp3_window_test(window_reload_broken_shaders
    PATTERN "lighting.glsl:@LINE@:.*previous shaders stay in use"
    BREAK_SHADERS ${w}/broken_shaders
    WINDOW ${x} ${tp3} --validate --shaders ${w}/broken_shaders --keys "v i" --frames 2
           --screenshot ${w}/broken.png
    DUMP ${dump} --validate --keys i --out ${w}/broken_dump.png
    COMPARE ${w}/broken.png ${w}/broken_dump.png)

  # Real X events through GLFW's callbacks (xdotool types, drags and scrolls into the window).
  # tools/install-deps.sh installs xdotool: a missing one is a broken set-up, not a skip.
  find_program(TP3_XDOTOOL xdotool REQUIRED)
  if(TP3_XDOTOOL)
    # Every console line, in order, then the title read back from the X server.
    string(CONCAT pattern
      "typeIllumination = 0 \\(Lambert\\).*typeIllumination = 1 \\(Gouraud\\).*"
      "spotCutoff = 17.*spotExponent = 1.3.*shininess = 90.9091.*"
      "light position = \\(3.7, 1, 15\\).*light position = \\(3.7, 1.3, 15\\).*"
      "unknown key '!'.*unknown key \\(F5\\).*"
      "theta = 350, phi = 3.33333.*light position = \\(4, 1.15, 15\\).*"
      "spotDirection = \\(-5.6, -2.3, -10\\).*spotCutoff = 18.*shaders reloaded.*quit.*"
      "title: tp3 - cube \\| Gouraud \\| specular Phong \\| spot OpenGL \\| cutoff [0-9.]+ "
      "\\| exponent 1.3 \\|.*fps")
    tp3_window_test(window_interactive PATTERN "${pattern}"
      WINDOW ${x} bash ${CMAKE_SOURCE_DIR}/tests/window/interactive.sh ${tp3} --validate)
  endif()
endif()
