#!/usr/bin/env bash
# pkmfem vs CalculiX 2.20 on the same tet10 mesh of the 10/7 x 280 mm tube, in the same run.
# Usage: bench/fem/compare_ccx.sh [build_dir] [element_size_m] [ordering]
#        (defaults: build-fem, 0.8e-3 m -> ~700k DOFs, metis; ordering default|metis|amd)
# Both codes get the same mesh and load (100 N transverse, spread over the tip nodes) and
# the same 2 cores; each runs in its own process under /usr/bin/time for wall time and
# peak RSS. pkmfem's time is model build + assembly + ordering + factorization + solve
# (the mesh is read from a binary file outside the timed region); ccx's is its whole run
# (reading the deck, assembly, SPOOLES ordering + factorization + solve, output).
set -euo pipefail
BUILD=${1:-build-fem}
H=${2:-0.8e-3}
ORDERING=${3:-metis}
TOOL="$BUILD/bench/fem/fem_tube_tool"
DIR=$(mktemp -d /tmp/pkm_compare_ccx.XXXXXX)
export OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=2
echo "== mesh (h = $H m) into $DIR"
"$TOOL" prepare "$H" "$DIR"
echo "== machine dense GEMM"
"$TOOL" gemm 3000 | tee "$DIR/gemm.txt"
echo "== pkmfem"
/usr/bin/time -f "PKM_WALL %e\nPKM_RSS_KB %M" "$TOOL" solve "$DIR" cholmod-supernodal "$ORDERING" 2>&1 | tee "$DIR/pkm.txt"
echo "== ccx $(ccx -v 2>&1 | grep -o 'Version [0-9.]*' | head -1)"
( cd "$DIR" && /usr/bin/time -f "CCX_WALL %e\nCCX_RSS_KB %M" ccx -i tube > ccx.log 2> ccx.time ) || true
cat "$DIR/ccx.time"
grep -i "spooles\|cpu" "$DIR/ccx.log" | sort -u | head -3
PKM_T=$(awk '/^PKM_TOTAL_SECONDS/{print $2}' "$DIR/pkm.txt")
PKM_W=$(awk '/^PKM_WALL/{print $2}' "$DIR/pkm.txt")
PKM_M=$(awk '/^PKM_RSS_KB/{print $2}' "$DIR/pkm.txt")
CCX_W=$(awk '/^CCX_WALL/{print $2}' "$DIR/ccx.time")
CCX_M=$(awk '/^CCX_RSS_KB/{print $2}' "$DIR/ccx.time")
PKM_U=$(awk '/^PKM_MEAN_TIP_UY/{print $2}' "$DIR/pkm.txt")
CCX_U=$(awk '/displacements/{f=1;next} f&&NF==4{s+=$3;n++} END{printf "%.12e", s/n}' "$DIR/tube.dat")
echo "== result"
awk -v pt="$PKM_T" -v pw="$PKM_W" -v pm="$PKM_M" -v cw="$CCX_W" -v cm="$CCX_M" -v pu="$PKM_U" -v cu="$CCX_U" 'BEGIN{
  printf "pkmfem: %.2f s (timed pipeline), %.2f s process wall, peak RSS %.0f MiB\n", pt, pw, pm/1024;
  printf "ccx:    %.2f s process wall, peak RSS %.0f MiB\n", cw, cm/1024;
  printf "speed-up ccx_wall / pkmfem_process_wall = %.2f (pipeline only: %.2f)\n", cw/pw, cw/pt;
  printf "memory  pkmfem / ccx = %.2f\n", pm/cm;
  d = pu - cu; if (d < 0) d = -d;
  printf "mean tip uy: pkmfem %.9e, ccx %.9e, relative difference %.2e\n", pu, cu, d/(cu<0?-cu:cu) }'
