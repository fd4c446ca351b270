#!/usr/bin/env bash
# The Windows build's test suite under wine64 on lavapipe: builds DIR (default build-windows/)
# with tools/build-windows.sh, then runs its ctest (each program through tools/wine-run.sh, the
# build's CMAKE_CROSSCOMPILING_EMULATOR) on one X server for the whole run, which Wine needs for
# winevulkan and tp3.exe's window. Labels unit, render, cli, badinput and window by default;
# extra arguments go to ctest instead, e.g.
#   bash tools/run-windows-tests.sh build-windows -L unit
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build-windows
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then dir=$1; shift; fi
bash tools/build-windows.sh "$dir"
[ $# -gt 0 ] || set -- -L 'unit|render|cli|badinput|window'
# A fresh Wine prefix for the run, inside the build tree: nothing of the user's ~/.wine is used
# or changed, and a first run's set-up (wineboot, about 20 s) is done before the tests start.
export WINEPREFIX
WINEPREFIX=$(cd "$dir" && pwd)/wine-prefix
export WINEDEBUG=-all WINEDLLOVERRIDES=winedbg.exe=d
start=$(date +%s)
status=0
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" bash -c '
  /usr/lib/wine/wine64 wineboot --init >/dev/null 2>&1 || true
  exec ctest --test-dir "$0/build" --output-on-failure -j2 --timeout 900 "$@"' "$dir" "$@" || status=$?
echo "Windows suite (wine64): $(( $(date +%s) - start )) s, ctest exit code ${status}"
exit "$status"
