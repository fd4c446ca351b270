#!/usr/bin/env bash
# The main job: install, build the two programs the picture needs (tp3 and tp3-dump, not the
# tests and fuzzers), render the course's default frame with tp3-dump, then show it in the
# window (tp3) when there is a display. Without one, the frame is the PNG and the script ends.
# Arguments go to tp3-dump (e.g. --keys "i r"); the window starts from the state it wrote.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh tp3 tp3-dump
./build/tp3-dump --out build/tp3-default.png --state-out build/tp3-default.json "$@"
echo "the frame is in $(pwd)/build/tp3-default.png, its state in $(pwd)/build/tp3-default.json"
if [ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  echo "no display (DISPLAY is not set): no window opened; see the PNG above"
  exit 0
fi
echo "opening the window (q or ESC closes it; --help lists the keys)"
if ! ./build/tp3 --state build/tp3-default.json; then
  echo "the window could not open on this display; the frame is in build/tp3-default.png"
fi
