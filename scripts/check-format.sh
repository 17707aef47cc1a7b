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
# One clang-format process for the whole tree (one per file took ~30 s); its diagnostics
# start with the file's path, which names the files that are not formatted.
report=$("$formatter" --dry-run --Werror "${files[@]}" 2>&1 > /dev/null) || true
mapfile -t bad < <(grep -oE '^[^:]+\.(cpp|hpp):[0-9]+:[0-9]+: (error|warning)' <<< "$report" | cut -d: -f1 | sort -u)
if [ -n "$report" ] && [ ${#bad[@]} -eq 0 ]; then echo "$report" >&2; bad=("(clang-format failed)"); fi
for f in "${bad[@]}"; do echo "not formatted: $f"; done
echo "format: ${#files[@]} files checked with $("$formatter" --version | head -1), ${#bad[@]} not formatted"
[ ${#bad[@]} -eq 0 ]
