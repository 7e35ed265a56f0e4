#!/usr/bin/env bash
# A solver that reports a long operation in its heartbeat (remeshing; test hook
# FSI_FAULT=...:long-operation@W spends 3 s in one) is not stopped by the watchdog: the time does
# not count against the answer deadline, nor toward the automatic deadline learnt in the first
# windows. A solve that then hangs is still caught within the short deadline (automatic: the
# longest answer of the first windows, at least 1 s), and a long operation longer than
# [watchdog] long_operation_timeout stops the run naming the process and the window.
source "$(dirname "$0")/lib.sh"
case_dir="$FSI_SOURCE/cases/lumped_bileaflet"
settings=(--set time.end=0.012 --set watchdog.min_timeout=1 --set watchdog.factor=1)
run "$case_dir" --out "$work/ref" "${settings[@]}" > "$work/ref.txt" 2>&1 || { cat "$work/ref.txt"; fail "reference run"; }

# Remeshing in window 3 (while the deadline is being learnt) and in window 200; a hang in window 400.
out="$work/long"
set +e
FSI_FAULT="fluid:long-operation@3,fluid:long-operation@200,fluid:hang@400" \
  run_within 120 "$case_dir" --out "$out" "${settings[@]}" --heartbeat-timeout 1 > "$work/long.txt" 2>&1
code=$?
set -e
[ "$code" -ne 0 ] && [ "$code" -ne 124 ] || { cat "$work/long.txt"; fail "the hung run ended with status $code"; }
[ "$(grep -c "reports 3 s of remeshing" "$out/fluid.log")" -eq 2 ] || fail "the two long operations were not made"
grep -q "fsi-fluid has not answered window 400 iteration 0 within [0-9.]* s" "$work/long.txt" \
  || { cat "$work/long.txt"; fail "the hang in window 400 was not the reason the run stopped"; }
deadline=$(grep -o "has not answered window 400 iteration 0 within [0-9.]* s" "$work/long.txt" | head -1 | awk '{print $(NF-1)}')
$PY -c "import sys; sys.exit(0 if float(sys.argv[1]) < 2.5 else 1)" "$deadline" \
  || fail "automatic deadline $deadline s: the 3 s long operation of window 3 was counted as an answer time"
[ "$(rows "$out/history.csv")" -eq 400 ] || fail "$(rows "$out/history.csv") windows written before the hang, 400 expected"
same_history "$work/ref/history.csv" "$out/history.csv" "before the hang" 400 \
  || fail "the history before the hang differs from the reference run"
pass "two 3 s long operations went through a ${deadline} s deadline; the hang in window 400 was caught; 400 windows as the reference"

# A long operation beyond [watchdog] long_operation_timeout stops the run.
out="$work/limit"
set +e
FSI_FAULT="fluid:long-operation@50" run_within 60 "$case_dir" --out "$out" "${settings[@]}" \
  --set watchdog.long_operation_timeout=1.5 > "$work/limit.txt" 2>&1
code=$?
set -e
[ "$code" -ne 0 ] && [ "$code" -ne 124 ] || { cat "$work/limit.txt"; fail "the run ended with status $code"; }
grep -q "fsi-fluid has been remeshing for [0-9.]* s in window 50 iteration 0, longer than \[watchdog\] long_operation_timeout = 1.5 s" "$work/limit.txt" \
  || { cat "$work/limit.txt"; fail "the message does not name the long operation and the key"; }
[ "$(rows "$out/history.csv")" -eq 50 ] || fail "$(rows "$out/history.csv") windows kept, 50 expected"
pass "a 3 s long operation past long_operation_timeout = 1.5 s stopped the run naming it; 50 windows kept"
echo "$checks passed, 0 failed"
