#!/usr/bin/env bash
# The X server cannot attach tp3's shared memory, as on a remote display or when a sandbox gives
# the client an IPC namespace of its own: here the server gets one (unshare -i), so the System V
# segment tp3 makes does not exist for it. On that server, tp3 --present shm must exit 2 naming
# the attach failure, and tp3 (auto) must fall back to the swapchain saying why, and draw.
# usage: foreign_ipc.sh TP3 [tp3 options...]; prints tp3's output; exits 0 when both behave,
# 1 when not, 77 (skipped) when this machine cannot make an IPC namespace.
set -u
tmp=$(mktemp -d)
xpid=""
cleanup() {
  [ -n "$xpid" ] && kill "$xpid" 2>/dev/null && wait "$xpid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
if unshare -i true 2>/dev/null; then ns=(unshare -i)
elif unshare -r -i true 2>/dev/null; then ns=(unshare -r -i)
else echo "foreign_ipc.sh: cannot make an IPC namespace here: skipped"; exit 77
fi
"${ns[@]}" Xvfb -displayfd 3 -nolisten tcp -noreset -screen 0 1280x1024x24 3>"$tmp/display" 2>"$tmp/xvfb.log" &
xpid=$!
for _ in $(seq 100); do
  [ -s "$tmp/display" ] && break
  sleep 0.1
done
display=$(head -1 "$tmp/display" 2>/dev/null)
if [ -z "$display" ]; then
  cat "$tmp/xvfb.log"; echo "foreign_ipc.sh: Xvfb did not start"; exit 1
fi
why="the X server cannot attach our shared memory \(BadAccess\)"
fail=0
DISPLAY=":$display" "$@" --present shm --frames 2 >"$tmp/shm" 2>&1
rc=$?
cat "$tmp/shm"
if [ "$rc" -ne 2 ] || ! grep -Eq -- "--present shm: $why" "$tmp/shm" || ! grep -q "^usage: tp3" "$tmp/shm"; then
  echo "foreign_ipc.sh: --present shm: expected exit 2 naming the attach failure, got $rc"; fail=1
fi
DISPLAY=":$display" "$@" --frames 2 >"$tmp/auto" 2>&1
rc=$?
cat "$tmp/auto"
if [ "$rc" -ne 0 ] || ! grep -Eq "^present: swapchain.*; no shm: $why" "$tmp/auto"; then
  echo "foreign_ipc.sh: auto: expected the swapchain with the reason, exit 0; got $rc"; fail=1
fi
exit $fail
