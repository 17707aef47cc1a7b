#!/usr/bin/env bash
# Start-up of the light commands, as whole processes: the median wall time of RUNS runs
# (default 50) of `pkmfem --version`, `pose`, `analytic` and `workspace --samples 1000` on the
# default case, and the shared libraries each program loads. The bar: <= 30 ms each.
# Usage: startup_bench.sh PKMFEM [RUNS]
set -euo pipefail
pkmfem=${1:?usage: startup_bench.sh PKMFEM [RUNS]}
runs=${2:-50}
case_file="$(dirname "$0")/../../cases/default.toml"
median_ms() {  # command...: median wall time in ms over $runs runs
  local i t0 t1
  for ((i = 0; i < runs; i++)); do
    t0=$(date +%s%N); "$@" > /dev/null 2>&1; t1=$(date +%s%N)
    echo $(( (t1 - t0) / 1000 ))
  done | sort -n | awk '{ v[NR] = $1 } END { printf "%.1f", v[int((NR + 1) / 2)] / 1000 }'
}
echo "shared libraries: pkmfem $(ldd "$pkmfem" | wc -l), pkmfem-fe $(ldd "$(dirname "$pkmfem")/pkmfem-fe" | wc -l)"
for args in "--version" "pose $case_file" "analytic $case_file" "workspace $case_file --samples 1000"; do
  # shellcheck disable=SC2086
  printf '%8s ms  pkmfem %s\n' "$(median_ms "$pkmfem" $args)" "${args/$case_file/cases/default.toml}"
done
