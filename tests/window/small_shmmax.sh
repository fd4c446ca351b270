#!/usr/bin/env bash
# The system's own shared-memory limit, not the test seam's: in an IPC namespace of its own
# whose kernel.shmmax is 4 MiB (as in many containers), an X server and tp3 open at 900x600
# (2.2 MB segments fit) and resized to 1800x1200 (8.6 MB: shmget says EINVAL). tp3 must say so
# in one line, go on through the X connection, and its screenshot must be tp3-dump's frame.
# usage: small_shmmax.sh TP3 DUMP PNG_COMPARE OUT_DIR; prints tp3's output; exits 0 when it
# behaves, 1 when not, 77 (skipped) when this machine cannot make such a namespace.
set -u
tp3=$1 dump=$2 compare=$3 dir=$4
limit=4194304
if [ "${TP3_SMALL_SHMMAX_INSIDE:-}" != 1 ]; then
  for ns in "unshare -i" "unshare -r -i"; do
    if $ns sh -c "echo $limit > /proc/sys/kernel/shmmax" 2>/dev/null; then
      TP3_SMALL_SHMMAX_INSIDE=1 exec $ns bash "$0" "$@"
    fi
  done
  echo "small_shmmax.sh: cannot make an IPC namespace with its own kernel.shmmax here: skipped"
  exit 77
fi
echo $limit > /proc/sys/kernel/shmmax || exit 1
echo "kernel.shmmax in this IPC namespace: $(cat /proc/sys/kernel/shmmax)"
rm -f "$dir/small_shmmax.png" "$dir/small_shmmax_dump.png"
out=$(xvfb-run -a -s "-screen 0 1920x1280x24 -noreset" "$tp3" --validate --resize-at 2:1800x1200 --frames 4 \
      --screenshot "$dir/small_shmmax.png" 2>&1)
rc=$?
echo "$out"
line="present: no shared-memory segments at 1800x1200 (shmget failed: Invalid argument): frames go through the X connection (PutImage) until a size that fits"
if [ "$rc" -ne 0 ] || ! grep -q "^present: shm" <<<"$out" || [ "$(grep -cF -- "$line" <<<"$out")" -ne 1 ]; then
  echo "small_shmmax.sh: expected exit 0, the shm path and the fallback line once; got exit $rc"; exit 1
fi
"$dump" --validate --size 1800x1200 --out "$dir/small_shmmax_dump.png" >/dev/null || exit 1
"$compare" "$dir/small_shmmax.png" "$dir/small_shmmax_dump.png"
