#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer, with the validation
# layer's synchronization validation on (TP3_SYNC_VALIDATION=1): configures and builds build-asan/
# (CMakePresets.json, preset asan: TP3_SANITIZE=ON), then runs ctest there. Every test gets the
# options and suppressions of tests/sanitizers/ (cmake/sanitizers.cmake); the canaries (label
# sanitize) check that the sanitizers are really watching. Extra arguments go to ctest, e.g.
#   bash tools/run-sanitizers.sh -L unit
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake --preset asan
cmake --build --preset asan
export TP3_SYNC_VALIDATION=1
start=$(date +%s)
status=0
ctest --test-dir build-asan --output-on-failure -j2 --timeout 1500 "$@" || status=$?
echo "sanitizer suite: $(( $(date +%s) - start )) s, ctest exit code ${status}"
exit "$status"
