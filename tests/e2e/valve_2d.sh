#!/usr/bin/env bash
# The default case of scripts/run, the bileaflet valve section (cases/sjm27_2d), on its coarse
# mesh and shortened: the three processes with the finite-volume fluid on the moving mesh, weak
# coupling (w = 0.01, dt = 0.02 ms) and strong coupling (IQN-ILS), 100 windows each, with a
# pressure difference of 500 Pa reached in 0.5 ms (the study's waveform is still near 0 after
# 2 ms). The leaflets must leave the closed stop, both alike (the section is symmetric), with
# forward flow; the schemes must agree to 25 % of the opening (weak lags by its relaxation); and
# scripts/plot-run must write the plots. Newmark runs with gamma = 0.6: with 1/2 the strong
# iterates alternate in sign from window to window. The strong scheme may leave window 0
# unconverged (on_max_iterations = "continue"): there the moment is near 0 and the leaflets leave
# and touch the closed stop from one iteration to the next; every later window must converge.
# The launcher checks the case without meshing it; the edges' pressure differences are written.
# The same for the tilting-disc section (cases/tilting_disc_2d): the valve swapped by the case.
source "$(dirname "$0")/lib.sh"
case_dir="$FSI_SOURCE/cases/sjm27_2d"
start=(--set fluid.mesh_parameters.mesh_level=0 --set time.end=0.002
       --set fluid.patches.inlet.pressure_table="$FSI_SOURCE/tests/e2e/cases/valve_step_pressure.csv")
# every call of the mesh tool is logged: the launcher's check evaluates the script for its patch
# names (fsi-mesh --patches) and does not mesh it; fsi-fluid meshes it once at start-up
printf '#!/bin/sh\necho "$*" >> "%s"\nexec "%s" "$@"\n' "$work/mesh-calls.txt" "$FSI_BIN/fsi-mesh" > "$work/mesh-tool"
chmod +x "$work/mesh-tool"
export FSI_MESH_TOOL="$work/mesh-tool"
run "$case_dir" --check "${start[@]}" > "$work/check.txt" 2>&1 || { cat "$work/check.txt"; fail "--check failed"; }
[ "$(grep -c -- --patches "$work/mesh-calls.txt")" -eq 1 ] && [ "$(grep -vc -- --patches "$work/mesh-calls.txt")" -eq 0 ] ||
  { cat "$work/mesh-calls.txt"; fail "the launcher's check did not ask for the patch names alone"; }
pass "fsi-run --check reads the patch names without meshing ($(tail -1 "$work/check.txt"))"
run "$case_dir" --check "${start[@]}" --set fluid.bodies.left.patch=leaflet_middle > "$work/check.txt" 2>&1 &&
  fail "--check accepted a body patch the mesh lacks"
grep -q 'leaflet_middle".*no such patch' "$work/check.txt" || { cat "$work/check.txt"; fail "the check did not name the missing patch"; }
pass "a body patch the geometry does not have is refused by the check"
for scheme in weak strong; do
  : > "$work/mesh-calls.txt"
  run "$case_dir" --out "$work/$scheme" "${start[@]}" --set coupling.scheme=$scheme --set structure.gamma=0.6 \
      --set coupling.on_max_iterations=continue > "$work/$scheme.txt" 2>&1 ||
    { tail -20 "$work/$scheme.txt"; tail -n 5 "$work/$scheme"/*.log; fail "$scheme run failed"; }
  remeshes=0
  [ -f "$work/$scheme/remesh.csv" ] && remeshes=$(rows "$work/$scheme/remesh.csv")
  meshings=$(grep -vc -- --patches "$work/mesh-calls.txt" || true)
  [ "$meshings" -eq $((1 + remeshes)) ] || { cat "$work/mesh-calls.txt"; fail "$scheme: the geometry was meshed $meshings times"; }
  pass "$scheme run finished, the geometry meshed $meshings time(s): at start-up and at each of $remeshes remeshes"
done
unset FSI_MESH_TOOL
"$FSI_SOURCE/scripts/plot-run" "$work/weak" > "$work/plot.txt" 2>&1 || { cat "$work/plot.txt"; fail "plot-run failed"; }
for f in angle omega moment flow pressure_drop; do
  [ -s "$work/weak/plots/$f.png" ] || fail "plot-run wrote no $f.png"
done
pass "plot-run wrote the five plots: $(head -1 "$work/weak/plots/summary.txt")"
$PY - "$work" <<'PYEOF' || fail "valve section figures"
import csv, math, sys
work = sys.argv[1]
ok = True
angle = {}
for n in ("weak", "strong"):
    rows = list(csv.DictReader(open(f"{work}/{n}/history.csv")))
    last = rows[-1]
    left, right = math.degrees(float(last["theta_left"])), math.degrees(float(last["theta_right"]))
    q = float(last["flow_rate"]) * 1e6
    its = [int(r["iterations"]) for r in rows]
    print(f"{n}: {len(rows)} windows, leaflets at {left:.4f} / {right:.4f} deg, "
          f"flow {q:.3f} ml/s per slab, pressure drop {float(last['pressure_drop']):.1f} Pa, "
          f"{sum(its) / len(its):.2f} iterations per window")
    if len(rows) != 100: print(f"{n}: {len(rows)} windows instead of 100"); ok = False
    angle[n] = left
    if not left > 24.01: print(f"{n}: the left leaflet did not leave the closed stop ({left} deg)"); ok = False
    if abs(left - right) > 1e-2 * (left - 24.0): print(f"{n}: leaflets differ by {left - right} deg"); ok = False
    if not q > 0.0: print(f"{n}: no forward flow ({q} ml/s)"); ok = False
    # the study's Fig. 9: outer (inflow-side) minus inner surface pressure at the edges' mid-points
    dp = list(csv.DictReader(open(f"{work}/{n}/pressure_difference.csv")))[-1]
    lead, trail = float(dp["left_leading_dp"]), float(dp["left_trailing_dp"])
    print(f"{n}: leading / trailing edge pressure difference {lead:.1f} / {trail:.1f} Pa (right "
          f"{float(dp['right_leading_dp']):.1f} / {float(dp['right_trailing_dp']):.1f} Pa)")
    # the closed valve holds the drop at the central edge; at the rim the clearance flow evens it
    if not (0.0 < lead < 500.0 and abs(trail) < 0.1 * lead): print(f"{n}: edge pressure differences out of range"); ok = False
    if abs(lead - float(dp["right_leading_dp"])) > 0.01 * lead or abs(trail - float(dp["right_trailing_dp"])) > 0.01 * lead:
        print(f"{n}: the edges' pressure differences differ left/right"); ok = False
    unconverged = [int(r["window"]) for r in rows if r["converged"] != "1"]
    if unconverged not in ([], [0]): print(f"{n}: windows {unconverged} did not converge"); ok = False
# weak coupling's acceleration lags by its relaxation (time constant dt / w = 2 ms, the run's length)
if ok and abs(angle["weak"] - angle["strong"]) > 0.25 * (angle["strong"] - 24.0):
    print(f"weak and strong differ by {angle['weak'] - angle['strong']} deg"); ok = False
sys.exit(0 if ok else 1)
PYEOF
pass "valve section: both schemes open the leaflets alike"

# The valve swapped by the case alone: the tilting-disc section, one body "disc", both schemes.
for scheme in weak strong; do
  run "$FSI_SOURCE/cases/tilting_disc_2d" --out "$work/disc-$scheme" "${start[@]}" --set coupling.scheme=$scheme \
      --set structure.gamma=0.6 --set coupling.on_max_iterations=continue > "$work/disc-$scheme.txt" 2>&1 ||
    { tail -20 "$work/disc-$scheme.txt"; fail "tilting disc, $scheme run failed"; }
done
$PY - "$work" <<'PYEOF' || fail "tilting-disc section figures"
import csv, math, sys
work = sys.argv[1]
ok = True
for n in ("weak", "strong"):
    rows = list(csv.DictReader(open(f"{work}/disc-{n}/history.csv")))
    disc = math.degrees(float(rows[-1]["theta_disc"]))
    bad = [int(r["window"]) for r in rows if r["converged"] != "1"]
    print(f"tilting disc, {n}: {len(rows)} windows, disc at {disc:.4f} deg, flow {float(rows[-1]['flow_rate']) * 1e6:.3f} "
          f"ml/s per slab, unconverged windows {bad}")
    if len(rows) != 100 or not disc > 0.01 or bad not in ([], [0]): ok = False
sys.exit(0 if ok else 1)
PYEOF
pass "tilting disc swapped in by the case: one body, opening with both schemes"
echo "$checks passed, 0 failed"
