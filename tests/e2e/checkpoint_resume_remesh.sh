#!/usr/bin/env bash
# Resume on a moving, remeshed mesh: the hinged plate of cases/fsi_hinged_plate on a coarse mesh,
# the finite-volume fluid killed (SIGKILL) after its mesh was made anew, resumed with --resume
# from a checkpoint written on that new mesh (its moved points, both levels of cell and swept
# volumes, the bodies, the pressure factor's set-up points, the mesh made anew from the angles it
# was made at): history.csv and events.csv equal the uninterrupted run's bit for bit. Strong
# coupling (IQN-ILS), whose repeats of a window that remeshed start from the new mesh.
source "$(dirname "$0")/lib.sh"
export OMP_NUM_THREADS=1
cp -r "$FSI_SOURCE/cases/fsi_hinged_plate" "$work/case"
rm -rf "$work/case/output"
sed -i 's/h_plate = {[^,]*,/h_plate = {0.5e-3,/; s/h_far = {[^,]*,/h_far = {2.5e-3,/' "$work/case/plate.geo"
end=${FSI_REMESH_END:-0.042}
interval=${FSI_REMESH_INTERVAL:-20}
for scheme in strong; do
  set_=(--set time.end=$end --set coupling.scheme=$scheme)
  ref="$work/$scheme-ref"
  run "$work/case" --out "$ref" "${set_[@]}" > "$work/$scheme-ref.txt" 2>&1 || { tail -20 "$work/$scheme-ref.txt"; fail "$scheme reference run"; }
  [ -f "$ref/remesh.csv" ] && [ "$(rows "$ref/remesh.csv")" -ge 1 ] || fail "$scheme: no remesh before t = $end s"
  total=$(rows "$ref/history.csv")
  # the first remesh's window, then the first checkpoint after it, then kill a few windows later
  first=$($PY -c "import csv,sys; print(float(next(csv.DictReader(open(sys.argv[1])))['time']))" "$ref/remesh.csv")
  remesh_window=$($PY -c "import sys; print(int(round(float(sys.argv[1]) / 1e-4)))" "$first")
  at=$(( (remesh_window / interval + 1) * interval + interval / 2 ))
  [ "$at" -lt "$total" ] || fail "$scheme: remesh at window $remesh_window leaves no checkpoint before the end ($total windows)"
  out="$work/$scheme"
  common=("$work/case" "${set_[@]}" --set checkpoint.interval=$interval --heartbeat-timeout 0.5)
  run "${common[@]}" --out "$out" > "$work/$scheme-killed.txt" 2>&1 &
  launcher=$!
  wait_rows "$out/history.csv" "$at" || { cat "$work/$scheme-killed.txt"; fail "$scheme: the run did not reach $at windows"; }
  pid=$(pgrep -f "$FSI_BIN/fsi-fluid .*--out $out" | head -1)
  [ -n "$pid" ] || fail "$scheme: fsi-fluid not found"
  kill -9 "$pid"
  killed=$(rows "$out/history.csv")
  set +e; wait "$launcher"; code=$?; set -e
  [ "$code" -ne 0 ] || fail "$scheme: launcher exited 0 after fsi-fluid was killed"
  grep -q "run failed: fsi-fluid killed by signal 9" "$work/$scheme-killed.txt" || { cat "$work/$scheme-killed.txt"; fail "$scheme: no message naming fsi-fluid"; }
  run "${common[@]}" --resume "$out" > "$work/$scheme-resume.txt" 2>&1 \
    || { tail -20 "$work/$scheme-resume.txt"; tail -5 "$out"/fluid.log; fail "$scheme: resume"; }
  from=$(grep -o "resumed from window [0-9]*" "$work/$scheme-resume.txt" | grep -o "[0-9]*$")
  [ -n "$from" ] && [ "$from" -gt "$remesh_window" ] && [ "$from" -lt "$killed" ] \
    || fail "$scheme: resumed from window '$from' (remesh at $remesh_window, kill at ~$killed)"
  grep -q "mesh made anew for the checkpoint" "$out/fluid.log" || fail "$scheme: the resumed fluid did not make the remeshed mesh anew"
  same_history "$ref/history.csv" "$out/history.csv" "$scheme, fsi-fluid killed at ~$killed, resumed from $from" \
    || fail "$scheme: the resumed history differs"
  cmp -s "$ref/events.csv" "$out/events.csv" || fail "$scheme: events.csv differs after the resume"
  pass "$scheme: remesh at window $remesh_window, fsi-fluid killed at ~$killed, resumed from window $from: history.csv ($total rows) and events.csv bit for bit"
  # Extended with changed numerics: accepted, each change logged; a changed viscosity is refused.
  longer=(--set time.end=$($PY -c "print($end + 0.002)") --set coupling.scheme=$scheme --set checkpoint.interval=$interval)
  set +e
  run "$work/case" "${longer[@]}" --set fluid.viscosity=4e-3 --resume "$out" > "$work/$scheme-visc.txt" 2>&1
  code=$?
  set -e
  [ "$code" -eq 2 ] && grep -qF "[fluid] viscosity = 0.004 now, 0.0037 recorded (a resumed run may change only" "$work/$scheme-visc.txt" \
    && grep -qF "fluid.non_orthogonal_limit" "$work/$scheme-visc.txt" || { cat "$work/$scheme-visc.txt"; fail "$scheme: a changed viscosity was not refused"; }
  run "$work/case" "${longer[@]}" --set fluid.non_orthogonal_limit=0.5 --set fluid.pressure_tolerance=1e-9 \
    --resume "$out" > "$work/$scheme-numerics.txt" 2>&1 || { tail -20 "$work/$scheme-numerics.txt"; fail "$scheme: resume with changed numerics"; }
  for change in "[fluid] non_orthogonal_limit = 0.5 now, 1.0 recorded" "[fluid] pressure_tolerance = 1e-09 now, 1e-08 recorded"; do
    grep -qF "resuming with changed numerics: $change" "$work/$scheme-numerics.txt" || { cat "$work/$scheme-numerics.txt"; fail "$scheme: '$change' not logged"; }
  done
  longer_rows=$(rows "$out/history.csv")
  [ "$longer_rows" -eq $((total + 20)) ] || fail "$scheme: $longer_rows rows after the extension, expected $((total + 20))"
  pass "$scheme: extended by 20 windows with changed non_orthogonal_limit and pressure_tolerance (both logged); a changed viscosity refused"
done
echo "$checks passed, 0 failed"
