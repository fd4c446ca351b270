# Hosted CI: .ci/run and nothing of its own, so that what runs here is what runs on any fresh
# Debian 12 machine (the packages come from tools/install-deps.sh, inside .ci/run). Nothing is
# cached: a cache could hide a missing install step. tests/ci/check_workflow.py (ctest
# ci_workflow) holds this file to that.
name: ci

on:
  push:
  pull_request:

jobs:
  ci:
    runs-on: ubuntu-latest
    container: debian:12
    # .ci/run takes about 22 minutes on 2 cores (README); the margin is for slower runners.
    timeout-minutes: 120
    steps:
      - name: Check out
        uses: actions/checkout@v4
      - name: .ci/run (install, build, the suite, then the suite under the sanitizers)
        run: bash .ci/run
      # The images of failed image comparisons (tests/artifacts.h), both suites'.
      - name: Upload build/test-artifacts
        if: failure()
        uses: actions/upload-artifact@v4
        with:
          name: test-artifacts
          path: build/test-artifacts
          if-no-files-found: ignore
