#!/usr/bin/env bash
# Two coupled runs started at the same time on one machine do not see each other: both
# histories equal their solo runs (every column but the wall time).
source "$(dirname "$0")/lib.sh"
a="$FSI_SOURCE/cases/lumped_bileaflet"
b="$FSI_SOURCE/cases/prescribed_opening"
set_a=(--set time.end=0.01 --set coupling.scheme=strong)
set_b=(--set time.end=0.01)
run "$a" --out "$work/a-solo" "${set_a[@]}" > "$work/a-solo.txt" 2>&1 || { cat "$work/a-solo.txt"; fail "solo a"; }
run "$b" --out "$work/b-solo" "${set_b[@]}" > "$work/b-solo.txt" 2>&1 || { cat "$work/b-solo.txt"; fail "solo b"; }
run "$a" --out "$work/a-both" "${set_a[@]}" > "$work/a-both.txt" 2>&1 & pa=$!
run "$b" --out "$work/b-both" "${set_b[@]}" > "$work/b-both.txt" 2>&1 & pb=$!
wait $pa || { cat "$work/a-both.txt"; fail "concurrent a"; }
wait $pb || { cat "$work/b-both.txt"; fail "concurrent b"; }
for x in a b; do
  $PY - "$work/$x-solo/history.csv" "$work/$x-both/history.csv" <<'PYEOF' || fail "$x: concurrent history differs from solo"
import csv, sys
solo, both = (list(csv.DictReader(open(f))) for f in sys.argv[1:3])
assert len(solo) == len(both) and len(solo) > 10, (len(solo), len(both))
for r, s in zip(solo, both):
    for k in r:
        if k != "wall_time" and r[k] != s[k]:
            sys.exit(f"row {r['window']} column {k}: {r[k]} != {s[k]}")
PYEOF
  pass "$x: concurrent run equals its solo run ($(($(wc -l < "$work/$x-solo/history.csv") - 1)) windows)"
done
echo "$checks passed, 0 failed"
