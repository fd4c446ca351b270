#!/usr/bin/env bash
# usage: [LOADS=N] busy_exit.sh OUT TP3 [options]  (run under xvfb-run). Review F2: with both
# cores loaded by another process (LOADS busy loops at normal priority, default 2), idle-priority work gets no core; does
# key v's swap or q's exit wait for it? Starts tp3, lets it anticipate (2 keys, 3 s), loads the
# cores, presses v and times until tp3 says the shaders were swapped in, then presses q and
# times until the process has ended. Prints both times and tp3's exit lines.
set -u
out=$1; shift
"$@" >"$out" 2>&1 &
pid=$!
win=$(timeout 60 xdotool search --sync --name '^tp3' | head -1)
xdotool windowfocus --sync "$win"
sleep 3
for k in i r; do xdotool key $k; sleep 1.5; done
load() { while :; do :; done; }
pids=()
for _ in $(seq "${LOADS:-2}"); do load & pids+=($!); done
sleep 2
ms() { date +%s%3N; }
before=$(grep -c "shaders reloaded" "$out")
t0=$(ms)
xdotool key v
while [ "$(grep -c "shaders reloaded" "$out")" -le "$before" ] && [ $(( $(ms) - t0 )) -lt 120000 ]; do
  grep -q "reload failed" "$out" && break
  sleep 0.01
done
t1=$(ms)
echo "v: swapped in after $(( t1 - t0 )) ms (${LOADS:-2} busy loops)"
sleep 1
t0=$(ms)
xdotool key q
while xdotool search --onlyvisible --name '^tp3' >/dev/null 2>&1 && [ $(( $(ms) - t0 )) -lt 120000 ]; do sleep 0.01; done
tw=$(ms)
timeout 120 tail --pid="$pid" -f /dev/null
t1=$(ms)
echo "q: the window off the screen after $(( tw - t0 )) ms"
wait $pid
rc=$?
echo "q: exited after $(( t1 - t0 )) ms (${LOADS:-2} busy loops), exit $rc"
kill "${pids[@]}"
grep -E '^(hybrid|exit):' "$out"
