#!/usr/bin/env bash
# The tests, on a fresh Debian 12 machine as root: install, build with warnings as errors,
# run every test (ctest: clang-format and layering checks, ParaView's own reading of the VTK output included); then build again with AddressSanitizer + UndefinedBehaviorSanitizer
# and run the fast tests there. .ci/run calls exactly this script.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/fetch-paraview-python.sh   # ParaView 5.11 + its pvpython beside the build (test paraview_opens_vtk)
jobs=$(nproc)

echo "== Release build, warnings as errors"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPKM_WERROR=ON
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== ASan + UBSan build, fast tests"
# File by file (no unity batches): a source that uses a header it does not include fails here.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPKM_SANITIZE=ON -DPKM_WERROR=ON \
      -DPKM_BUILD_BENCH=OFF -DPKM_FAST_TESTS_ONLY=ON -DPKM_UNITY_BUILD=OFF
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan -L fast --output-on-failure -j"$jobs"
