#!/usr/bin/env bash
# What a running tp3 window shows, read back from the X server (tp3_window_grab), once its
# console has printed a line matching WAIT_FOR and a second more has passed (the scene does not
# animate, so every later frame is the same picture); then ESC ends tp3.
# usage: shown.sh GRAB OUT.png WAIT_FOR TP3 [tp3 options...]; prints tp3's console, then the
# grab's line, and exits with tp3's exit code (1 if the line never came or the grab failed).
set -u
grab=$1 png=$2 wait_for=$3
shift 3
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$@" >"$out" 2>&1 &
pid=$!
win=$(timeout 20 xdotool search --sync --name '^tp3' | head -1)
stop() { kill "$pid" 2>/dev/null; wait "$pid"; cat "$out"; echo "shown.sh: $1"; exit 1; }
[ -n "$win" ] || stop "no tp3 window"
for _ in $(seq 300); do
  grep -Eq -- "$wait_for" "$out" && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
grep -Eq -- "$wait_for" "$out" || stop "no line matching '$wait_for'"
sleep 1
grabbed=$("$grab" "$win" "$png" 2>&1) || stop "the grab failed: $grabbed"
xdotool windowfocus --sync "$win"
xdotool key Escape
timeout 20 tail --pid="$pid" -f /dev/null
wait "$pid"
rc=$?
cat "$out"
echo "$grabbed"
exit $rc
