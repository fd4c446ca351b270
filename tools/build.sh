#!/usr/bin/env bash
# Configures and builds into build/ (Ninja, RelWithDebInfo): everything, or only the targets
# named (e.g. tools/build.sh tp3 tp3-dump, and what they depend on).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build ${1:+--target "$@"}
