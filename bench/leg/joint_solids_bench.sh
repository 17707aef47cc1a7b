#!/usr/bin/env bash
# The joint solids' cost: the 37 x 73 sweep of Eq. 44 with the reduced solid leg whose joints
# are the bonded joint solids (fe_solid_reduced_joint_solids), from a cold superelement cache
# (the S and R joints and both link bodies built) and then from the warm one. Prints each
# body's build time from the cache's log, the two wall times and the per-pose evaluation time
# of the records (median and 90th percentile). Usage: joint_solids_bench.sh PKMFEM [CASE]
set -euo pipefail
pkmfem=${1:?usage: joint_solids_bench.sh PKMFEM [CASE]}
case_file=${2:-$(dirname "$0")/../../cases/config1_subworkspace.toml}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
models='study.models=["fe_solid_reduced_joint_solids"]'
for run in cold warm; do
  t0=$(date +%s.%N)
  "$pkmfem" batch "$case_file" --set "$models" --out "$tmp/$run" --jobs "$(nproc)" --quiet \
    --superelement-cache "$tmp/cache" 2> "$tmp/$run.log"
  t1=$(date +%s.%N)
  grep 'superelements: built' "$tmp/$run.log" | sed 's/^/  /' || true
  awk -v a="$t0" -v b="$t1" -v r="$run" 'BEGIN { printf "%s cache: the whole map in %.1f s wall (bar 60 s with the builds)\n", r, b - a }'
done
python3 - "$tmp/warm/records" <<'PY'
import glob, json, statistics, sys
t = sorted(json.load(open(f))["timings"]["fe_solid_reduced_joint_solids"] for f in glob.glob(sys.argv[1] + "/*.json"))
print(f"per pose: median {1e3 * statistics.median(t):.2f} ms, 90th percentile {1e3 * t[int(0.9 * len(t))]:.2f} ms "
      f"over {len(t)} poses (bar 2 ms)")
PY
