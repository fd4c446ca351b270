#!/usr/bin/env bash
# Runs a Windows program under Debian's wine64: the Windows build's CMAKE_CROSSCOMPILING_EMULATOR
# (tools/build-windows.sh), through which every test of that build runs. Wine's own messages
# off; the validation layer inserted by the host's loader, which Wine's vulkan-1.dll calls: the
# program sees no layer (winevulkan lists none, and Wine hides VK_* variables from it), so
# TP3_HOST_VALIDATION=1 tells it that --validate is met all the same (engine/gpu/context.cpp).
set -euo pipefail
export WINEDEBUG=${WINEDEBUG:--all}
# A crash ends the program (and fails its test) instead of waiting in winedbg for ever.
export WINEDLLOVERRIDES=${WINEDLLOVERRIDES:-winedbg.exe=d}
export VK_INSTANCE_LAYERS=${VK_INSTANCE_LAYERS:-VK_LAYER_KHRONOS_validation}
export TP3_HOST_VALIDATION=${TP3_HOST_VALIDATION:-1}
# Wine 8.0's loader sometimes fails its own teardown after the program has ended ("Inconsistency
# detected by ld.so: dl-fini.c: 87: _dl_fini: Assertion ... failed", exit 127; 1 run in about
# 600 here): the program's exit code is lost, so such a run, and only such a run, is run again.
wine=${TP3_WINE:-/usr/lib/wine/wine64}  # another Wine: TP3_WINE
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for attempt in 1 2; do
  # stderr through tee into the log, stdout as it was; the pipeline ends after the tee.
  set +e
  { "$wine" "$@" 2>&1 1>&3 3>&- | tee "$log" >&2 3>&-; status=${PIPESTATUS[0]}; } 3>&1
  set -e
  if [ "$status" -eq 127 ] && grep -q "Inconsistency detected by ld.so: dl-fini.c" "$log" && [ "$attempt" -eq 1 ]; then
    echo "wine-run.sh: Wine's loader failed at exit (not the program): running it again" >&2
    continue
  fi
  exit "$status"
done
