#!/usr/bin/env bash
# Killing one of the three processes mid-run takes the others and the launcher down, non-zero,
# within the heartbeat timeout, with a message naming the dead process. Tried for each process.
source "$(dirname "$0")/lib.sh"
case_dir="$FSI_SOURCE/cases/lumped_bileaflet"
timeout_s=2
for victim in fsi-fluid fsi-structure fsi-coupler; do
  out="$work/$victim"
  # A long run (20 s of simulated time) that cannot finish before the kill.
  run "$case_dir" --out "$out" --set time.end=20 --heartbeat-timeout $timeout_s > "$work/$victim.txt" 2>&1 &
  launcher=$!
  for _ in $(seq 1 200); do
    [ -f "$out/history.csv" ] && [ "$(wc -l < "$out/history.csv")" -gt 50 ] && break
    sleep 0.05
  done
  [ -f "$out/history.csv" ] || { cat "$work/$victim.txt"; fail "$victim: the run did not start"; }
  pid=$(pgrep -f "$FSI_BIN/$victim .*--out $out" | head -1)
  [ -n "$pid" ] || fail "$victim: process not found"
  kill -9 "$pid"
  killed_at=$(date +%s.%N)
  set +e
  wait "$launcher"
  code=$?
  set -e
  elapsed=$($PY -c "import sys,time; print(time.time() - float(sys.argv[1]))" "$killed_at")
  [ "$code" -ne 0 ] || fail "$victim: launcher exited 0 after a kill"
  grep -q "run failed: $victim killed by signal 9" "$work/$victim.txt" \
    || { cat "$work/$victim.txt"; fail "$victim: launcher message does not name the dead process"; }
  # The two survivors stopped by themselves, non-zero, naming the dead process in their logs.
  for other in fsi-fluid fsi-structure fsi-coupler; do
    [ "$other" = "$victim" ] && continue
    grep -q "$other: exit status [1-9]" "$work/$victim.txt" \
      || { cat "$work/$victim.txt"; fail "$victim: $other did not exit non-zero by itself"; }
    grep -q "$victim" "$out/${other#fsi-}.log" || fail "$victim: $other's log does not name $victim"
  done
  $PY -c "import sys; sys.exit(0 if float(sys.argv[1]) < float(sys.argv[2]) + 1.5 else 1)" "$elapsed" "$timeout_s" \
    || fail "$victim: the run took ${elapsed} s to stop (timeout ${timeout_s} s)"
  # Nothing written before the kill is lost.
  [ "$(wc -l < "$out/history.csv")" -gt 50 ] || fail "$victim: history.csv lost its rows"
  pass "$victim killed: everything stopped in ${elapsed} s, exit $code"
done
echo "$checks passed, 0 failed"
