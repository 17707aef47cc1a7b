#!/usr/bin/env bash
# Style check: clang-format (the repository's .clang-format) in dry-run mode over every C++
# source of the repository; fails on any difference, naming the files. Fix with:
#   clang-format -i $(git ls-files '*.cpp' '*.hpp')
set -euo pipefail
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
cd "$root"
formatter="${CLANG_FORMAT:-clang-format}"
command -v "$formatter" > /dev/null || { echo "check-format: $formatter not found (scripts/install-deps.sh installs it)" >&2; exit 1; }
mapfile -t files < <(find . -path ./.git -prune -o \( -path './build*' -o -path './out' \) -prune -o \
                          -type f \( -name '*.cpp' -o -name '*.hpp' \) -print | sort)
bad=()
for f in "${files[@]}"; do
  "$formatter" --dry-run --Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
for f in "${bad[@]}"; do echo "not formatted: $f"; done
echo "format: ${#files[@]} files checked with $("$formatter" --version | head -1), ${#bad[@]} not formatted"
[ ${#bad[@]} -eq 0 ]
