#!/usr/bin/env bash
# Minimises a running tp3 and restores it (tp3_wm_state plays the window manager Xvfb lacks),
# under the X server xvfb-run started. tp3 must print "minimised after N frames" and "restored
# after M frames" with N = M (nothing drawn while minimised, here for a second and a half at a
# pace that would draw 15 frames), then finish its frames and its screenshot.
# usage: minimise.sh WM_STATE TP3 [tp3 options...]; prints tp3's output; exits non-zero on failure.
set -u
wm=$1
shift
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$@" >"$out" 2>&1 &
pid=$!
win=$(timeout 20 xdotool search --sync --name '^tp3' | head -1)
if [ -z "$win" ]; then
  kill "$pid" 2>/dev/null; wait "$pid"; cat "$out"; echo "minimise.sh: no tp3 window"; exit 1
fi
for _ in $(seq 200); do  # until it draws
  grep -q "^device: " "$out" && break
  sleep 0.1
done
sleep 0.5
"$wm" "$win" iconic || { kill "$pid"; wait "$pid"; cat "$out"; exit 1; }
for _ in $(seq 100); do
  grep -q "^minimised after" "$out" && break
  sleep 0.1
done
sleep 1.5
"$wm" "$win" normal || { kill "$pid"; wait "$pid"; cat "$out"; exit 1; }
timeout 60 tail --pid="$pid" -f /dev/null
wait "$pid"
rc=$?
cat "$out"
[ "$rc" -eq 0 ] || { echo "minimise.sh: tp3 exit code $rc"; exit 1; }
down=$(sed -n 's/^minimised after \([0-9]*\) frames.*/\1/p' "$out")
up=$(sed -n 's/^restored after \([0-9]*\) frames.*/\1/p' "$out")
if [ -z "$down" ] || [ -z "$up" ]; then
  echo "minimise.sh: tp3 did not report the minimise and the restore"; exit 1
fi
if [ "$down" != "$up" ]; then
  echo "minimise.sh: $((up - down)) frames were drawn while minimised"; exit 1
fi
echo "minimise.sh: no frame drawn while minimised (after frame $down)"
