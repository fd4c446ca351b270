#!/usr/bin/env bash
# usage: key_run.sh LOG TP3 [options]  (run under xvfb-run). Starts tp3 --frame-log LOG, waits for
# its first frames, sends the 18 keys 0.7 s apart, then q.
set -u
log=$1; shift
out=$log.out
"$@" --frame-log "$log" >"$out" 2>&1 &
pid=$!
win=$(timeout 60 xdotool search --sync --name '^tp3' | head -1)
xdotool windowfocus --sync "$win"
# wait until frames are presented
for _ in $(seq 300); do [ "$(wc -l < "$log" 2>/dev/null || echo 0)" -gt 30 ] && break; sleep 0.1; done
sleep 1.5
for k in i i i r s t o o n n t g g c p p i i; do xdotool key $k; sleep 0.7; done
sleep 0.7
xdotool key q
timeout 30 tail --pid="$pid" -f /dev/null
wait $pid
