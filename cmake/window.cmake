# The interactive window program tp3 (GLFW), its runtime shader compiler and its tests.

find_package(glfw3 REQUIRED)

# What tests/window/interactive.sh's run must print (window_interactive*, on Linux and under
# Wine): every console line, in order, then the title read back from the X server.
string(CONCAT TP3_INTERACTIVE_PATTERN
  "typeIllumination = 0 \\(Lambert\\).*typeIllumination = 1 \\(Gouraud\\).*"
  "spotCutoff = 17.*spotExponent = 1.3.*shininess = 90.9091.*"
  "light position = \\(3.7, 1, 15\\).*light position = \\(3.7, 1.3, 15\\).*"
  "unknown key '!'.*unknown key \\(F5\\).*"
  "theta = 350, phi = 3.33333.*light position = \\(4, 1.15, 15\\).*"
  "spotDirection = \\(-5.6, -2.3, -10\\).*spotCutoff = 18.*shaders reloaded.*quit.*"
  "title: tp3 - cube \\| Gouraud \\| specular Phong \\| spot OpenGL \\| cutoff [0-9.]+ "
  "\\| exponent 1.3 \\|.*fps")

if(WIN32)
  # Windows (tools/build-windows.sh): the swapchain presents (VK_KHR_win32_surface, through GLFW);
  # x11_none.cpp says why the shared-memory path is off, and bench_none.cpp why --bench is (it
  # runs tp3 in an X server of its own). The window's tests need Xvfb and are left out.
  add_executable(tp3 tools/tp3_window.cpp
    tools/window/app.cpp tools/window/fallback_presenter.cpp tools/window/faults.cpp
    tools/window/input.cpp tools/window/main_loop.cpp tools/window/options.cpp tools/window/pacing.cpp
    tools/window/shm_presenter.cpp tools/window/frame_log.cpp tools/window/swapchain_presenter.cpp
    tools/window/title.cpp tools/window/x11_none.cpp
    tools/bench/window/bench_none.cpp tools/bench/window/bench_options.cpp tools/bench/window/frame_times.cpp
    tools/bench/window/key_freezes.cpp tools/bench/window/key_script.cpp tools/bench/window/soak.cpp
    tools/bench/window/soak_options.cpp tools/bench/window/state_sample.cpp)
  target_compile_options(tp3 PRIVATE ${TP3_WARNINGS})
  target_link_libraries(tp3 PRIVATE tp3_cli glfw)
  if(TP3_BUILD_TESTS)
    # tp3.exe under Wine, on the X server the whole suite runs on (tools/build-windows.sh
    # --test runs ctest under xvfb-run; a nested xvfb-run would give a second display to the one
    # wineserver): it presents through the swapchain, takes the scripted keys and mouse tokens,
    # and its screenshot is tp3-dump.exe's frame byte for byte.
    add_executable(tp3_png_compare tests/window/png_compare.cpp)
    target_compile_options(tp3_png_compare PRIVATE ${TP3_WARNINGS})
    target_link_libraries(tp3_png_compare PRIVATE tp3_test_artifacts)
    set(w ${CMAKE_BINARY_DIR}/window-tests)
    file(MAKE_DIRECTORY ${w})
    set(keys "i m p LMB:30,-10 MMB:5,5 RMB:-20,10 WHEEL:3 a d j SPACE")
    foreach(case "default|3|" "keys|5|model = torus.*animate = true.*")
      string(REPLACE "|" ";" case "${case}")
      list(GET case 0 name)
      list(GET case 1 frames)
      list(GET case 2 said)
      set(args --validate --frames ${frames})
      if(name STREQUAL "keys")
        list(APPEND args --keys "${keys}")
      endif()
      add_test(NAME window_${name}_wine COMMAND ${CMAKE_COMMAND}
        "-DWINDOW=${TP3_RUN}$<TARGET_FILE:tp3>;${args};--screenshot;${w}/${name}.png"
        -DEXPECT=0 "-DPATTERN=present: swapchain.*${said}wrote [^ ]*${name}.png"
        "-DDUMP=${TP3_RUN}$<TARGET_FILE:tp3-dump>;${args};--out;${w}/${name}_dump.png"
        "-DCOMPARE=${TP3_RUN}$<TARGET_FILE:tp3_png_compare>;${w}/${name}.png;${w}/${name}_dump.png"
        -P ${CMAKE_SOURCE_DIR}/tests/window/window_test.cmake)
      set_tests_properties(window_${name}_wine PROPERTIES LABELS window RESOURCE_LOCK tp3_wine_display
                           ENVIRONMENT "${TP3_TEST_ENV};TP3_TEST_NAME=window_${name}_wine" TIMEOUT 180)
    endforeach()
    # Real X events into the Wine window (xdotool, as window_interactive on Linux): keys through
    # both of GLFW's callbacks, the three drags, the wheel, key v recompiling with the Windows
    # build of glslang, the title, then ESC. One window on the display at a time: the script
    # finds it by its title.
    find_program(TP3_XDOTOOL xdotool REQUIRED)
    set(pattern "present: swapchain.*pacing: at most [0-9]+ frames a second.*${TP3_INTERACTIVE_PATTERN}")
    add_test(NAME window_interactive_wine COMMAND ${CMAKE_COMMAND}
      "-DWINDOW=bash;${CMAKE_SOURCE_DIR}/tests/window/interactive.sh;${TP3_RUN}$<TARGET_FILE:tp3>;--validate"
      -DEXPECT=0 "-DPATTERN=${pattern}" -P ${CMAKE_SOURCE_DIR}/tests/window/window_test.cmake)
    set_tests_properties(window_interactive_wine PROPERTIES LABELS window RESOURCE_LOCK tp3_wine_display
                         ENVIRONMENT "${TP3_TEST_ENV}" TIMEOUT 180)
  endif()
  return()
endif()
# The shared-memory present path (tools/window/x11_shm.cpp): a connection of its own through
# libxcb with MIT-SHM (libxcb-shm0-dev); Xlib (libx11-dev) only for GLFW's display handle
# (GLFW/glfw3native.h also includes Xrandr.h: libxrandr-dev).
pkg_check_modules(X11SHM REQUIRED IMPORTED_TARGET xcb xcb-shm x11)
# tools/window/ is the window itself (loop, input, presenters, pacing, title); tools/bench/window/
# is what only the benchmarks and the tests drive (--bench and its X server, --soak, the
# frame-time log), which the window knows only through its frame observer and its options'
# hooks; tools/tp3_window.cpp joins the two.
set(TP3_WINDOW_SOURCES
  tools/window/app.cpp tools/window/fallback_presenter.cpp tools/window/faults.cpp
  tools/window/input.cpp tools/window/main_loop.cpp tools/window/options.cpp tools/window/pacing.cpp tools/window/shm_presenter.cpp
  tools/window/frame_log.cpp tools/window/swapchain_presenter.cpp tools/window/title.cpp
  tools/window/x11_glfw.cpp tools/window/x11_shm.cpp)
set(TP3_WINDOW_BENCH_SOURCES
  tools/bench/window/bench.cpp tools/bench/window/bench_options.cpp tools/bench/window/child_process.cpp
  tools/bench/window/frame_times.cpp tools/bench/window/key_freezes.cpp tools/bench/window/key_script.cpp
  tools/bench/window/key_table.cpp tools/bench/window/soak.cpp tools/bench/window/soak_options.cpp
  tools/bench/window/state_sample.cpp tools/bench/window/state_table.cpp tools/bench/window/x_server.cpp)
add_executable(tp3 tools/tp3_window.cpp ${TP3_WINDOW_SOURCES} ${TP3_WINDOW_BENCH_SOURCES})
target_compile_options(tp3 PRIVATE ${TP3_WARNINGS})
target_link_libraries(tp3 PRIVATE tp3_cli glfw PkgConfig::X11SHM)

# ---- tests (label "window") ----
# tests/CMakeLists.txt is added after this file, so its tp3_cli_test is not visible here:
# tests/window/window_test.cmake plays expect_exit.cmake's part, plus the screenshot comparison.
if(TP3_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  set(TP3_WINDOW_TEST_ENV ${TP3_TEST_ENV})

  # The window's event-to-token mapping, its pacing rule, the key table's freeze rule and the
  # frame-log reader, without a display.
  add_executable(tp3_window_input_tests tests/window/input_test.cpp tests/window/pacing_test.cpp
                 tests/window/key_freezes_test.cpp tests/window/frame_log_test.cpp
                 tests/window/state_sample_test.cpp
                 tools/window/input.cpp tools/window/pacing.cpp
                 tools/bench/window/key_freezes.cpp tools/bench/window/state_sample.cpp tools/window/frame_log.cpp)
  target_include_directories(tp3_window_input_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools)
  # The freeze rule's test runs tools/bench/measure/freezes.py on the same log.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  target_compile_definitions(tp3_window_input_tests PRIVATE TP3_PYTHON="${Python3_EXECUTABLE}")
  target_compile_options(tp3_window_input_tests PRIVATE ${TP3_WARNINGS})
  target_link_libraries(tp3_window_input_tests PRIVATE tp3_engine glfw GTest::gtest_main)
  gtest_discover_tests(tp3_window_input_tests PROPERTIES LABELS "window;${TP3_ASAN_LABEL}"
                       DISCOVERY_TIMEOUT 60)

  # Stands in for a window manager: minimises and restores a window (tests/window/minimise.sh).
  add_executable(tp3_wm_state tests/window/wm_state.cpp)
  target_compile_options(tp3_wm_state PRIVATE ${TP3_WARNINGS})
  target_link_libraries(tp3_wm_state PRIVATE PkgConfig::X11SHM)

  # Reads back what a window shows (tests/window/shown.sh).
  add_executable(tp3_window_grab tests/window/window_grab.cpp)
  target_compile_options(tp3_window_grab PRIVATE ${TP3_WARNINGS})
  target_link_libraries(tp3_window_grab PRIVATE tp3_engine PkgConfig::X11SHM)

  add_executable(tp3_png_compare tests/window/png_compare.cpp)
  target_compile_options(tp3_png_compare PRIVATE ${TP3_WARNINGS})
  target_link_libraries(tp3_png_compare PRIVATE tp3_test_artifacts)

  set(w ${CMAKE_BINARY_DIR}/window-tests)
  file(MAKE_DIRECTORY ${w})
  set(tp3 $<TARGET_FILE:tp3>)
  set(dump $<TARGET_FILE:tp3-dump>)
  set(compare $<TARGET_FILE:tp3_png_compare>)

  # tp3_window_test(name [EXPECT code] [PATTERN regex] [REJECT regex] [BREAK_SHADERS dir]
  #                 [RASTERIZER_THREADS] [WINDOW cmd...] [DUMP cmd...] [COMPARE a.png b.png])
  function(tp3_window_test name)
    cmake_parse_arguments(PARSE_ARGV 1 T "RASTERIZER_THREADS" "EXPECT;PATTERN;REJECT;BREAK_SHADERS"
                          "WINDOW;DUMP;COMPARE")
    if(NOT DEFINED T_EXPECT)
      set(T_EXPECT 0)
    endif()
    if(T_COMPARE)
      set(T_COMPARE ${compare} ${T_COMPARE})
    endif()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND}
      "-DWINDOW=${T_WINDOW}" -DEXPECT=${T_EXPECT} "-DPATTERN=${T_PATTERN}" "-DREJECT=${T_REJECT}"
      "-DDUMP=${T_DUMP}" "-DCOMPARE=${T_COMPARE}"
      -DBREAK_SHADERS=${T_BREAK_SHADERS} -DSHADERS=${CMAKE_SOURCE_DIR}/shaders
      -DRASTERIZER_THREADS=${T_RASTERIZER_THREADS}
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
  tp3_window_test(window_bad_present EXPECT 2
    PATTERN "--present: expected auto, swapchain or shm, got 'gpu'.*usage: tp3"
    WINDOW ${tp3} --present gpu --frames 1)
  tp3_window_test(window_bad_max_fps EXPECT 2
    PATTERN "--max-fps: expected a count in 0..10000, got '-1'.*usage: tp3"
    WINDOW ${tp3} --max-fps -1 --frames 1)
  tp3_window_test(window_bad_lambert EXPECT 2
    PATTERN "--lambert: expected geometry or derivatives, got 'flat'.*usage: tp3"
    WINDOW ${tp3} --lambert flat --frames 1)
  tp3_window_test(window_bad_fault EXPECT 2 PATTERN "TP3_FAULT: unknown item 'put@x'.*usage: tp3"
    WINDOW ${CMAKE_COMMAND} -E env TP3_FAULT=import,put@x ${tp3} --frames 1)
  tp3_window_test(window_bad_bench_frames EXPECT 2
    PATTERN "--bench-frames: expected A,B with 1 <= A < B, got '9,3'.*usage: tp3"
    WINDOW ${tp3} --bench --bench-frames 9,3)
  tp3_window_test(window_bad_bench_cache EXPECT 2
    PATTERN "--bench-cache: expected cold or warm, got 'hot'.*usage: tp3"
    WINDOW ${tp3} --bench --bench-cache cold --bench-cache hot)

  find_program(TP3_XVFB_RUN xvfb-run)
  if(NOT TP3_XVFB_RUN)
    message(STATUS "xvfb-run not found: the window rendering tests are left out")
  endif()
endif()

# The rendering tests run the real window on an X server of their own (Xvfb). -noreset: when
# its last client leaves, Xvfb would reset and signal xvfb-run (SIGUSR1) again; arriving during
# xvfb-run's clean-up, its rm found the directory already gone: "problem while cleaning up
# temporary directory", exit 5 instead of tp3's (7 of 12 runs of tp3 exiting on a failed present
# with both cores busy, 3 of 10 of window_swapchain_present_fails_in_screenshot; none with it).
if(TP3_BUILD_TESTS AND TP3_XVFB_RUN)
  set(x ${TP3_XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset")
  set(keys "i m p LMB:30,-10 MMB:5,5 RMB:-20,10 WHEEL:3 a d j SPACE")

  # tp3 --frame-log with scripted inputs: the file's format (tests/window/frame_log_check.cmake).
  add_test(NAME window_frame_log COMMAND ${CMAKE_COMMAND}
    "-DWINDOW=${x};${tp3};--validate;--keys;i r LMB:30,-10;--frames;4;--frame-log;${w}/frame_log.tsv"
    "-DKEYS=i r LMB:30,-10" -DFRAMES=4 -DLOG=${w}/frame_log.tsv
    -P ${CMAKE_SOURCE_DIR}/tests/window/frame_log_check.cmake)
  set_tests_properties(window_frame_log PROPERTIES LABELS window ENVIRONMENT "${TP3_WINDOW_TEST_ENV}"
                       RESOURCE_LOCK tp3_xvfb TIMEOUT 60)

  # The screenshot tests on both present paths: auto (lavapipe on Xvfb: shm, the pixels through
  # MIT-SHM) and the swapchain; each frame must equal tp3-dump's byte for byte.
  # --lambert derivatives reaches the window's renderer: its Lambert frame equals tp3-dump's.
  tp3_window_test(window_lambert_derivatives PATTERN "wrote [^ ]*lambert_derivatives.png"
    WINDOW ${x} ${tp3} --validate --lambert derivatives --keys "i m m" --frames 2
           --screenshot ${w}/lambert_derivatives.png
    DUMP ${dump} --validate --lambert derivatives --keys "i m m" --frames 2 --out ${w}/lambert_derivatives_dump.png
    COMPARE ${w}/lambert_derivatives.png ${w}/lambert_derivatives_dump.png)

  # The first frame comes before the warm-up (window/main_loop.cpp): a run of one frame never
  # pays it, and still draws the frame tp3-dump draws.
  tp3_window_test(window_first_frame_first PATTERN "pacing: none \\(--frames\\).*wrote [^ ]*first_frame.png"
    REJECT "warm-up|[Vv]alidation"
    WINDOW ${x} ${tp3} --validate --frames 1 --screenshot ${w}/first_frame.png
    DUMP ${dump} --validate --out ${w}/first_frame_dump.png
    COMPARE ${w}/first_frame.png ${w}/first_frame_dump.png)

  foreach(path auto swapchain)
    if(path STREQUAL auto)
      set(sfx "")
      set(p "")
      set(uses "present: shm \\(MIT-SHM.*")
    else()
      set(sfx _${path})
      set(p --present ${path})
      set(uses "present: ${path}.*")
    endif()
    # The rasterizer-thread line must be the one of the case the run is in (window_test.cmake).
    tp3_window_test(window_default_frame${sfx} RASTERIZER_THREADS
      PATTERN "${uses}device: llvmpipe[^\n]*\nanisotropic filtering: off, trilinear instead \\(llvmpipe cannot bound[^\n]*\n[0-9]+ rasterizer threads?[ ,:].*pacing: none \\(--frames\\).*warm-up \\(after the first frame\\): [0-9]+ pipelines made, [1-9][0-9]* off-screen first draws.*wrote [^ ]*default${sfx}.png \\(900x600"
      WINDOW ${x} ${tp3} ${p} --validate --frames 3 --screenshot ${w}/default${sfx}.png
      DUMP ${dump} --validate --out ${w}/default_dump${sfx}.png
      COMPARE ${w}/default${sfx}.png ${w}/default_dump${sfx}.png)
    tp3_window_test(window_keys${sfx} PATTERN "${uses}model = torus.*animate = true.*wrote"
      WINDOW ${x} ${tp3} ${p} --validate --keys ${keys} --frames 5 --screenshot ${w}/keys${sfx}.png
      DUMP ${dump} --validate --keys ${keys} --frames 5 --out ${w}/keys_dump${sfx}.png
      COMPARE ${w}/keys${sfx}.png ${w}/keys_dump${sfx}.png)
    # The accuracy lens: key l twice shows the error map (tessellation doubled by key 2), the
    # same bytes as tp3-dump's, with the lens's console line once its numbers are in.
    tp3_window_test(window_lens${sfx}
      PATTERN "${uses}tessellation = 64.*lens = 2 \\(error map\\).*lens error map: RMSE [0-9]+\\.[0-9][0-9], max [0-9]+ \\(1/255\\) over [0-9]+ covered pixels; frame [0-9.]+ ms, exact [0-9.]+ ms.*wrote"
      WINDOW ${x} ${tp3} ${p} --validate --keys "m m s 2 l l" --frames 6 --screenshot ${w}/lens${sfx}.png
      DUMP ${dump} --validate --keys "m m s 2 l l" --frames 6 --out ${w}/lens_dump${sfx}.png
      COMPARE ${w}/lens${sfx}.png ${w}/lens_dump${sfx}.png)
    tp3_window_test(window_resize${sfx} PATTERN "${uses}wrote [^ ]*resize${sfx}.png \\(640x480"
      WINDOW ${x} ${tp3} ${p} --validate --resize-at 2:640x480 --frames 4
             --screenshot ${w}/resize${sfx}.png
      DUMP ${dump} --validate --size 640x480 --out ${w}/resize_dump${sfx}.png
      COMPARE ${w}/resize${sfx}.png ${w}/resize_dump${sfx}.png)
    tp3_window_test(window_reload_shaders${sfx} PATTERN "${uses}shaders reloaded.*wrote"
      WINDOW ${x} ${tp3} ${p} --validate --keys v --frames 2 --screenshot ${w}/reload${sfx}.png
      DUMP ${dump} --validate --out ${w}/reload_dump${sfx}.png
      COMPARE ${w}/reload${sfx}.png ${w}/reload_dump${sfx}.png)
    # The script breaks line @LINE@ of the copy's lighting.glsl (appended after the last line).
    tp3_window_test(window_reload_broken_shaders${sfx}
      PATTERN "${uses}lighting.glsl:@LINE@:.*previous shaders stay in use"
      BREAK_SHADERS ${w}/broken_shaders${sfx}
      WINDOW ${x} ${tp3} ${p} --validate --shaders ${w}/broken_shaders${sfx} --keys "v i" --frames 2
             --screenshot ${w}/broken${sfx}.png
      DUMP ${dump} --validate --keys i --out ${w}/broken_dump${sfx}.png
      COMPARE ${w}/broken${sfx}.png ${w}/broken_dump${sfx}.png)
    # Minimised for 1.5 s (by tp3_wm_state, as a window manager would), paced at 10 frames a
    # second: no frame is drawn until it is restored, then the run ends as usual.
    tp3_window_test(window_minimise${sfx}
      PATTERN "${uses}minimised after [0-9]+ frames.*restored after.*no frame drawn while minimised"
      WINDOW ${x} bash ${CMAKE_SOURCE_DIR}/tests/window/minimise.sh $<TARGET_FILE:tp3_wm_state>
             ${tp3} ${p} --validate --frames 30 --max-fps 10 --screenshot ${w}/minimise${sfx}.png
      DUMP ${dump} --validate --out ${w}/minimise_dump${sfx}.png
      COMPARE ${w}/minimise${sfx}.png ${w}/minimise_dump${sfx}.png)
    # Transparent texels whose lists overflow on the first frame (a material alpha of 0.5 makes
    # every fragment partial, four and more deep): the lists grow and the frame is drawn again
    # before it is shown, so frames 1, 2 and 3 are all tp3-dump's.
    foreach(n 1 2 3)
      tp3_window_test(window_layers_grow${sfx}_frame${n}
        PATTERN "${uses}wrote [^ ]*layers_grow${sfx}_${n}.png \\(1200x600"
        WINDOW ${x} ${tp3} ${p} --validate --state ${CMAKE_SOURCE_DIR}/tests/window/half_transparent_teapot.json
               --frames ${n} --screenshot ${w}/layers_grow${sfx}_${n}.png
        DUMP ${dump} --validate --state ${CMAKE_SOURCE_DIR}/tests/window/half_transparent_teapot.json
             --out ${w}/layers_grow_dump${sfx}_${n}.png
        COMPARE ${w}/layers_grow${sfx}_${n}.png ${w}/layers_grow_dump${sfx}_${n}.png)
    endforeach()
  endforeach()

  # The shared-memory path refused: the X server has no MIT-SHM. auto falls back to the
  # swapchain in its one "present:" line and draws the same frame; an explicit shm exits 2.
  set(noshm ${TP3_XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset -extension MIT-SHM")
  tp3_window_test(window_present_auto_without_mit_shm
    PATTERN "present: swapchain[^\n]*; no shm: the X server :[0-9]+ has no MIT-SHM extension.*wrote"
    WINDOW ${noshm} ${tp3} --validate --frames 2 --screenshot ${w}/noshm.png
    DUMP ${dump} --validate --out ${w}/noshm_dump.png
    COMPARE ${w}/noshm.png ${w}/noshm_dump.png)
  tp3_window_test(window_present_shm_without_mit_shm EXPECT 2
    PATTERN "tp3: --present shm: the X server :[0-9]+ has no MIT-SHM extension.*usage: tp3"
    WINDOW ${noshm} ${tp3} --validate --present shm --frames 2)
  # Failures of the shared-memory path after start-up, made to happen by the test seam TP3_FAULT
  # (tools/window/faults.h): each falls back with one console line, tp3 goes on, and its frame
  # is still tp3-dump's. The start-up probe is a segment of the first frame's size, so a system
  # limit below it (kernel.shmmax) chooses the swapchain at once.
  set(fault ${CMAKE_COMMAND} -E env)
  tp3_window_test(window_shm_limit_at_start
    PATTERN "present: swapchain[^\n]*; no shm: shmget failed: Invalid argument.*wrote"
    WINDOW ${x} ${fault} TP3_FAULT=shmmax=2000000 ${tp3} --validate --frames 2
           --screenshot ${w}/shm_limit_start.png
    DUMP ${dump} --validate --out ${w}/shm_limit_start_dump.png
    COMPARE ${w}/shm_limit_start.png ${w}/shm_limit_start_dump.png)
  # 900x600 fits under the limit, 1200x800 not: the frames go through the X connection.
  tp3_window_test(window_shm_limit_on_resize
    PATTERN "present: shm.*present: no shared-memory segments at 1200x800 \\(shmget failed: Invalid argument\\): frames go through the X connection \\(PutImage\\) until a size that fits\nwrote [^ ]*shm_limit_resize.png \\(1200x800"
    WINDOW ${x} ${fault} TP3_FAULT=shmmax=2200000 ${tp3} --validate --resize-at 2:1200x800 --frames 4
           --screenshot ${w}/shm_limit_resize.png
    DUMP ${dump} --validate --size 1200x800 --out ${w}/shm_limit_resize_dump.png
    COMPARE ${w}/shm_limit_resize.png ${w}/shm_limit_resize_dump.png)
  # What the window shows after each fallback, read back from the X server (tests/window/shown.sh):
  # the scene does not animate, so it must be tp3-dump's frame. The resize runs with requests of
  # at most 262140 bytes, as on a server without BIG-REQUESTS (Xvfb cannot drop it): PutImage
  # goes in 15 bands of 54 rows.
  set(shown ${CMAKE_SOURCE_DIR}/tests/window/shown.sh $<TARGET_FILE:tp3_window_grab>)
  set(still "i m p LMB:30,-10 MMB:5,5 RMB:-20,10 WHEEL:3 a d j")
  tp3_window_test(window_shm_limit_on_resize_shown
    PATTERN "present: no shared-memory segments at 1200x800 \\(shmget failed: Invalid argument\\): frames go through the X connection \\(PutImage\\) until a size that fits.*tp3_window_grab: 1200x800"
    REJECT "until a size that fits.*until a size that fits"
    WINDOW ${x} bash ${shown} ${w}/shm_limit_shown.png "until a size that fits"
           ${fault} TP3_FAULT=shmmax=2200000,requestmax=262140 ${tp3} --validate --resize-at 2:1200x800
    DUMP ${dump} --validate --size 1200x800 --out ${w}/shm_limit_shown_dump.png
    COMPARE ${w}/shm_limit_shown.png ${w}/shm_limit_shown_dump.png)
  tp3_window_test(window_shm_import_refused
    PATTERN "present: shm[^\n]*imported with VK_EXT_external_memory_host.*present: the segments cannot be imported as device memory \\(refused by TP3_FAULT\\): frames are copied through a mapped buffer.*tp3_window_grab: 900x600"
    REJECT "mapped buffer.*mapped buffer"
    WINDOW ${x} bash ${shown} ${w}/shm_import.png "copied through a mapped buffer"
           ${fault} TP3_FAULT=import ${tp3} --validate --keys ${still}
    DUMP ${dump} --validate --keys ${still} --out ${w}/shm_import_dump.png
    COMPARE ${w}/shm_import.png ${w}/shm_import_dump.png)
  # The first frame's ShmPutImage names a segment the server never attached (BadShmSeg), so
  # all the window shows comes through the fallback.
  tp3_window_test(window_shm_put_refused
    PATTERN "present: shm[^\n]*imported.*present: X server error on the shared-memory present path: BadShmSeg [^\n]*: frames go through the X connection \\(PutImage\\) from now on.*tp3_window_grab: 900x600"
    REJECT "from now on.*from now on"
    WINDOW ${x} bash ${shown} ${w}/shm_put.png "from now on"
           ${fault} TP3_FAULT=put@1 ${tp3} --validate --keys ${still}
    DUMP ${dump} --validate --keys ${still} --out ${w}/shm_put_dump.png
    COMPARE ${w}/shm_put.png ${w}/shm_put_dump.png)
  # Then the first frame sent with core PutImage names a drawable the server does not know
  # (BadDrawable): a swapchain takes the window over, with one line more, and shows the frame.
  tp3_window_test(window_shm_core_put_refused
    PATTERN "present: shm[^\n]*imported.*present: X server error on the shared-memory present path: BadShmSeg [^\n]*: frames go through the X connection \\(PutImage\\) from now on\n.*present: X server error on the shared-memory present path: BadDrawable [^\n]*: frames go through the swapchain \\(VK_KHR_swapchain, FIFO\\) from now on\n.*tp3_window_grab: 900x600"
    REJECT "swapchain \\(VK_KHR_swapchain, FIFO\\) from now on.*from now on"
    WINDOW ${x} bash ${shown} ${w}/shm_core_put.png "through the swapchain"
           ${fault} TP3_FAULT=put@1,coreput@1 ${tp3} --validate --keys ${still}
    DUMP ${dump} --validate --keys ${still} --out ${w}/shm_core_put_dump.png
    COMPARE ${w}/shm_core_put.png ${w}/shm_core_put_dump.png)
  # A present that fails during a screenshot ends tp3 (exit 1, naming it) with nothing leaked:
  # the validation layer would name the readback buffer at the device's destruction.
  tp3_window_test(window_swapchain_present_fails_in_screenshot EXPECT 1
    PATTERN "present: swapchain.*vkQueuePresentKHR[^\n]*VK_ERROR_SURFACE_LOST_KHR"
    REJECT "validation"
    WINDOW ${x} ${fault} TP3_FAULT=present@2 ${tp3} --validate --present swapchain --frames 2
           --screenshot ${w}/present_fails.png)
  # A submit that fails in a screenshot's frame after the frame's first one (the transparent
  # teapot's frame is waited for, then drawn again while its lists grow) ends tp3 the same way,
  # without waiting for the fence that failed submit left reset (it waited for ever: timeout).
  tp3_window_test(window_swapchain_submit_fails_in_screenshot EXPECT 1
    PATTERN "present: swapchain.*vkQueueSubmit2[^\n]*VK_ERROR_OUT_OF_DEVICE_MEMORY"
    REJECT "validation"
    WINDOW ${x} ${fault} TP3_FAULT=submit@2 timeout 30 ${tp3} --validate --present swapchain
           --state ${CMAKE_SOURCE_DIR}/tests/window/half_transparent_teapot.json --frames 1
           --screenshot ${w}/submit_fails.png)

  # The same refusal from the kernel itself: kernel.shmmax at 4 MiB in an IPC namespace of the
  # test's own, a resize from 900x600 to 1800x1200.
  add_test(NAME window_present_small_shmmax
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/window/small_shmmax.sh ${tp3} ${dump} ${compare} ${w})
  set_tests_properties(window_present_small_shmmax PROPERTIES LABELS window RESOURCE_LOCK tp3_xvfb
    ENVIRONMENT "${TP3_WINDOW_TEST_ENV};TP3_TEST_NAME=window_present_small_shmmax"
    SKIP_RETURN_CODE 77 TIMEOUT 60)

  # The X server cannot attach the segments (its own IPC namespace, as behind a sandbox).
  add_test(NAME window_present_foreign_ipc
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/window/foreign_ipc.sh ${tp3} --validate)
  set_tests_properties(window_present_foreign_ipc PROPERTIES LABELS window
    ENVIRONMENT "${TP3_WINDOW_TEST_ENV}" SKIP_RETURN_CODE 77 TIMEOUT 60)

  # tp3 --bench's steady table, briefly (tiny frame counts, one small size): it starts its own
  # Xvfb without a display and prints the table for every model. Its figures are not checked: a benchmark.
  string(CONCAT pattern
    "X server :[0-9]+ \\(Xvfb, started by the bench\\).*"
    "\\| model \\| size \\| headless \\| swapchain window \\| ratio \\| X server CPU \\| shm window.*"
    "\\| cube \\| 160x120 \\| [0-9.]+ ms \\| [0-9.]+ ms \\| [0-9.]+x \\| [0-9.]+ ms \\| [0-9.]+ ms \\| [0-9.]+x \\| [0-9.]+ ms \\|.*"
    "\\| torus \\| 160x120 .*\\| sphere \\| 160x120 .*\\| teapot \\| 160x120 ")
  tp3_window_test(window_bench PATTERN "${pattern}"
    WINDOW ${CMAKE_COMMAND} -E env --unset=DISPLAY
           ${tp3} --validate --bench --bench-table steady --bench-frames 2,5 --bench-repeat 1
           --bench-size 160x120)
  set_tests_properties(window_bench PROPERTIES TIMEOUT 300)

  # tp3 --bench's state table, briefly (its first states, one small size, a few frames, the
  # validation layer on in every run): the default state is measured, each row has its figures,
  # and the table says how many states miss 60 Hz. No time is checked: a benchmark.
  string(CONCAT pattern
    "State table: 5 states.*160x120: [0-9]+ of 5 states over 16.7 ms \\(60 Hz\\), [0-9]+ over 3x the default state's [0-9.]+ ms.*"
    "\\| # \\| state \\| keys \\| median \\| p95 \\| x default \\| first present \\|.*"
    "\\| default \\(cube, filled, orthographic, Phong\\) \\| - \\| [0-9.]+ ms \\| [0-9.]+ ms \\| [0-9.]+x \\| [0-9.]+ ms \\|")
  tp3_window_test(window_bench_states PATTERN "${pattern}" REJECT "failed|FAILED|[Vv]alidation"
    WINDOW ${x} ${tp3} --validate --bench --bench-table states --bench-size 160x120 --bench-model cube
           --bench-frames 2,4 --bench-state-limit 5)
  set_tests_properties(window_bench_states PROPERTIES TIMEOUT 120)

  # tp3 --bench's key table, briefly (one model, size and shading, keys 0.4 s apart), with the
  # validation layer on in every run: each key of the sequence (the one of
  # tools/bench/window/key_script.cpp) has its row in the cold and the warm table, the summary
  # has both, and the cold run started with empty caches and left files in them. No time is
  # checked: a benchmark.
  set(sequence i i r s a z d e j u x p LEFT UP RIGHT DOWN t c k o o i r g n n t o SPACE 0 v m)
  list(LENGTH sequence count)
  set(pattern "key sequence \\(${count} keys\\): ${sequence}")
  string(REPLACE ";" " " pattern "${pattern}")
  set(row "[0-9.]+ \\| [0-9.]+ \\| [noyes*]+ \\| [0-9.]+ \\|")
  foreach(cache cold warm)
    string(APPEND pattern ".*cube, 320x240, ${cache} caches.*\\| # \\| key \\| uber worst \\| steady \\| froze \\| before \\|[^\n]*\n[^\n]*\n")
    set(n 0)
    foreach(key ${sequence})
      math(EXPR n "${n} + 1")
      string(APPEND pattern "\\| ${n} \\| ${key} \\| ${row}\n")
    endforeach()
  endforeach()
  string(APPEND pattern ".*Keys that froze the window, of ${count}.*"
    "\\| cube \\| 320x240 \\| cold \\| [0-9]+ \\|\n\\| cube \\| 320x240 \\| warm \\| [0-9]+ \\|.*"
    "\\| cube \\| 320x240 \\| uber \\| cold \\| 0 -> [1-9][0-9]* \\| 0 -> [1-9][0-9]* \\|")
  tp3_window_test(window_bench_keys PATTERN "${pattern}" REJECT "failed|[Vv]alidation"
    WINDOW ${x} ${tp3} --validate --bench --bench-table keys --bench-size 320x240 --bench-model cube
           --bench-shading uber --bench-cache cold --bench-cache warm --bench-key-gap 400)
  set_tests_properties(window_bench_keys PROPERTIES TIMEOUT 120)

  # The paced window (no --frames) in hybrid shading, keys pressed into its queue with time
  # between them: the variants one key away are built ahead of their key and first drawn
  # off-screen (engine/render/anticipation.h), evicted past the bound while frames are in
  # flight, under the validation layer, on both present paths.
  foreach(path shm swapchain)
    tp3_window_test(window_anticipates_${path}
      PATTERN "hybrid: [0-9]+ variants built \\([1-9][0-9]* ahead of their key, [0-9]+ of those dropped unused\\), [1-9][0-9]* first drawn off-screen"
      REJECT "[Vv]alidation|warning|error"
      WINDOW ${x} ${tp3} --validate --present ${path} --size 320x240 --bench-inject "i r t o o g n i"
             --bench-key-gap 400)
    set_tests_properties(window_anticipates_${path} PROPERTIES TIMEOUT 120)
  endforeach()

  # Real X events through GLFW's callbacks (xdotool types, drags and scrolls into the window).
  # tools/install-deps.sh installs xdotool: a missing one is a broken set-up, not a skip.
  find_program(TP3_XDOTOOL xdotool REQUIRED)
  if(TP3_XDOTOOL)
    set(pattern "${TP3_INTERACTIVE_PATTERN}")
    # Interactive (no --frames): paced at the monitor's refresh rate.
    foreach(path auto swapchain)
      if(path STREQUAL auto)
        tp3_window_test(window_interactive
          PATTERN "present: shm.*pacing: at most [0-9]+ frames a second.*${pattern}"
          WINDOW ${x} bash ${CMAKE_SOURCE_DIR}/tests/window/interactive.sh ${tp3} --validate)
      else()
        tp3_window_test(window_interactive_${path}
          PATTERN "present: ${path}.*pacing: at most [0-9]+ frames a second.*${pattern}"
          WINDOW ${x} bash ${CMAKE_SOURCE_DIR}/tests/window/interactive.sh ${tp3} --validate
                 --present ${path})
      endif()
    endforeach()
  endif()
endif()
