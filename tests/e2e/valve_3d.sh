#!/usr/bin/env bash
# The study's 3-D valve (cases/sjm27_3d) at its coarse level, shortened: the three processes, the
# finite-volume fluid on the moving tetrahedral mesh. Weak coupling (w = 0.01), 15 windows of
# 0.02 ms: the leaflets start at 24.85 deg, just off the closed stop (the mesh made there), opening
# at 40 rad/s, and with min_volume_ratio = 0.9 the mesh is made anew within a few windows. Near the
# closed stop the slot between the central faces is a structured block (about 110-120k coarse
# cells; with slot_block_width = 0, small unstructured cells: 420k). Both leaflets must move alike (the
# model is symmetric), the face fluxes must be divergence-free after each remesh, the edges'
# pressure differences must be written. Strong coupling (IQN-ILS), 4 windows at the same angle,
# started impulsively at 10 rad/s: every window must converge, although the fluid refuses the
# first accelerated iterate of window 2 (FSI_FAULT "refuse", as a mesh that cannot take the motion
# does) and the coupler steps back.
source "$(dirname "$0")/lib.sh"
case_dir="$FSI_SOURCE/cases/sjm27_3d"
start=(--set fluid.mesh_parameters.mesh_level=0 --set structure.gamma=0.6 --set structure.initial_deg=24.85
       --set fluid.bodies.left.mesh_angle_deg=24.85 --set fluid.bodies.right.mesh_angle_deg=24.85
       --set fluid.patches.inlet.pressure_table="$FSI_SOURCE/tests/e2e/cases/valve_step_pressure.csv")
weak=(--set coupling.scheme=weak --set time.end=3e-4 --set structure.initial_omega=40 --set fluid.remesh.min_volume_ratio=0.9)
strong=(--set coupling.scheme=strong --set time.end=8e-5 --set structure.initial_omega=10)
for scheme in weak strong; do
  declare -n extra=$scheme
  fault=""; [ "$scheme" = strong ] && fault="fluid:refuse@2"
  FSI_FAULT="$fault" run_within 280 "$case_dir" --out "$work/$scheme" "${start[@]}" "${extra[@]}" > "$work/$scheme.txt" 2>&1 ||
    { tail -20 "$work/$scheme.txt"; tail -n 5 "$work/$scheme"/*.log; fail "$scheme run failed"; }
  pass "$scheme run finished: $(tail -1 "$work/$scheme.txt" | sed 's/.*run finished/run finished/')"
done
$PY - "$work" <<'PYEOF' || fail "3-D valve figures"
import csv, math, sys
work = sys.argv[1]
ok = True
for n, windows in (("weak", 15), ("strong", 4)):
    rows = list(csv.DictReader(open(f"{work}/{n}/history.csv")))
    last = rows[-1]
    left, right = math.degrees(float(last["theta_left"])), math.degrees(float(last["theta_right"]))
    its = [int(r["iterations"]) for r in rows]
    print(f"{n}: {len(rows)} windows, leaflets at {left:.4f} / {right:.4f} deg, flow {float(last['flow_rate']) * 1e6:.2f} ml/s, "
          f"{sum(its) / len(its):.2f} iterations per window")
    if len(rows) != windows: print(f"{n}: {len(rows)} windows instead of {windows}"); ok = False
    if not left >= 24.85: print(f"{n}: the left leaflet is at {left} deg"); ok = False
    if abs(left - right) > 1e-2 * (left - 24.0): print(f"{n}: leaflets differ by {left - right} deg"); ok = False
    dp = list(csv.DictReader(open(f"{work}/{n}/pressure_difference.csv")))[-1]
    if not all(math.isfinite(float(dp[k])) for k in dp): print(f"{n}: edge pressure differences not finite"); ok = False
    if n == "strong":
        if [int(r["window"]) for r in rows if r["converged"] != "1"]: print("strong: unconverged windows"); ok = False
        refused = open(f"{work}/{n}/coupler.log").read().count("the fluid could not take iterate")
        print(f"strong: {refused} iterates refused by the fluid")
        if refused < 1: print("strong: no iterate refused (the step-back path is not covered)"); ok = False
        if "FSI_FAULT: the kinematics of window 2, iteration 1 are refused" not in open(f"{work}/{n}/fluid.log").read():
            print("strong: the fluid did not refuse window 2's iterate 1"); ok = False
        continue
    if not left > 25.0: print(f"weak: the left leaflet is at {left} deg"); ok = False
    remeshes = list(csv.DictReader(open(f"{work}/{n}/remesh.csv")))
    if not remeshes: print(f"{n}: no remesh"); ok = False
    for r in remeshes:
        cells = int(r["cells_after"])
        print(f"{n}: remesh at {float(r['time']) * 1e3:.3f} ms, {float(r['left_deg']):.3f} / {float(r['right_deg']):.3f} deg: "
              f"{r['cells_before']} -> {cells} cells, max non-orthogonality {float(r['max_non_orthogonality_after']):.1f} deg, "
              f"divergence {float(r['divergence_after']):.1e}, {float(r['mesh_seconds']):.1f} s meshing")
        if not 60000 < cells < 200000: print(f"{n}: {cells} cells after the remesh (the slot block is not used)"); ok = False
        if not float(r["divergence_after"]) < 1e-9: print(f"{n}: face fluxes not divergence-free after the remesh"); ok = False
sys.exit(0 if ok else 1)
PYEOF
pass "3-D valve: weak coupling through remeshes near the closed stop, strong converging from an impulsive start"
echo "$checks passed, 0 failed"
