#!/usr/bin/env bash
# Runs a Windows program under Debian's wine64 (CMAKE_CROSSCOMPILING_EMULATOR of the Windows
# build, tools/build-windows.sh): Wine's own messages off, its prefix in the build tree.
set -euo pipefail
export WINEDEBUG=${WINEDEBUG:--all}
export WINEPREFIX=${WINEPREFIX:-${TP3_WINEPREFIX:-$HOME/.wine}}
exec /usr/lib/wine/wine64 "$@"
