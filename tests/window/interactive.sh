#!/usr/bin/env bash
# Drives a real tp3 window with X events (xdotool), under the X server xvfb-run started:
# keys through both GLFW callbacks, the three drags, the wheel, key v, the title, then ESC.
# Prints tp3's console, then the title it showed, and exits with tp3's exit code.
# usage: interactive.sh TP3 [tp3 options...]
set -u
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$@" >"$out" 2>&1 &
pid=$!
win=$(timeout 20 xdotool search --sync --name '^tp3' | head -1)
if [ -z "$win" ]; then
  kill "$pid" 2>/dev/null; wait "$pid"; cat "$out"; echo "interactive.sh: no tp3 window"; exit 1
fi
xdotool windowfocus --sync "$win"
sleep 0.5  # the first frames
# Keys: char callback (i, I lower-cased, + / [ !), key callback (arrows, F5: unknown).
xdotool key --delay 30 i shift+i plus slash bracketleft Left Up exclam F5
# Drags: press, move, release, each a separate X event (dx,dy in window coordinates).
xdotool mousemove --window "$win" 100 100 mousedown 1 mousemove --window "$win" 130 90 mouseup 1
xdotool mousedown 3 mousemove_relative -- 10 5 mouseup 3
xdotool mousedown 2 mousemove_relative -- -10 5 mouseup 2
xdotool click 4  # wheel up
xdotool key v
# The reload recompiles every shader (seconds under the sanitizers on a loaded machine): wait
# for its line, then let the title catch up (it changes at most four times a second).
for _ in $(seq 600); do
  grep -q "shaders reloaded\|shader reload failed" "$out" && break
  sleep 0.1
done
sleep 1
title=$(xdotool getwindowname "$win")
xdotool key Escape
timeout 20 tail --pid="$pid" -f /dev/null
wait "$pid"
rc=$?
cat "$out"
echo "title: $title"
exit $rc
