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
exec /usr/lib/wine/wine64 "$@"
