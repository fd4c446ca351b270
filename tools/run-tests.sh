#!/usr/bin/env bash
# Install, build, and run the whole test suite on lavapipe with the validation layer on.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
ctest --test-dir build --output-on-failure -j2 "$@"
