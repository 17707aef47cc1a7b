#!/usr/bin/env bash
# The batch benchmark: the 37 x 73 sub-workspace sweep of cases/config1_subworkspace.toml
# (analytic paper + consistent models and the FE beam leg, 2701 poses) into a fresh results
# store, with 1 and 2 threads and with 1 and 2 MPI ranks; prints seconds, poses/s and the
# speed-up over one worker. Usage: batch_bench.sh PKMFEM [CASE]
set -euo pipefail
pkmfem=${1:?usage: batch_bench.sh PKMFEM [CASE]}
case_file=${2:-$(dirname "$0")/../../cases/config1_subworkspace.toml}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Each configuration runs `repeat` times (BENCH_REPEAT, default 3) into fresh stores; the
# medians are printed (single runs on this shared machine vary by +-10 %).
repeat=${BENCH_REPEAT:-3}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
run() {  # label, launcher prefix (may be empty), extra batch options
  local label=$1 prefix=$2 extra=$3
  local k out t0 t1 n=0
  : > "$tmp/$label.walls"
  : > "$tmp/$label.inprocs"
  : > "$tmp/$label.cpus"
  for k in $(seq 1 "$repeat"); do
    out="$tmp/$label.$k"
    t0=$(date +%s.%N)
    # shellcheck disable=SC2086
    /usr/bin/time -f "%U %S" -o "$tmp/$label.cpu" $prefix "$pkmfem" batch "$case_file" --out "$out" --quiet --json $extra > "$tmp/$label.json"
    t1=$(date +%s.%N)
    n=$(find "$out/records" -name '*.json' | wc -l)
    awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }' >> "$tmp/$label.walls"
    awk '{ print $1 + $2 }' "$tmp/$label.cpu" >> "$tmp/$label.cpus"
    # The batch's own seconds (rank 0: from the store opened and the pose list made to the
    # table written), i.e. without process start, MPI start-up and mpirun.
    python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["result"]["seconds"])' "$tmp/$label.json" >> "$tmp/$label.inprocs"
  done
  median < "$tmp/$label.walls" > "$tmp/$label.time"
  median < "$tmp/$label.inprocs" > "$tmp/$label.inproc"
  awk -v l="$label" -v s="$(cat "$tmp/$label.time")" -v n="$n" -v c="$(median < "$tmp/$label.cpus")" \
      -v p="$(cat "$tmp/$label.inproc")" -v r="$repeat" \
    'BEGIN { printf "%-14s %6d poses  %7.2f s wall  %8.1f poses/s  %6.2f s in the batch  %6.2f s CPU (all processes)  (medians of %d)\n", l, n, s, n / s, p, c, r }'
}
secs() { cat "$tmp/$1.time"; }
inproc() { cat "$tmp/$1.inproc"; }
mpirun="mpirun --allow-run-as-root --oversubscribe --bind-to none"
echo "37 x 73 sub-workspace sweep, models analytic_paper + analytic_consistent + fe_beam ($(nproc) cores," \
     "load average $(cut -d' ' -f1 /proc/loadavg) before the runs: other work on the machine slows every figure)"
repeat=1 run warm_up "" "--jobs 1" > /dev/null  # page cache, Gmsh's first start
run threads_1 "" "--jobs 1"
run threads_2 "" "--jobs 2"
run mpi_ranks_1 "$mpirun -np 1" "--jobs 1"
run mpi_ranks_2 "$mpirun -np 2" "--jobs 1"
awk -v a="$(secs threads_1)" -v b="$(secs threads_2)" -v c="$(secs mpi_ranks_1)" -v d="$(secs mpi_ranks_2)" \
  'BEGIN { printf "speed-up of the wall time: 2 threads %.2fx over 1; 2 MPI ranks %.2fx over 1 rank (ideal 2.00x)\n", a / b, c / d }'
awk -v a="$(inproc threads_1)" -v b="$(inproc threads_2)" -v c="$(inproc mpi_ranks_1)" -v d="$(inproc mpi_ranks_2)" \
  'BEGIN { printf "speed-up of the batch itself (without process and MPI start-up): 2 threads %.2fx over 1; 2 MPI ranks %.2fx over 1 rank (ideal 2.00x)\n", a / b, c / d }'
awk -v a="$(secs mpi_ranks_1)" -v b="$(inproc mpi_ranks_1)" -v c="$(secs mpi_ranks_2)" -v d="$(inproc mpi_ranks_2)" \
  'BEGIN { printf "outside the batch (mpirun, process and MPI start-up, case and pose list, store open, MPI finalize): 1 rank %.2f s, 2 ranks %.2f s\n", a - b, c - d }'
# The cost of a run that evaluates nothing: the same command again over the finished store
# (mpirun and MPI start-up, Gmsh's start, the pose list, opening the store and reading and
# checking its 2701 records, the table). An upper bound of a fresh run's fixed cost, which
# reads no records.
rerun() {  # label of a finished run, launcher prefix
  local t0 t1
  t0=$(date +%s.%N)
  # shellcheck disable=SC2086
  $2 "$pkmfem" batch "$case_file" --out "$tmp/$1.1" --quiet --jobs 1 > /dev/null
  t1=$(date +%s.%N)
  echo "$t0 $t1" > "$tmp/$1.rerun"
}
rerun mpi_ranks_1 "$mpirun -np 1"
rerun mpi_ranks_2 "$mpirun -np 2"
awk -v w1="$(secs mpi_ranks_1)" -v w2="$(secs mpi_ranks_2)" \
    -v f1="$(awk '{ print $2 - $1 }' "$tmp/mpi_ranks_1.rerun")" -v f2="$(awk '{ print $2 - $1 }' "$tmp/mpi_ranks_2.rerun")" \
  'BEGIN { printf "rerun over the finished store (nothing to evaluate): 1 rank %.2f s, 2 ranks %.2f s\n", f1, f2 }'

# Scaling where each pose is heavy: a 4 x 4 grid with the solid leg only (tet10, 6 mm,
# ~34k DOFs, ~1 s per pose), 1 and 2 MPI ranks. Here the runner's start-up and the store's
# writes are small next to the work, so the speed-up measures the distribution itself.
solid_case="$tmp/solid_study.toml"
sed -e 's/^grid = \[37, 73\]/grid = [4, 4]/' -e 's/^models = .*/models = ["fe_solid"]/' "$case_file" >"$solid_case"
case_file=$solid_case
extra_set="--set fe.element_size_mm=6"
# One BLAS thread per process: otherwise the single rank already factorises on both cores
# (OpenBLAS's own threads) and the comparison measures BLAS threading, not the runner.
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
repeat=1 run solid_warm_up "" "--jobs 1 $extra_set" > /dev/null
run solid_ranks_1 "$mpirun -np 1" "--jobs 1 $extra_set"
run solid_ranks_2 "$mpirun -np 2" "--jobs 1 $extra_set"
awk -v c="$(secs solid_ranks_1)" -v d="$(secs solid_ranks_2)" -v e="$(inproc solid_ranks_1)" -v f="$(inproc solid_ranks_2)" \
  'BEGIN { printf "solid-leg sweep (16 poses): 2 MPI ranks %.2fx over 1 rank in wall time, %.2fx in the batch itself (ideal 2.00x)\n", c / d, e / f }'
echo "load average after the runs: $(cut -d' ' -f1 /proc/loadavg)"
