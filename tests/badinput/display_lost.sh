#!/usr/bin/env bash
# The display disappears under a running tp3: starts an X server of its own (Xvfb picks a free
# display itself, -displayfd, so no lock is needed), runs tp3 on it until it has drawn a few
# frames, kills the X server (SIGKILL, as a crashed or disconnected display), then checks that tp3
# ends by itself (no hang), on an exit code rather than a signal (no crash), non-zero.
# usage: display_lost.sh TP3 [tp3 options...]; prints tp3's output, then "tp3 exit code: N".
set -u
tmp=$(mktemp -d)
xpid=""
pid=""
cleanup() {
  [ -n "$pid" ] && kill -9 "$pid" 2>/dev/null
  [ -n "$xpid" ] && kill -9 "$xpid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT

Xvfb -displayfd 3 -nolisten tcp -screen 0 1280x1024x24 3>"$tmp/display" 2>"$tmp/xvfb.log" &
xpid=$!
for _ in $(seq 100); do
  [ -s "$tmp/display" ] && break
  sleep 0.1
done
display=$(head -1 "$tmp/display" 2>/dev/null)
if [ -z "$display" ]; then
  cat "$tmp/xvfb.log"; echo "display_lost.sh: Xvfb did not start"; exit 1
fi

# Xlib ends the process from inside its I/O error handler (exit(1)), with every window and Vulkan
# object still alive by design: in the sanitizer build, a leak check at that exit would only list
# them. Memory errors are still checked.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" DISPLAY=":$display" "$@" >"$tmp/out" 2>&1 &
pid=$!
# tp3 prints "device: ..." once the window and the renderer exist; then let it draw a while.
for _ in $(seq 600); do
  grep -q "^device: " "$tmp/out" && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
if ! grep -q "^device: " "$tmp/out"; then
  cat "$tmp/out"; echo "display_lost.sh: tp3 did not start drawing"; exit 1
fi
sleep 2
kill -9 "$xpid"
wait "$xpid" 2>/dev/null
xpid=""

ended=no
for _ in $(seq 300); do  # 30 s
  if ! kill -0 "$pid" 2>/dev/null; then ended=yes; break; fi
  sleep 0.1
done
if [ "$ended" = no ]; then
  cat "$tmp/out"; echo "display_lost.sh: tp3 still runs 30 s after the display went away (hang)"
  exit 1
fi
wait "$pid"
rc=$?
pid=""
cat "$tmp/out"
echo "tp3 exit code: $rc"
if [ "$rc" -eq 0 ] || [ "$rc" -ge 128 ]; then
  echo "display_lost.sh: expected a non-zero exit code below 128 (not a signal)"
  exit 1
fi
exit 0
