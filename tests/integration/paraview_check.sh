#!/usr/bin/env bash
# ParaView itself (Debian's 5.11, pvpython from scripts/fetch-paraview-python.sh) opens the
# VTK files pkmfem writes and Warp By Vector deforms them by exactly scale x displacement:
# the beam and solid leg of `pkmfem compare` (six load cases in one .pvd) and the poses of a
# `pkmfem batch` sweep; postproc/paraview/open_results.py opens the compare and batch folders
# and saves its view as a screenshot and a ParaView state, which postproc/paraview/check_state.py
# loads back in a fresh pvpython and renders again (it must match the screenshot). Checks in
# postproc/paraview/check_vtk.py and check_state.py; any failure exits non-zero. The
# screenshots stay in WORK_DIR: open_results*.png (the views), *_reloaded.png (from the state).
#   paraview_check.sh PKMFEM SOURCE_DIR PVPYTHON WORK_DIR
set -euo pipefail
pkmfem=$1 src=$2 pvpython=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
check="$src/postproc/paraview/check_vtk.py"
open_results="$src/postproc/paraview/open_results.py"

echo "== beam leg, config I home (pkmfem compare)"
"$pkmfem" compare "$src/cases/default.toml" --out "$work/beam" >"$work/beam.log"
"$pvpython" "$check" "$work/beam/leg_load_cases.pvd" --field displacement_m --field rotation_rad \
  --cell-field part_id --cell-field axial_force_N --cell-field bending_moment_N_m --screenshot "$work/beam.png"
"$pvpython" "$open_results" "$work/beam" --load-case My --screenshot "$work/open_results_compare.png"

echo "== solid leg (tet10, 6 mm), distributing face coupling"
"$pkmfem" compare "$src/cases/config1_home.toml" --fe solid --set fe.element_size_mm=6 \
  --set 'fe.face_coupling="distributing"' --out "$work/solid" >"$work/solid.log"
"$pvpython" "$check" "$work/solid/leg_load_cases.pvd" --field displacement_m --field stress_Pa --field von_mises_Pa \
  --cell-field part_id --screenshot "$work/solid.png"

echo "== batch sweep, 3 x 5 poses, one .pvd over the poses"
sed -e 's/^grid = \[37, 73\]/grid = [3, 5]/' -e 's/^vtk = false/vtk = true/' \
  -e 's/^models = .*/models = ["analytic_consistent", "fe_beam"]/' \
  "$src/cases/config1_subworkspace.toml" >"$work/study.toml"
grep -q '^grid = \[3, 5\]' "$work/study.toml" && grep -q '^vtk = true' "$work/study.toml"
"$pkmfem" batch "$work/study.toml" --out "$work/batch" >"$work/batch.log" 2>&1
"$pvpython" "$check" "$work/batch/vtk/fig8.pvd" --field displacement_m_Fz --field displacement_m_Mx \
  --cell-field part_id --screenshot "$work/batch_check.png"
"$pvpython" "$open_results" "$work/batch" --load-case Mx --screenshot "$work/open_results.png"
test -s "$work/open_results.png" || { echo "open_results.py wrote no screenshot" >&2; exit 1; }

echo "== batch with the solid leg (2 x 2 poses, tet10 6 mm): <set>.solid.pvd with von Mises"
sed -e 's/^grid = \[37, 73\]/grid = [2, 2]/' -e 's/^vtk = false/vtk = true/' \
  -e 's/^models = .*/models = ["analytic_consistent", "fe_solid"]/' \
  "$src/cases/config1_subworkspace.toml" >"$work/solid_study.toml"
"$pkmfem" batch "$work/solid_study.toml" --set fe.element_size_mm=6 --out "$work/solid_batch" \
  >"$work/solid_batch.log" 2>&1
"$pvpython" "$check" "$work/solid_batch/vtk/fig8.solid.pvd" --field displacement_m_Fz --field von_mises_Pa_Fz \
  --field stress_Pa_Fz --cell-field part_id --screenshot "$work/solid_batch_check.png"
"$pvpython" "$open_results" "$work/solid_batch" --set fig8 --pose 2 --color von_mises \
  --screenshot "$work/open_results_solid.png" --state "$work/open_results_solid.pvsm" | tee "$work/open_results_solid.log"
grep -q "fig8.solid.pvd: warp displacement_m_Fz .* coloured by von_mises_Pa_Fz" "$work/open_results_solid.log"
test -s "$work/open_results_solid.png" || { echo "open_results.py wrote no screenshot" >&2; exit 1; }

echo "== batch with the reduced solid leg (2 x 2 poses, tet10 6 mm): <set>.solid_reduced.pvd, drawn as the full solid"
sed -e 's/^grid = \[37, 73\]/grid = [2, 2]/' -e 's/^vtk = false/vtk = true/' \
  -e 's/^solid_reduced_vtk_stride = .*/solid_reduced_vtk_stride = 1/' \
  -e 's/^models = .*/models = ["analytic_consistent", "fe_beam", "fe_solid_reduced"]/' \
  "$src/cases/config1_subworkspace.toml" >"$work/reduced_study.toml"
grep -q '^solid_reduced_vtk_stride = 1' "$work/reduced_study.toml"
"$pkmfem" batch "$work/reduced_study.toml" --set fe.element_size_mm=6 --superelement-cache "$work/superelements" \
  --out "$work/reduced_batch" >"$work/reduced_batch.log" 2>&1
"$pvpython" "$open_results" "$work/reduced_batch" --leg solid_reduced --pose 1 --color von_mises \
  --screenshot "$work/open_results_reduced.png" | tee "$work/open_results_reduced.log"
grep -q "showing the solid_reduced legs; also beam" "$work/open_results_reduced.log"
grep -q "fig8.solid_reduced.pvd: warp displacement_m_Fz .* coloured by von_mises_Pa_Fz" "$work/open_results_reduced.log"
test -s "$work/open_results_reduced.png" || { echo "open_results.py wrote no screenshot" >&2; exit 1; }
if "$pvpython" "$open_results" "$work/reduced_batch" --leg solid >"$work/open_results_missing.log" 2>&1; then
  echo "open_results.py accepted --leg solid for a folder without solid legs" >&2; exit 1
fi
grep -q "has no solid legs (it has beam, solid_reduced)" "$work/open_results_missing.log"

echo "== open_results.py's states (saved beside its screenshots) load back and show the same views"
"$pvpython" "$src/postproc/paraview/check_state.py" "$work/open_results_compare.pvsm" "$work/open_results.pvsm" \
  "$work/open_results_solid.pvsm"
echo "paraview_check: all ParaView checks passed ($work)"
