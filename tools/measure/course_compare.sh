#!/usr/bin/env bash
# usage: course_compare.sh COURSE_BIN TP3 [course_compare.py options: --sizes --repeat --frames
#        --states --raw --shots]
# Side-by-side frame times of the course's OpenGL TP3 program (COURSE_BIN, built as
# tools/measure/README.txt says) and our tp3, in one Xvfb (1920x1280x24) of its own; prints
# Markdown tables (steady frame per state and size, first frame). Needs gcc, libsdl2-dev,
# xvfb-run, python3.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 2 ] || { sed -n 2,6p "$0"; exit 2; }
course=$(readlink -f "$1"); tp3=$(readlink -f "$2"); shift 2
work=$(mktemp -d /tmp/course_compare.XXXXXX)
trap 'rm -rf "$work"' EXIT
gcc -O2 -shared -fPIC $(pkg-config --cflags sdl2) -o "$work/course_shim.so" \
    "$here/course_shim.c" -ldl
xvfb-run -a -s "-screen 0 1920x1280x24" \
    python3 "$here/course_compare.py" --shim "$work/course_shim.so" "$course" "$tp3" "$@"
