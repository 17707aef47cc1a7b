#!/usr/bin/env bash
# The main job, on a fresh Debian 12 machine as root: install what pkmfem needs, build it,
# and run the most complete thing it can do on the shipped default case (cases/default.toml).
# Results go to out/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build --target pkmfem -j"$(nproc)"

out=out/default
mkdir -p "$out"
echo "== pkmfem pose cases/default.toml"
./build/apps/pkmfem pose cases/default.toml | tee "$out/pose.txt"
./build/apps/pkmfem pose cases/default.toml --json > "$out/pose.json"
echo "== pkmfem workspace cases/default.toml --out $out"
./build/apps/pkmfem workspace cases/default.toml --out "$out" | tee "$out/workspace.txt"
echo "== pkmfem compare cases/default.toml --out $out  (FE beam model vs the paper's virtual-work model)"
./build/apps/pkmfem compare cases/default.toml --out "$out" | tee "$out/compare.txt"
echo "== pkmfem compare cases/default.toml --model consistent --theory euler_bernoulli  (same mechanics: must agree)"
./build/apps/pkmfem compare cases/default.toml --model consistent --theory euler_bernoulli --no-chain \
  --out "$out/consistent" | tee "$out/compare_consistent.txt"
echo "main job done: results in $out/ (open $out/leg_load_cases.pvd in ParaView, read $out/comparison.html)"
