#!/usr/bin/env bash
# Runs one fv case folder stand-alone and checks its outputs (CTest driver, see CMakeLists.txt).
#   run_case.sh FSI_FLUID CASE_TOML OUT_DIR END [CHECK...]
# The run is `FSI_FLUID --case CASE_TOML --standalone --out OUT_DIR --set time.end=END`; it must
# exit 0 and leave forces.csv and probes.csv with at least one data row. Each CHECK is
#   FILE|EXPR|EXPECTED|TOLERANCE        EXPR evaluated on the last row of FILE, or
#   FILE|max(COLUMN)@T|EXPECTED|TOLERANCE the maximum of COLUMN over the rows with time >= T,
# where EXPR is an awk arithmetic expression of the CSV column names; |value - EXPECTED| <= TOLERANCE passes.
# A CHECK of the form set:KEY=VALUE is not a check: it is passed on as `--set KEY=VALUE`.
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: $0 FSI_FLUID CASE_TOML OUT_DIR END [CHECK...]" >&2; exit 2; }
fluid=$1 case=$2 out=$3 end=$4
shift 4
sets=() checks=()
for a in "$@"; do
  if [[ $a == set:* ]]; then sets+=(--set "${a#set:}"); else checks+=("$a"); fi
done
rm -rf "$out"
mkdir -p "$out"
rc=0
"$fluid" --case "$case" --standalone --out "$out" --set "time.end=$end" "${sets[@]}" > "$out/run.log" 2>&1 || rc=$?
if [ "$rc" -ne 0 ]; then
  echo "FAIL: fsi-fluid exited with status $rc on $case; log:" >&2
  tail -20 "$out/run.log" >&2
  exit 1
fi
tail -2 "$out/run.log"
for f in forces.csv probes.csv; do
  rows=$(($(wc -l < "$out/$f") - 1))
  [ "$rows" -ge 1 ] || { echo "FAIL: $out/$f has no data rows" >&2; exit 1; }
  echo "$f: $rows rows"
done
status=0
for check in "${checks[@]}"; do
  IFS='|' read -r file expr expected tol <<< "$check"
  mode=last after=0
  if [[ $expr =~ ^max\((.*)\)@(.*)$ ]]; then mode=max expr=${BASH_REMATCH[1]} after=${BASH_REMATCH[2]}; fi
  if [ "$mode" = max ]; then
    number=$(awk -F, -v name="$expr" -v after="$after" '
      NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i; if (!c) exit 1; next }
      $1 + 0 >= after + 0 { v = $c + 0; if (!seen || v > best) best = v; seen = 1 }
      END { if (!seen) exit 1; printf "%.10g", best }' "$out/$file") ||
      { echo "FAIL: $file: no column '$expr' or no row with time >= $after" >&2; status=1; continue; }
  else
    # substitute every column name (longest first) by its value in the last row, then evaluate
    value=$(awk -F, -v expr="$expr" '
      NR == 1 { n = NF; for (i = 1; i <= NF; ++i) name[i] = $i; next }
      { for (i = 1; i <= n; ++i) val[i] = $i }
      END {
        for (i = 1; i <= n; ++i) order[i] = i
        for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j)
          if (length(name[order[j]]) > length(name[order[i]])) { t = order[i]; order[i] = order[j]; order[j] = t }
        for (i = 1; i <= n; ++i) gsub(name[order[i]], "(" val[order[i]] ")", expr)
        print expr
      }' "$out/$file")
    number=$(awk "BEGIN { printf \"%.10g\", $value }")
  fi
  ok=$(awk -v v="$number" -v e="$expected" -v t="$tol" 'BEGIN { d = v - e; if (d < 0) d = -d; print (d <= t) ? 1 : 0 }')
  if [ "$ok" = 1 ]; then echo "ok: $file $expr = $number (expected $expected +- $tol)"
  else echo "FAIL: $file $expr = $number (expected $expected +- $tol)" >&2; status=1; fi
done
exit $status
