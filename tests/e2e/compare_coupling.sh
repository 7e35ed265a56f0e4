#!/usr/bin/env bash
# scripts/compare-coupling runs a case loose and tight and writes the overlay plot and the table.
source "$(dirname "$0")/lib.sh"
export FSI_BUILD_DIR=$(dirname "$FSI_BIN")
"$FSI_SOURCE/scripts/compare-coupling" "$FSI_SOURCE/cases/lumped_bileaflet" --out "$work/cmp" \
  --set time.end=0.004 > "$work/cmp.txt" 2>&1 || { cat "$work/cmp.txt"; fail "compare-coupling failed"; }
[ -s "$work/cmp/compare.png" ] || fail "no plot"
head -c 8 "$work/cmp/compare.png" | od -An -c | grep -q "P   N   G" || fail "compare.png is not a PNG"
grep -Eq "^weak +not open +[0-9.]+ +200 " "$work/cmp/compare.txt" || { cat "$work/cmp/compare.txt"; fail "weak row"; }
grep -Eq "^strong +not open +[0-9.]+ +[0-9]+ " "$work/cmp/compare.txt" || { cat "$work/cmp/compare.txt"; fail "strong row"; }
strong_it=$(awk '$1 == "strong" {print $(NF-1)}' "$work/cmp/compare.txt")
[ "$strong_it" -gt 200 ] || fail "strong coupling should need more than one iteration per window ($strong_it)"
pass "compare-coupling: plot and table for weak and strong ($strong_it strong iterations in 200 windows)"
echo "$checks passed, 0 failed"
