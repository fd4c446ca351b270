# The soak test, with cmake -P (cmake/badinput.cmake): runs CMD (tp3 --soak N ... under
# xvfb-run, validation on) and checks that
#   - it exits 0 (no crash, no stall: tp3 stops at the first and exits 1, bench/window/frame_times.h;
#     --validate's exit 3 means a validation message) having presented all FRAMES frames, with
#     no validation or sanitizer message in its output, each press of v having reloaded the
#     shaders, and printed its median and worst frame;
#   - when CHECK_MEMORY is on, its heap in use (what malloc has handed out: a leak's measure,
#     whatever the fragmentation) after the last frame is within TOLERANCE percent of the heap
#     in use at the reference (frame 2000, or 1000 paced; both printed), and its resident memory
#     within RSS_TOLERANCE percent (what is not malloc's: lavapipe's compiled code, mappings);
#     in hybrid (CHECK_PIPELINES) at most that much above them;
#   - when CHECK_PIPELINES is on (hybrid), the model pipelines kept at the end (ready, and made
#     but waiting for a first draw) are as many as at the reference (unless SAME_PIPELINES is OFF: paced, what
#     anticipation has made ahead at a reading depends on the idle time), and at most
#     MAX_PIPELINES (the über pipelines and the bounded variant cache: the least recently drawn
#     variants are destroyed past the bound);
#   - when FRAMES_DIR is set (tp3 --soak-frames), every frame written there as presented is the
#     frame tp3-dump (DUMP, with TP3_TEXTURE_DIR=DUMP_TEXTURES) draws from its state, byte for
#     byte (COMPARE, png_compare);
#   - when REFUSED is set, that pattern (a key refused for an unusable texture) is in the output.
# Under AddressSanitizer CHECK_MEMORY is off: the allocator's quarantine (freed memory held back
# to catch use-after-free) grows the RSS by design.
list(REMOVE_ITEM CMD "")
string(TIMESTAMP start "%s")
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
set(all "${out}${err}")
# The inputs' console lines are thousands: show the soak's own lines, and any problem.
string(REGEX MATCHALL "(soak|memory|device|tp3|  [0-9]+  )[^\n]*" summary "${all}")
string(REPLACE ";" "\n" summary "${summary}")
message("${summary}\n(${seconds} s)")
if(NOT rc EQUAL 0)
  string(LENGTH "${all}" length)
  if(length GREATER 20000)
    math(EXPR from "${length} - 20000")
    string(SUBSTRING "${all}" ${from} -1 all)
  endif()
  message("${all}")
  message(FATAL_ERROR "tp3 --soak exited ${rc}")
endif()
foreach(bad "\\[validation " "AddressSanitizer" "LeakSanitizer" "runtime error:")
  string(REGEX MATCH "[^\n]*${bad}[^\n]*" line "${all}")
  if(line)
    message(FATAL_ERROR "the output has a message: ${line}")
  endif()
endforeach()
if(NOT all MATCHES "soak: ${FRAMES} frames presented")
  message(FATAL_ERROR "tp3 did not present ${FRAMES} frames")
endif()
# Key v is pressed on fixed frames (tools/bench/window/soak.cpp): each press must have reloaded.
if(all MATCHES "shader reload failed")
  message(FATAL_ERROR "a shader reload failed during the soak")
endif()
string(REGEX MATCHALL "shaders reloaded from" reloads "${all}")
list(LENGTH reloads reloaded)
if(reloaded EQUAL 0 OR NOT all MATCHES " ${reloaded} shader reloads")
  message(FATAL_ERROR "the soak pressed v and ${reloaded} reloads were reported")
endif()
if(NOT all MATCHES "soak: median frame [0-9.]+ ms, worst frame [0-9]+: [0-9.]+ ms")
  message(FATAL_ERROR "no median and worst frame printed")
endif()
if(NOT all MATCHES "memory: VmRSS after ([0-9]+) frames = ([0-9]+) kB \\(the reference: ([0-9]+) model pipelines\\)")
  message(FATAL_ERROR "no memory reading at the reference frame")
endif()
set(reference ${CMAKE_MATCH_1})
set(atReference ${CMAKE_MATCH_2})
set(pipelines ${CMAKE_MATCH_3})
if(NOT all MATCHES "memory: VmRSS after ${FRAMES} frames = ([0-9]+) kB[^\n]*; ([0-9]+) model pipelines")
  message(FATAL_ERROR "no memory reading at frame ${FRAMES}")
endif()
set(atEnd ${CMAKE_MATCH_1})
if(NOT DEFINED SAME_PIPELINES)
  set(SAME_PIPELINES ON)
endif()
if(CHECK_PIPELINES AND SAME_PIPELINES AND NOT CMAKE_MATCH_2 EQUAL pipelines)
  message(FATAL_ERROR "${pipelines} model pipelines at frame ${reference}, ${CMAKE_MATCH_2} at the end: "
                      "the variant cache was not full at the reference")
endif()
if(CHECK_PIPELINES AND (pipelines GREATER MAX_PIPELINES OR CMAKE_MATCH_2 GREATER MAX_PIPELINES))
  message(FATAL_ERROR "${pipelines} model pipelines at frame ${reference}, ${CMAKE_MATCH_2} at the end: "
                      "more than the bound, ${MAX_PIPELINES}")
endif()
# check_growth(what before after tolerance): fails if after is more than tolerance percent
# above before, or (über and swapchain soaks, whose pipelines are the same at both) below it.
# Hybrid retires every variant but the frame's before both readings (soak.cpp), so what they
# hold is the same; a drop there is still no leak.
function(check_growth what before after tolerance)
  math(EXPR growth "${after} - ${before}")
  math(EXPR permille "1000 * ${growth} / ${before}")
  message("soak: ${what} ${before} kB after ${reference} frames, ${after} kB after ${FRAMES} "
          "(${growth} kB, ${permille} per mille)")
  if(CHECK_MEMORY)
    math(EXPR limit "${tolerance} * 10")
    if(permille GREATER limit OR (NOT CHECK_PIPELINES AND permille LESS -${limit}))
      message(FATAL_ERROR "the ${what} moved by more than ${tolerance}% between frame "
                          "${reference} and frame ${FRAMES}")
    endif()
  endif()
endfunction()
check_growth("resident memory" ${atReference} ${atEnd} ${RSS_TOLERANCE})
# The heap reading is glibc's: under the sanitizers (CHECK_MEMORY off) their allocator's is
# "unknown".
if(CHECK_MEMORY)
  if(NOT all MATCHES "memory: heap in use after ${reference} frames = ([0-9]+) kB")
    message(FATAL_ERROR "no heap reading at the reference")
  endif()
  set(heapAtReference ${CMAKE_MATCH_1})
  if(NOT all MATCHES "memory: heap in use after ${FRAMES} frames = ([0-9]+) kB")
    message(FATAL_ERROR "no heap reading at frame ${FRAMES}")
  endif()
  check_growth("heap in use" ${heapAtReference} ${CMAKE_MATCH_1} ${TOLERANCE})
endif()

if(REFUSED AND NOT all MATCHES "${REFUSED}")
  message(FATAL_ERROR "no key was refused for an unusable texture (${REFUSED}): the run did not test it")
endif()
if(FRAMES_DIR)
  file(GLOB states ${FRAMES_DIR}/*.json)
  list(LENGTH states count)
  if(count LESS 2)
    message(FATAL_ERROR "tp3 --soak-frames wrote ${count} frames to ${FRAMES_DIR}")
  endif()
  foreach(state ${states})
    string(REGEX REPLACE "\\.json$" "" base "${state}")
    # The textures the soak ended with (--soak-fix-textures), not the test's unusable ones.
    execute_process(COMMAND ${CMAKE_COMMAND} -E env TP3_TEXTURE_DIR=${DUMP_TEXTURES} ${DUMP} --state ${state} --out ${base}.dump.png RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "tp3-dump --state ${state} exited ${rc}: ${o}${e}")
    endif()
    execute_process(COMMAND ${COMPARE} ${base}.png ${base}.dump.png 0 RESULT_VARIABLE rc OUTPUT_VARIABLE o)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "the frame presented at ${base}.png is not tp3-dump's for its state: ${o}")
    endif()
  endforeach()
  message("soak: ${count} frames as presented, each tp3-dump's for its state, byte for byte")
endif()
