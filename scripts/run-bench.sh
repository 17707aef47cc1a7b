#!/usr/bin/env bash
# The benchmarks that the performance figures of docs/ come from (Release build).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
for b in build/bench/*/*_bench; do
  echo "== $b"
  "$b"
done
echo "== the joint solids in the leg over the map of Eq. 44"
bash bench/leg/joint_solids_bench.sh build/apps/pkmfem
echo "== start-up of the light commands"
bash bench/startup/startup_bench.sh build/apps/pkmfem
