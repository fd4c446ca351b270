#!/usr/bin/env bash
# usage: course_compare.sh COURSE_BIN TP3 [course_compare.py options: --sizes --repeat --frames
#        --states --raw --shots]
# Side-by-side frame times of the course's OpenGL TP3 program (COURSE_BIN, built as
# tools/bench/measure/README.txt says) and our tp3, in one Xvfb (1920x1280x24) of its own; prints
# Markdown tables (steady frame per state and size, first frame). Needs gcc, libsdl2-dev,
# xvfb-run, python3.
# tp3 is copied first, with its SPIR-V (BUILD/shaders) and textures (SOURCE/textures, SOURCE
# from BUILD/CMakeCache.txt), and run from the copy (TP3_SHADER_DIR, TP3_TEXTURE_DIR), so a
# rebuild during the measurement cannot mix two builds.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
[ $# -ge 2 ] || { sed -n 2,6p "$0"; exit 2; }
course=$(readlink -f "$1"); tp3=$(readlink -f "$2"); shift 2
work=$(mktemp -d /tmp/course_compare.XXXXXX)
trap 'rm -rf "$work"' EXIT
gcc -O2 -shared -fPIC $(pkg-config --cflags sdl2) -o "$work/course_shim.so" \
    "$here/course_shim.c" -ldl

build=$(dirname "$tp3")
src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null || true)
mkdir -p "$work/tp3"
cp "$tp3" "$work/tp3/tp3"
if [ -z "${TP3_SHADER_DIR:-}" ] && [ -d "$build/shaders" ]; then
    cp -r "$build/shaders" "$work/tp3/shaders"; export TP3_SHADER_DIR=$work/tp3/shaders
fi
if [ -z "${TP3_TEXTURE_DIR:-}" ] && [ -n "$src" ] && [ -d "$src/textures" ]; then
    cp -r "$src/textures" "$work/tp3/textures"; export TP3_TEXTURE_DIR=$work/tp3/textures
fi
rev=$( [ -n "$src" ] && git -C "$src" log -1 --format='%h %cd' --date=iso 2>/dev/null || echo '?')
echo "tp3: $tp3 (md5 $(md5sum < "$tp3" | cut -c1-12), built in $src whose HEAD is $rev; run from a copy)"
echo "course: $course (md5 $(md5sum < "$course" | cut -c1-12))"
echo
xvfb-run -a -s "-screen 0 1920x1280x24" \
    python3 "$here/course_compare.py" --shim "$work/course_shim.so" "$course" "$work/tp3/tp3" "$@"
