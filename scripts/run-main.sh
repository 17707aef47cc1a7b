#!/usr/bin/env bash
# The main job, on a fresh Debian 12 machine as root: install what pkmfem needs, build it,
# and run the most complete thing it can do on the shipped default case (cases/default.toml):
# the pose, the workspace, the FE leg (beam and solid) against the virtual-work model at the
# configuration-I home with reports and VTK, the joint-stiffness extraction and the comparison
# with the extracted Ksp and Krp, and a batch over Fig. 8's sub-workspace with its report.
# Results go to out/default/ (a few minutes after the build).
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
echo "== pkmfem compare cases/default.toml --fe solid --out $out/solid  (the links as tet10 tubes, ~300k DOFs)"
./build/apps/pkmfem compare cases/default.toml --fe solid --no-chain --out "$out/solid" | tee "$out/compare_solid.txt"

echo "== pkmfem joints cases/joints_default.toml  (Ksp, Krp from the solid S and R joints, 3 mesh levels)"
mkdir -p "$out/joints"
./build/apps/pkmfem joints cases/joints_default.toml --out "$out/joints/joint_stiffness.toml" --vtk "$out/joints" |
  tee "$out/joints.txt"
# The default case with the extracted joint stiffnesses instead of Table 2's Ksp and Krp.
extracted="$out/joints/default_extracted_joints.toml"
sed -e '/^s_joint_stiffness_n_per_m/d' -e '/^r_joint_stiffness_n_per_m/d' \
    -e 's|^\[physical\].*|&\njoint_stiffness_file = "joint_stiffness.toml"  # written by pkmfem joints|' \
    cases/default.toml > "$extracted"
echo "== pkmfem compare $extracted --out $out/extracted_joints  (FE vs the paper's model, both with the extracted Ksp, Krp)"
./build/apps/pkmfem compare "$extracted" --out "$out/extracted_joints" | tee "$out/compare_extracted_joints.txt"

echo "== pkmfem batch: a 9 x 17 grid over the sub-workspace of Eq. 44 (Fig. 8), then pkmfem report"
study="$out/study/fig8_9x17.toml"
mkdir -p "$out/study"
sed -e 's/^grid = \[37, 73\]/grid = [9, 17]/' -e 's/^vtk = false/vtk = true/' cases/config1_subworkspace.toml > "$study"
./build/apps/pkmfem batch "$study" --out "$out/study/store" --jobs "$(nproc)"
./build/apps/pkmfem convergence cases/default.toml --out "$out/study/store/convergence" > "$out/study/convergence.txt"
./build/apps/pkmfem report "$out/study/store" --joints "$out/joints/joint_stiffness.toml"

echo "main job done: results in $out/ (open $out/leg_load_cases.pvd in ParaView, read $out/comparison.html,"
echo "  $out/joints/joint_stiffness.md and $out/study/store/report/report.html)"
