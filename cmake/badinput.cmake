# Bad input, each with a test: state files, textures, options, keys and mouse tokens, sizes, the
# display going away; and the soak (tp3 --soak under xvfb-run, label soak).
#
# Each bad input must give one clear message naming the problem; a command-line run exits 2 with
# the usage line and leaves every file the user gave as it was (tests/badinput/expect.cmake checks
# inputs and pre-existing outputs byte for byte); the window keeps running with its previous good
# state where it can. Cases tested elsewhere are not repeated here: tests/CMakeLists.txt (dump_*),
# cmake/window.cmake (window_*), tests/unit/state_json_test.cpp, tests/unit/texture_test.cpp,
# tests/unit/controls_test.cpp.
# Included by CMakeLists.txt after cmake/window.cmake (it needs the tp3 and tp3-dump targets).
if(NOT TP3_BUILD_TESTS)
  return()
endif()
if(NOT DEFINED TP3_TEST_ENV)  # defined by the top level or tests/CMakeLists.txt, same values
  set(TP3_TEST_ENV
    VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
    VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
    TP3_VALIDATE=1 LP_NUM_THREADS=2)
endif()

set(bi ${CMAKE_SOURCE_DIR}/tests/badinput)
set(biw ${CMAKE_BINARY_DIR}/badinput)  # the runs' output files (sentinels)
file(MAKE_DIRECTORY ${biw})
# TP3_RUN (CMakeLists.txt): Wine before each program in the Windows build.
set(dump ${TP3_RUN}$<TARGET_FILE:tp3-dump>)
set(tp3 ${TP3_RUN}$<TARGET_FILE:tp3>)

# tp3_bad_input(name EXPECT code PATTERN regex PREFIX "tp3: " LABEL cli|window CMD cmd...
#               [UNCHANGED files...] [SENTINELS files...] [ENV VAR=value...])
function(tp3_bad_input name)
  cmake_parse_arguments(PARSE_ARGV 1 B "" "EXPECT;PATTERN;PREFIX;LABEL;TIMEOUT"
                        "CMD;UNCHANGED;SENTINELS;ENV")
  if(NOT B_TIMEOUT)
    set(B_TIMEOUT 120)
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND}
    "-DCMD=${B_CMD}" -DEXPECT=${B_EXPECT} "-DPATTERN=${B_PATTERN}" "-DPREFIX=${B_PREFIX}"
    "-DUNCHANGED=${B_UNCHANGED}" "-DSENTINELS=${B_SENTINELS}" -P ${bi}/expect.cmake)
  set_tests_properties(${name} PROPERTIES LABELS "badinput;${B_LABEL}"
                       ENVIRONMENT "${TP3_TEST_ENV};${B_ENV}" TIMEOUT ${B_TIMEOUT})
endfunction()

# ---- tp3-dump: state files (each a copy of the default state with one fault) ----
# The input must stay as it was, and so must the outputs named on the command line, which
# already exist: nothing is written before the state has been read.
foreach(case
    "syntax_error|syntax_error.json: invalid JSON \\(byte [0-9]+\\): .*line [0-9]+"
    "truncated|truncated.json: invalid JSON \\(byte [0-9]+\\)"
    "empty|empty.json: invalid JSON \\(byte [0-9]+\\)"
    "wrong_type|wrong_type.json: LightSource.spotCutoff: expected a number in \\[0,90\\] or 180, got \"17\""
    "unknown_field|unknown_field.json: scene.frobnicate: unknown field"
    "out_of_range|out_of_range.json: scene.model: expected an integer in 0..6 .*got 9"
    "non_finite|non_finite.json: invalid JSON.*1e999"
    "beyond_float|beyond_float.json: view.cameraDistance: expected a number > 0, got 1e\\+300 \\(beyond float range\\)")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 file)
  list(GET case 1 pattern)
  tp3_bad_input(badinput_dump_state_${file} EXPECT 2 LABEL cli PREFIX "tp3-dump: "
    PATTERN "${pattern}.*usage: tp3-dump"
    CMD ${dump} --state ${bi}/${file}.json --out ${biw}/${file}.png --state-out ${biw}/${file}.out.json
    UNCHANGED ${bi}/${file}.json
    SENTINELS ${biw}/${file}.png ${biw}/${file}.out.json)
endforeach()

# ---- tp3-dump: textures (TP3_TEXTURE_DIR holds a bad de.png; key t selects it) ----
foreach(case
    "empty|empty file"
    "truncated|cannot decode \\(truncated or corrupt data\\)"
    "huge|image is 20000x20000, each side must be in 1..16384"
    # the fuzz_texture crash (a 16-bit PNM read past its buffer): needs texture_io's PNG check
    "not_png|not a readable image")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 dir)
  list(GET case 1 pattern)
  tp3_bad_input(badinput_dump_texture_${dir} EXPECT 2 LABEL cli PREFIX "tp3-dump: "
    PATTERN "textures_${dir}/de.png: ${pattern}.*usage: tp3-dump"
    CMD ${dump} --keys t --out ${biw}/texture_${dir}.png
    UNCHANGED ${bi}/textures_${dir}/de.png
    SENTINELS ${biw}/texture_${dir}.png
    ENV TP3_TEXTURE_DIR=${bi}/textures_${dir})
endforeach()
# A state file that shows a texture, with no texture there.
tp3_bad_input(badinput_dump_state_texture_missing EXPECT 2 LABEL cli PREFIX "tp3-dump: "
  PATTERN "no_textures_here/de.png: cannot open: No such file or directory.*usage: tp3-dump"
  CMD ${dump} --state ${bi}/dice_texture.json --out ${biw}/state_texture.png
  UNCHANGED ${bi}/dice_texture.json SENTINELS ${biw}/state_texture.png
  ENV TP3_TEXTURE_DIR=${biw}/no_textures_here)

# ---- tp3-dump: mouse tokens and sizes (unknown options and keys, 0x0: tests/CMakeLists.txt) ----
# name|keys|message (the keys are joined with spaces)
foreach(case
    "mouse_not_a_number|i LMB:x,y|input 'LMB:x,y': 'x' is not a number"
    "mouse_malformed|RMB:3|malformed input 'RMB:3': expected RMB:dx,dy"
    "mouse_unknown|XMB:1,2|unknown input 'XMB:1,2'"
    "wheel_out_of_range|WHEEL:1e999|input 'WHEEL:1e999': number '1e999' is out of range")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 name)
  list(GET case 1 keys)
  list(GET case 2 pattern)
  tp3_bad_input(badinput_dump_${name} EXPECT 2 LABEL cli PREFIX "tp3-dump: "
    PATTERN "${pattern}.*usage: tp3-dump"
    CMD ${dump} --keys "${keys}" --out ${biw}/mouse.png SENTINELS ${biw}/mouse.png)
endforeach()
tp3_bad_input(badinput_dump_size_huge EXPECT 2 LABEL cli PREFIX "tp3-dump: "
  PATTERN "--size: each side must be in 1..16384, got '100000x100000'.*usage: tp3-dump"
  CMD ${dump} --size 100000x100000 --out ${biw}/size.png SENTINELS ${biw}/size.png)
# 2^32 + 1 wraps to 1 in sscanf's %d: refused only with the digit-by-digit parse (cli_args.cpp).
tp3_bad_input(badinput_dump_size_overflow EXPECT 2 LABEL cli PREFIX "tp3-dump: "
  PATTERN "--size: each side must be in 1..16384, got '4294967297x1'.*usage: tp3-dump"
  CMD ${dump} --size 4294967297x1 --out ${biw}/size.png SENTINELS ${biw}/size.png)

# ---- tp3: what fails before a window opens (no display needed) ----
tp3_bad_input(badinput_window_size_zero EXPECT 2 LABEL window PREFIX "tp3: "
  PATTERN "--size: each side must be in 1..16384, got '0x0'.*usage: tp3"
  CMD ${tp3} --size 0x0 --frames 1)
tp3_bad_input(badinput_window_size_huge EXPECT 2 LABEL window PREFIX "tp3: "
  PATTERN "--size: each side must be in 1..16384, got '100000x100000'.*usage: tp3"
  CMD ${tp3} --size 100000x100000 --frames 1)
tp3_bad_input(badinput_window_mouse_token EXPECT 2 LABEL window PREFIX "tp3: "
  PATTERN "input 'LMB:x,y': 'x' is not a number.*usage: tp3"
  CMD ${tp3} --keys "i LMB:x,y" --frames 1)
tp3_bad_input(badinput_window_soak_count EXPECT 2 LABEL window PREFIX "tp3: "
  PATTERN "--soak: expected an integer in 1..1000000, got '0'.*usage: tp3"
  CMD ${tp3} --soak 0)
tp3_bad_input(badinput_window_soak_seed EXPECT 2 LABEL window PREFIX "tp3: "
  PATTERN "--seed: expected an integer in 0..18446744073709551615, got '-1'.*usage: tp3"
  CMD ${tp3} --soak 10 --seed -1)
foreach(file syntax_error wrong_type out_of_range)
  tp3_bad_input(badinput_window_state_${file} EXPECT 2 LABEL window PREFIX "tp3: "
    PATTERN "${file}.json: .*usage: tp3"
    CMD ${tp3} --state ${bi}/${file}.json --screenshot ${biw}/window_${file}.png
    UNCHANGED ${bi}/${file}.json SENTINELS ${biw}/window_${file}.png)
endforeach()
# Needs tp3_window.cpp's texture check (a texture is otherwise first read mid-frame).
tp3_bad_input(badinput_window_texture_missing EXPECT 2 LABEL window PREFIX "tp3: "
  PATTERN "no_textures_here/de.png: cannot open: No such file or directory.*usage: tp3"
  CMD ${tp3} --keys t --screenshot ${biw}/window_texture.png
  SENTINELS ${biw}/window_texture.png
  ENV TP3_TEXTURE_DIR=${biw}/no_textures_here)
tp3_bad_input(badinput_window_state_texture_truncated EXPECT 2 LABEL window PREFIX "tp3: "
  PATTERN "textures_truncated/de.png: cannot decode.*usage: tp3"
  CMD ${tp3} --state ${bi}/dice_texture.json --frames 1
  UNCHANGED ${bi}/dice_texture.json ${bi}/textures_truncated/de.png
  ENV TP3_TEXTURE_DIR=${bi}/textures_truncated)

# The display-loss and soak tests kill and restart X servers around the window (POSIX shell
# scripts and X clients of their own): not for the Windows build under Wine.
if(WIN32)
  return()
endif()
find_program(TP3_XVFB_RUN xvfb-run)
find_program(TP3_XVFB Xvfb)
if(NOT TP3_XVFB_RUN OR NOT TP3_XVFB)
  message(STATUS "xvfb-run or Xvfb not found: the display-loss and soak tests are left out")
  return()
endif()
set(x ${TP3_XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset")  # -noreset: cmake/window.cmake

# ---- tp3 in a window ----
# Key t pressed (by the soak's input sequence, through the controls table) while the texture file
# is unusable: one message each time, the texture stays as it was, the window goes on.
tp3_bad_input(badinput_window_texture_while_running EXPECT 0 LABEL window
  PATTERN "textures_truncated/de.png: cannot decode.*the texture stays as it was.*soak: 400 frames presented"
  CMD ${x} ${tp3} --validate --size 320x240 --soak 400 --seed 3
  ENV TP3_TEXTURE_DIR=${bi}/textures_truncated TIMEOUT 180)
set_tests_properties(badinput_window_texture_while_running PROPERTIES RESOURCE_LOCK tp3_xvfb)
# Review F1: the same file, the window paced (its idle time anticipates the states one key
# away, key t's among them) and no key pressed: the window goes on (before: after about a
# second it closed with exit 2 and the usage line), and it did anticipate.
tp3_bad_input(badinput_window_texture_anticipated EXPECT 0 LABEL window
  PATTERN "pacing: at most 60 frames.*hybrid: [0-9]+ variants built [(][1-9][0-9]* ahead of their key"
  CMD ${x} ${tp3} --validate --size 320x240 --max-fps 60 --frames 150
  ENV TP3_TEXTURE_DIR=${bi}/textures_truncated TIMEOUT 180)
set_tests_properties(badinput_window_texture_anticipated PROPERTIES RESOURCE_LOCK tp3_xvfb)
# The X server killed under a running tp3: GLFW 3.3 leaves a lost connection to Xlib, whose I/O
# error handler (tp3's, window/x11_glfw.h) prints "X connection to :N broken" and exits 1; no
# crash, no hang.
# On both present paths: lavapipe's default, shm (its own X connection breaks too: it lets Xlib
# report it, window/x11_shm.h), and the swapchain.
tp3_bad_input(badinput_display_lost EXPECT 0 LABEL window
  PATTERN "present: shm.*X connection to :[0-9]+ broken.*tp3 exit code: 1[^0-9]"
  CMD bash ${bi}/display_lost.sh ${tp3} --validate --size 320x240 TIMEOUT 180)
tp3_bad_input(badinput_display_lost_swapchain EXPECT 0 LABEL window
  PATTERN "present: swapchain.*X connection to :[0-9]+ broken.*tp3 exit code: 1[^0-9]"
  CMD bash ${bi}/display_lost.sh ${tp3} --validate --present swapchain --size 320x240 TIMEOUT 180)

# ---- soak (label soak) ----
# Three soaks, each its own seed, at 320x240 with validation on: seeded random keys (every key of
# the table but q and ESC; v after frames 1 and 455 and every 2,500th), drags, wheel steps and
# resizes, after two warm-up tours (tools/bench/window/soak.cpp). Each frame's time and inputs go to
# build/soak/<test>.log; after the warm-up (frame 1,000) a frame over the larger of 1 s and 50
# times the median stops the run (bench/window/frame_times.h); the median and worst frame are printed.
# The memory is read at a reference frame and after the last, each after 10 frames of the same
# scene (soak.cpp): frame 2,000 in the 10,000-frame soaks (lavapipe compiles code for the
# combinations the random keys meet first until then), else frame 1,000. The heap in use at the
# end (malloc's, a leak's measure) must be within 5% of the reference's, the resident memory
# within 15% (the heap's fragmentation alone moves it by up to 5% between runs of one seed).
#   soak            --shading uber, lavapipe's default present path (shm), 10,000 frames
#   soak_hybrid     hybrid (the default shading), shm, 10,000 frames: the tours reach every
#                   variant (152), of which the cache keeps the 12 most recently drawn
#                   (kDefaultMaxVariants) beside the 24 über pipelines: 36 model pipelines at
#                   the reference and at the end; both readings are taken with only the frame's
#                   own variants (the others retired: which dozen are kept depends on the keys
#                   before, and one costs 2-4 MB)
#   soak_swapchain  --shading uber on the swapchain path, 3,000 frames (its resize path)
# Under the sanitizers the memory check is off (their allocator holds freed memory back on
# purpose) and the runs shorter (each frame is several times slower).
if(TP3_SANITIZE)
  set(TP3_SOAK_FRAMES 2000 CACHE STRING "Frames of the uber and hybrid soak tests")
  set(TP3_SOAK_SWAPCHAIN_FRAMES 1500 CACHE STRING "Frames of the swapchain soak test")
  set(TP3_SOAK_PACED_FRAMES 1500 CACHE STRING "Frames of the paced hybrid soak test")
  set(check OFF)
else()
  set(TP3_SOAK_FRAMES 10000 CACHE STRING "Frames of the uber and hybrid soak tests")
  set(TP3_SOAK_SWAPCHAIN_FRAMES 3000 CACHE STRING "Frames of the swapchain soak test")
  set(TP3_SOAK_PACED_FRAMES 3000 CACHE STRING "Frames of the paced hybrid soak test")
  set(check ON)
endif()
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/soak)
# tp3_soak(name frames seed pipelines tp3-options...)
# The bound on the model pipelines: 24 über (Lambert or not x opaque, each transparent layer
# and, on llvmpipe, the wireframe in both styles Auto picks from, render/wireframe.h) and the 12
# variants kept (render/model_pipelines.h, kDefaultMaxVariants); 28 before the wireframe had two.
set(TP3_SOAK_MAX_PIPELINES 36)
function(tp3_soak name frames seed pipelines)
  string(REPLACE ";" "\\;" options "${ARGN}")
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND}
    "-DCMD=${x};${tp3};--validate;${ARGN};--size;320x240;--soak;${frames};--seed;${seed};--soak-log;${CMAKE_BINARY_DIR}/soak/${name}.log"
    -DFRAMES=${frames} -DCHECK_MEMORY=${check} -DCHECK_PIPELINES=${pipelines} -DMAX_PIPELINES=${TP3_SOAK_MAX_PIPELINES} -DTOLERANCE=5 -DRSS_TOLERANCE=15
    -P ${CMAKE_SOURCE_DIR}/tests/soak/soak_check.cmake)
  set_tests_properties(${name} PROPERTIES LABELS soak ENVIRONMENT "${TP3_TEST_ENV}"
                       RESOURCE_LOCK tp3_xvfb TIMEOUT 900)
endfunction()
tp3_soak(soak ${TP3_SOAK_FRAMES} 1 OFF --shading uber)
tp3_soak(soak_hybrid ${TP3_SOAK_FRAMES} 2 ON --shading hybrid)
tp3_soak(soak_swapchain ${TP3_SOAK_SWAPCHAIN_FRAMES} 3 OFF --present swapchain --shading uber)
# soak_hybrid_paced: hybrid at 60 frames a second (--max-fps 60), as a person's session runs:
# one random event every 12 frames, the lens and tessellation keys too, so that anticipation,
# off-screen first draws and eviction run in the idle time between frames; it starts with a
# truncated die (key t refuses) and gets the usable files at frame 600. Every pipeline kept
# is counted at the readings (ready, and made but waiting for a first draw), and the frames written at 1000,
# 1250, ... and the last are each tp3-dump's for their state.
# Its memory (heap and resident) at the end may be at most 30% above frame 1,000's: paced, what exists then depends
# on timing (what anticipation had made ahead, which worker threads' heaps were used), measured
# -3% to +17% over four runs of the same seed; a leak of 0.5 MB per event (about 250 events)
# would still show as +50%. The unpaced soaks, deterministic, hold the 5% line on the heap.
set(paced_frames ${CMAKE_BINARY_DIR}/soak/soak_hybrid_paced.frames)
add_test(NAME soak_hybrid_paced COMMAND ${CMAKE_COMMAND}
  "-DCMD=${x};${tp3};--validate;--shading;hybrid;--max-fps;60;--size;320x240;--soak;${TP3_SOAK_PACED_FRAMES};--seed;4;--soak-log;${CMAKE_BINARY_DIR}/soak/soak_hybrid_paced.log;--soak-frames;${paced_frames};--soak-fix-textures;${CMAKE_SOURCE_DIR}/textures"
  -DFRAMES=${TP3_SOAK_PACED_FRAMES} -DCHECK_MEMORY=${check} -DCHECK_PIPELINES=ON -DSAME_PIPELINES=OFF
  -DMAX_PIPELINES=${TP3_SOAK_MAX_PIPELINES} -DTOLERANCE=30 -DRSS_TOLERANCE=30 -DFRAMES_DIR=${paced_frames} -DDUMP=$<TARGET_FILE:tp3-dump> -DDUMP_TEXTURES=${CMAKE_SOURCE_DIR}/textures
  -DCOMPARE=$<TARGET_FILE:tp3_png_compare> "-DREFUSED=de.png: cannot decode.*the texture stays as it was"
  -P ${CMAKE_SOURCE_DIR}/tests/soak/soak_check.cmake)
set_tests_properties(soak_hybrid_paced PROPERTIES LABELS soak RESOURCE_LOCK tp3_xvfb TIMEOUT 900
  ENVIRONMENT "${TP3_TEST_ENV};TP3_TEXTURE_DIR=${bi}/textures_truncated")
