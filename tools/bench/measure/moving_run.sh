#!/usr/bin/env bash
# usage: moving_run.sh LOG TP3 [options]  (run under xvfb-run). The review's F3 case: tp3 starts
# on the animated teapot (--keys "m m m SPACE": a moving heavy state, paced at 60 Hz), gets 21
# keys 0.8 s apart by xdotool, then q. Prints the resident memory (now and at its peak) read
# just before q, and tp3's own exit lines (hybrid: what was built, first drawn, dropped, and
# how many of the frames' passes über drew).
set -u
log=$1; shift
out=$log.out
"$@" --keys "m m m SPACE" --frame-log "$log" >"$out" 2>&1 &
pid=$!
win=$(timeout 60 xdotool search --sync --name '^tp3' | head -1)
xdotool windowfocus --sync "$win"
for _ in $(seq 300); do [ "$(wc -l < "$log" 2>/dev/null || echo 0)" -gt 30 ] && break; sleep 0.1; done
sleep 1.5
for k in i i i r s t o o n n t g g c p p i i r s t; do xdotool key $k; sleep 0.8; done
grep -E '^(VmRSS|VmHWM)' /proc/$pid/status | tr -s ' \t' ' '
xdotool key q
timeout 60 tail --pid="$pid" -f /dev/null
wait $pid
echo "exit $?"
grep -E '^(hybrid|exit):' "$out"
