#!/usr/bin/env bash
# Coupled run with the finite-volume fluid on a moving, remeshed mesh: the hinged plate of
# cases/fsi_hinged_plate (on a coarser mesh) opened from 24 to 84 deg by a starting channel flow,
# three processes through fsi-run, to its first impact on the open stop. Weak coupling (w = 0.1)
# must stay stable and strong coupling (IQN-ILS) converge in at most 5 iterations per window on
# average, although the fluid's added inertia (potential flow, (9/8) pi rho (c/2)^4 per span) is
# 7 times the plate's; the mesh is made anew at least once; both schemes must agree.
source "$(dirname "$0")/lib.sh"
cp -r "$FSI_SOURCE/cases/fsi_hinged_plate" "$work/case"
rm -rf "$work/case/output"
sed -i 's/h_plate = {[^,]*,/h_plate = {0.5e-3,/; s/h_far = {[^,]*,/h_far = {2.5e-3,/' "$work/case/plate.geo"
for scheme in weak strong; do
  run "$work/case" --out "$work/$scheme" --set coupling.scheme=$scheme > "$work/$scheme.txt" 2>&1 ||
    { tail -20 "$work/$scheme.txt"; fail "$scheme run failed"; }
  pass "$scheme run finished"
done
# the progress lines (every 5 s without a terminal) give the time left, and the remesh count once
# there was one (the last line, written at the end, has it for sure)
line=$(grep -E "^t .*left\)" "$work/strong.txt" | tail -1 || true)
[ -n "$line" ] || { grep -E "^t " "$work/strong.txt" | tail -3; fail "no progress line with the time left"; }
last=$(grep -E "run finished in .* remesh(es)? " "$work/strong.txt" || true)
[ -n "$last" ] || { tail -3 "$work/strong.txt"; fail "the last progress line does not give the remeshes"; }
pass "progress lines: $line; $last"
$PY - "$work" <<'PYEOF' || fail "hinged plate figures"
import csv, math, re, sys
work = sys.argv[1]
rho, c, span, inertia = 1060.0, 8e-3, 1e-3, 1.365e-10
added = 9 / 8 * math.pi * rho * (c / 2) ** 4 * span
def rows(name, file="history.csv"):
    with open(f"{work}/{name}/{file}") as f:
        return list(csv.DictReader(f))
ok = True
impact, remeshes = {}, {}
for n in ("weak", "strong"):
    hits = [e for e in rows(n, "events.csv") if e["stop"] == "open" and e["event"] == "impact"]
    impact[n] = float(hits[0]["time"]) if hits else None
    remeshes[n] = len(rows(n, "remesh.csv")) if __import__("os").path.exists(f"{work}/{n}/remesh.csv") else 0
strong = rows("strong")
its = [int(r["iterations"]) for r in strong]
mean = sum(its) / len(its)
print(f"added inertia / plate inertia = {added / inertia:.2f}; open stop reached at {impact['weak']} s (weak, w = 0.1) "
      f"and {impact['strong']} s (strong); {remeshes['weak']} and {remeshes['strong']} remeshes; IQN-ILS "
      f"{mean:.2f} iterations per window on average (max {max(its)}), "
      f"{sum(int(r['converged']) for r in strong)} of {len(strong)} windows converged")
if added / inertia < 1: print("the fluid's added inertia does not exceed the plate's"); ok = False
for n in ("weak", "strong"):
    if impact[n] is None: print(f"{n}: the plate did not reach the open stop"); ok = False
    if remeshes[n] < 1: print(f"{n}: no remesh"); ok = False
if not mean <= 5.0: print("strong coupling needs more than 5 iterations per window"); ok = False
if not all(r["converged"] == "1" for r in strong): print("a strong window did not converge"); ok = False
if impact["weak"] and impact["strong"] and abs(impact["weak"] - impact["strong"]) > 1e-3:
    print("weak and strong coupling disagree on the opening time"); ok = False
sys.exit(0 if ok else 1)
PYEOF
pass "hinged plate: opened to the stop with remeshes, weak stable, strong converged"
echo "$checks checks passed"
