#!/usr/bin/env bash
# Runs the main job (scripts/run-main.sh) on two commits and diffs every text, Markdown, JSON,
# CSV and TOML output, timings masked (scripts/diff-main-outputs.py). Each commit is checked
# out in its own worktree under WORK and built there (Release), so allow ~15 min per commit
# on a 2-core machine.
#   bash scripts/compare-main-job.sh OLD_COMMIT [NEW_COMMIT (default HEAD)] [WORK (default /tmp/pkmfem-compare)]
# Or, with two existing out/default folders: python3 scripts/diff-main-outputs.py OLD NEW
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
old="${1:?usage: compare-main-job.sh OLD_COMMIT [NEW_COMMIT] [WORK]}"
new="${2:-HEAD}"
work="${3:-/tmp/pkmfem-compare}"
mkdir -p "$work"
for side in old new; do
  commit=$([ "$side" = old ] && echo "$old" || echo "$new")
  tree="$work/$side"
  if [ ! -d "$tree" ]; then
    git -C "$repo" worktree add --detach "$tree" "$commit" > /dev/null
  else
    git -C "$tree" checkout -q --detach "$commit"  # a worktree kept from an earlier run
  fi
  echo "== $side: $(git -C "$tree" log --oneline -1)"
  rm -rf "$tree/out"
  bash "$tree/scripts/run-main.sh" > "$work/$side.log" 2>&1 || { echo "main job failed on $side: $work/$side.log" >&2; exit 1; }
done
python3 "$repo/scripts/diff-main-outputs.py" "$work/old/out/default" "$work/new/out/default"
