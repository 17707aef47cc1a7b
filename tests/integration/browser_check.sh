#!/usr/bin/env bash
# Headless Chromium (Debian's chromium) opens every HTML page pkmfem writes and fails on any
# resource that does not load, console error or uncaught exception, image that is not shown,
# or empty title/body (checks in tests/integration/open_page.py): the comparison page of
# `pkmfem compare`, the sensitivity page of `pkmfem sensitivity` (inline SVG tornado charts) and
# the report of a 3 x 5 `pkmfem batch` sweep with sensitivity maps, with and without figures.
# First a fixture page with a missing image, a console.error and an uncaught exception must
# fail each of those checks, so a checker that sees nothing cannot pass. Screenshots of every
# page stay in WORK_DIR/screenshots.
#   browser_check.sh PKMFEM SOURCE_DIR CHROMIUM WORK_DIR
set -euo pipefail
pkmfem=$1 src=$2 chromium=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
open_page=(python3 "$src/tests/integration/open_page.py" --chromium "$chromium" --timeout 90)

echo "== self-check: a broken fixture page must fail"
mkdir -p "$work/fixture"
cat >"$work/fixture/broken.html" <<'EOF'
<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>broken fixture</title></head><body>
<p>A page with a missing image, a console error and an uncaught exception.</p>
<img alt="missing" src="missing.png">
<script>console.error("fixture console error"); fixtureUndefinedFunction();</script>
</body></html>
EOF
rc=0
"${open_page[@]}" --screenshot-dir "$work/fixture" "$work/fixture/broken.html" >"$work/fixture.log" 2>&1 || rc=$?
cat "$work/fixture.log"
fail() { echo "browser_check: self-check failed: $*" >&2; exit 1; }
[ "$rc" -eq 1 ] || fail "open_page.py exited $rc on the broken fixture (expected 1: problems found)"
grep -q 'problem: \[load\] .*missing\.png' "$work/fixture.log" || fail "the missing image was not reported as a failed load"
grep -q 'problem: \[image\] .*missing\.png' "$work/fixture.log" || fail "the missing image was not reported as not displayed"
grep -q 'problem: \[console\] console.error: fixture console error' "$work/fixture.log" ||
  fail "the console.error was not reported"
grep -q 'problem: \[exception\] .*fixtureUndefinedFunction' "$work/fixture.log" ||
  fail "the uncaught exception was not reported"

echo "== comparison page (pkmfem compare, default case)"
"$pkmfem" compare "$src/cases/default.toml" --out "$work/compare" >"$work/compare.log"

echo "== sensitivity page (pkmfem sensitivity, default case, 20 Monte Carlo samples)"
"$pkmfem" sensitivity "$src/cases/default.toml" --set sensitivity.monte_carlo_samples=20 --out "$work/sensitivity" \
  >"$work/sensitivity.log"

echo "== batch report (3 x 5 poses, analytic_consistent and fe_beam, with their sensitivity maps)"
sed -e 's/^grid = \[37, 73\]/grid = [3, 5]/' \
  -e 's/^models = .*/models = ["analytic_consistent", "fe_beam"]/' \
  "$src/cases/config1_sensitivity.toml" >"$work/study.toml"
grep -q '^grid = \[3, 5\]' "$work/study.toml"
"$pkmfem" batch "$work/study.toml" --out "$work/batch" >"$work/batch.log" 2>&1
# pkmfem batch writes no HTML; pkmfem report does, with figures and as tables only.
"$pkmfem" report "$work/batch" --out "$work/report" >"$work/report.log" 2>&1
"$pkmfem" report "$work/batch" --no-figures --out "$work/report_tables" >"$work/report_tables.log" 2>&1

echo "== open every page in Chromium"
mapfile -t pages < <(find "$work" -path "$work/fixture" -prune -o -name '*.html' -print | sort)
for expected in compare/comparison.html sensitivity/sensitivity.html report/report.html report_tables/report.html; do
  [ -f "$work/$expected" ] || { echo "browser_check: pkmfem wrote no $expected" >&2; exit 1; }
done
"${open_page[@]}" --screenshot-dir "$work/screenshots" "${pages[@]}"
echo "browser_check: ${#pages[@]} pages load cleanly in Chromium (screenshots in $work/screenshots)"
