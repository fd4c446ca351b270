#!/usr/bin/env bash
# The main job: install, build, render the default frame of the course with tp3-dump.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
./build/tp3-dump --out build/tp3-default.png --state-out build/tp3-default.json "$@"
echo "the frame is in $(pwd)/build/tp3-default.png, its state in $(pwd)/build/tp3-default.json"
