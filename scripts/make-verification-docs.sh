#!/usr/bin/env bash
# Regenerates the program-generated tables of docs/verification.md (docs/generated/*.md)
# from the shipped cases. Needs a Release build in build/ (scripts/run-main.sh makes one).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=./build/apps/pkmfem
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p docs/generated
run() {  # name, then pkmfem arguments
  local name=$1; shift
  "$bin" "$@" --out "$tmp/$name" > /dev/null
  cp "$tmp/$name/comparison.md" "docs/generated/$name.md"
  echo "docs/generated/$name.md"
}
run compare_config1_home_paper compare cases/config1_home.toml --model paper
run compare_config3_home_paper compare cases/config3_home.toml --model paper --allow-limit-violations
run compare_config1_home_consistent_eb compare cases/config1_home.toml --model consistent --theory euler_bernoulli --no-chain
run compare_config3_home_consistent_eb compare cases/config3_home.toml --model consistent --theory euler_bernoulli \
  --no-chain --allow-limit-violations
"$bin" convergence cases/config1_home.toml --coarsest-mm 5 --ratio 1.5 --out "$tmp/conv1" > /dev/null 2>&1
cp "$tmp/conv1/convergence.md" docs/generated/convergence_config1_home.md
echo docs/generated/convergence_config1_home.md
