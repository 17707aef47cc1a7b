#!/usr/bin/env bash
# The main job, on a fresh Debian 12 machine as root: install what pkmfem needs, build it,
# and run the most complete thing it can do on the shipped default case (cases/default.toml):
# the pose, the workspace, the FE leg (beam, solid, and solid with its links as superelements)
# against the virtual-work model at the configuration-I home with reports and VTK, the
# joint-stiffness extraction (bonded, and with frictionless contact) and the comparisons with
# the extracted Ksp and Krp, and a batch over Fig. 8's sub-workspace (analytic, beam and
# reduced solid legs) with its report; the sensitivity of the stiffness to every physical input at
# the home (with the bands of the uncertain joint stiffnesses; with the joints as bonded joint solids, to
# the joint solids' own materials and dimensions, and the Monte Carlo of their moduli' spread; with the joints as
# their contact tangents, to the same inputs on the contact's frozen active set) and over a 9 x 17 grid of Eq. 44.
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
echo "== pkmfem compare cases/default.toml --fe solid_reduced  (the same tet10 links condensed once into superelements,"
echo "   kept in $out/superelements: the solid leg's stiffness with ~100 DOFs per pose; the chain's solid step)"
./build/apps/pkmfem compare cases/default.toml --fe solid_reduced --superelement-cache "$out/superelements" \
  --out "$out/solid_reduced" | tee "$out/compare_solid_reduced.txt"

echo "== pkmfem joints cases/joints_default.toml  (Ksp, Krp from the solid S and R joints, 3 mesh levels)"
mkdir -p "$out/joints"
./build/apps/pkmfem joints cases/joints_default.toml --out "$out/joints/joint_stiffness.toml" --vtk "$out/joints" |
  tee "$out/joints.txt"
echo "== pkmfem joints cases/joints_contact.toml --levels 1  (the same joints with frictionless contact at the default"
echo "   mesh: load-deflection curves, secant and tangent, beside the bonded value with the same supports)"
mkdir -p "$out/joints_contact"
./build/apps/pkmfem joints cases/joints_contact.toml --levels 1 --out "$out/joints_contact/joint_stiffness.toml" \
  --vtk "$out/joints_contact" | tee "$out/joints_contact.txt"

# The default case with extracted joint stiffnesses instead of Table 2's Ksp and Krp: a copy of
# cases/default.toml beside the stiffness file (DIR), compared into OUT.
compare_with_joints() {  # DIR OUT LABEL
  local case_copy="$1/default_with_these_joints.toml"
  sed -e '/^s_joint_stiffness_n_per_m/d' -e '/^r_joint_stiffness_n_per_m/d' \
      -e 's|^\[physical\].*|&\njoint_stiffness_file = "joint_stiffness.toml"  # written by pkmfem joints|' \
      cases/default.toml > "$case_copy"
  echo "== pkmfem compare $case_copy --out $2  (FE vs the paper's model, both with the $3 Ksp, Krp)"
  ./build/apps/pkmfem compare "$case_copy" --out "$2" | tee "$2.txt"
}
compare_with_joints "$out/joints" "$out/extracted_joints" "bonded-extracted"
compare_with_joints "$out/joints_contact" "$out/extracted_joints_contact" "contact-extracted"
echo "== pkmfem compare cases/default.toml with the joints as their bonded solids (joint superelements: the chain's"
echo "   joint-solid springs, bonded joint solids and consistent_joint_solids steps)"
./build/apps/pkmfem compare cases/default.toml --set 'fe.joint_springs="bonded_solids"' \
  --superelement-cache "$out/superelements" --out "$out/joint_solids" | tee "$out/compare_joint_solids.txt"
echo "== pkmfem compare cases/default.toml with the joints as their contact tangents (250 N, the link in compression:"
echo "   the chain's contact step, measured from the bonded joint solids)"
./build/apps/pkmfem compare cases/default.toml --set 'fe.joint_springs="contact_tangent_solids"' \
  --superelement-cache "$out/superelements" --out "$out/contact_joint_solids" | tee "$out/compare_contact_joint_solids.txt"

echo "== pkmfem batch: a 9 x 17 grid over the sub-workspace of Eq. 44 (Fig. 8), then pkmfem report"
echo "   (the reduced solid leg drawn as the full solid at poses 0, 76 (the grid centre) and 152)"
study="$out/study/fig8_9x17.toml"
mkdir -p "$out/study"
sed -e 's/^grid = \[37, 73\]/grid = [9, 17]/' -e 's/^vtk = false/vtk = true/' \
  -e 's/^solid_reduced_vtk_stride = 0/solid_reduced_vtk_stride = 76/' cases/config1_subworkspace.toml > "$study"
./build/apps/pkmfem batch "$study" --out "$out/study/store" --jobs "$(nproc)" --superelement-cache "$out/superelements"
./build/apps/pkmfem convergence cases/default.toml --out "$out/study/store/convergence" > "$out/study/convergence.txt"
./build/apps/pkmfem report "$out/study/store" --joints "$out/joints/joint_stiffness.toml"

echo "== pkmfem sensitivity cases/default.toml  (dK/dp and elasticities for every input, paper, consistent and FE beam"
echo "   models, and the reduced solid leg's physical inputs; the bands of K with Ksp, Krp between pkmfem's contact and"
echo "   bonded extractions)"
./build/apps/pkmfem sensitivity cases/default.toml --models paper consistent fe_beam fe_solid_reduced \
  --superelement-cache "$out/superelements" --out "$out/sensitivity" | tee "$out/sensitivity.txt"
echo "== pkmfem sensitivity cases/default.toml with the joints as bonded joint solids  (the same, and the joint solids'"
echo "   own inputs: their parts' E and nu and their dimensions; the bands of a 2 % spread of the R eye's and the S"
echo "   stud's E, first order and 10 Monte Carlo samples, each with its joints condensed anew)"
./build/apps/pkmfem sensitivity cases/default.toml --models fe_beam fe_solid_reduced \
  --set 'fe.joint_springs="bonded_solids"' --superelement-cache "$out/superelements" \
  --set 'sensitivity.uncertain."R E_eye"={normal=[2.03e11, 0.04e11]}' \
  --set 'sensitivity.uncertain."S E_stud"={normal=[2.03e11, 0.04e11]}' --set sensitivity.solid_monte_carlo_samples=10 \
  --out "$out/sensitivity_joint_solids" | tee "$out/sensitivity_joint_solids.txt"
echo "== pkmfem sensitivity cases/default.toml with the joints as their contact tangents  (the FE beam leg's"
echo "   derivatives with respect to the joint solids' 24 inputs on the contact's frozen active set: the parts' E and"
echo "   nu, and the dimensions by a shape derivative with the pairing and the penalty held)"
./build/apps/pkmfem sensitivity cases/default.toml --models fe_beam --set 'fe.joint_springs="contact_tangent_solids"' \
  --superelement-cache "$out/superelements" --out "$out/sensitivity_contact_joint_solids" |
  tee "$out/sensitivity_contact_joint_solids.txt"
echo "== pkmfem batch: the sensitivity over a 9 x 17 grid of Eq. 44 (the analytic models and the FE beam and reduced"
echo "   solid legs with 1000 Monte Carlo samples per pose of the uncertain Ksp, Krp; the beam leg with bonded joint"
echo "   solids, which Ksp, Krp do not enter, with its joint solids' own inputs), then pkmfem report (maps, bands)"
mkdir -p "$out/sensitivity_map"
sed -e 's/^grid = \[37, 73\]/grid = [9, 17]/' cases/config1_sensitivity.toml > "$out/sensitivity_map/fig8_9x17.toml"
./build/apps/pkmfem batch "$out/sensitivity_map/fig8_9x17.toml" --out "$out/sensitivity_map/store" --jobs "$(nproc)" \
  --set 'study.models=["analytic_paper", "analytic_consistent", "fe_beam", "fe_solid_reduced", "fe_beam_joint_solids"]' \
  --set study.monte_carlo_samples=1000 --superelement-cache "$out/superelements"
./build/apps/pkmfem report "$out/sensitivity_map/store"

echo "main job done: results in $out/ (open $out/leg_load_cases.pvd in ParaView, read $out/comparison.html,"
echo "  $out/joints/joint_stiffness.md, $out/joints_contact/joint_stiffness.md, $out/study/store/report/report.html,"
echo "  $out/sensitivity/sensitivity.html, $out/sensitivity_joint_solids/sensitivity.html,"
echo "  $out/sensitivity_contact_joint_solids/sensitivity.html and"
echo "  $out/sensitivity_map/store/report/report.html)"
