# Hosted CI: .ci/run and nothing of its own, so that what runs here is what runs on any fresh
# Debian 12 machine (the packages come from tools/install-deps.sh and tools/build-windows.sh,
# inside .ci/run). Its two parts run as two jobs side by side. Nothing is cached: a cache could
# hide a missing install step. tests/ci/check_workflow.py (ctest ci_workflow) holds this file to
# that.
name: ci

on:
  push:
  pull_request:

jobs:
  ci:
    runs-on: ubuntu-latest
    container: debian:12
    # The Linux part takes about 41 minutes on 2 cores (docs/testing.md); the margin is for slower runners.
    timeout-minutes: 120
    steps:
      - name: Check out
        uses: actions/checkout@v4
      - name: .ci/run linux (install, build, the suite, then the suite under the sanitizers)
        run: bash .ci/run linux
      # The images of failed image comparisons (tests/artifacts.h), both suites'.
      - name: Upload build/test-artifacts
        if: failure()
        uses: actions/upload-artifact@v4
        with:
          name: test-artifacts
          path: build/test-artifacts
          if-no-files-found: ignore
  windows:
    runs-on: ubuntu-latest
    container: debian:12
    # The Windows part takes about 14 minutes on 2 cores (docs/testing.md), more where mingw-w64 and Wine are not yet installed.
    timeout-minutes: 90
    steps:
      - name: Check out
        uses: actions/checkout@v4
      - name: .ci/run windows (mingw-w64 cross-build, its tests under wine64 on lavapipe)
        run: bash .ci/run windows
      - name: Upload build-windows/build/test-artifacts
        if: failure()
        uses: actions/upload-artifact@v4
        with:
          name: test-artifacts-windows
          path: build-windows/build/test-artifacts
          if-no-files-found: ignore
