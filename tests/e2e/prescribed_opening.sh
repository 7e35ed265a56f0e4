#!/usr/bin/env bash
# The three processes over DDS with a constant prescribed moment reproduce the closed-form
# opening of the structure, for strong and for weak coupling.
source "$(dirname "$0")/lib.sh"
case_dir="$FSI_SOURCE/cases/prescribed_opening"
run "$case_dir" --out "$work/strong" > "$work/strong.txt" 2>&1 || { cat "$work/strong.txt"; fail "strong run failed"; }
run "$case_dir" --out "$work/weak" --set coupling.scheme=weak --set coupling.w=1 > "$work/weak.txt" 2>&1 \
  || { cat "$work/weak.txt"; fail "weak run failed"; }
$PY - "$work" <<'PYEOF' || fail "history does not match the closed form"
import csv, math, sys
work = sys.argv[1]
I, M = 9.51e-9, 1.0e-4
th0, th1 = math.radians(24), math.radians(84)
dt = 1e-4
T = math.sqrt(2 * I * (th1 - th0) / M)
def rows(name):
    with open(f"{work}/{name}/history.csv") as f:
        return list(csv.DictReader(f))
def events(name):
    with open(f"{work}/{name}/events.csv") as f:
        return list(csv.DictReader(f))
ok = True
# Strong: closed form to round-off while free, open stop hit at T.
for r in rows("strong"):
    t = float(r["time"])
    for b in ("left", "right"):
        th = float(r["theta_" + b])
        expect = min(th0 + M * t * t / (2 * I), th1)
        if abs(th - expect) > 1e-9:
            print(f"strong: t={t} {b}: theta {th} expected {expect}"); ok = False; break
ev = [e for e in events("strong") if e["event"] == "impact" and e["stop"] == "open"]
if len(ev) != 2 or any(abs(float(e["time"]) - T) > 1e-9 for e in ev):
    print("strong: open-stop impacts", ev, "expected at", T); ok = False
print(f"strong: opening time {float(ev[0]['time'])*1e3:.6f} ms, closed form {T*1e3:.6f} ms")
# Weak, w = 1: the moment arrives one window late as a ramp: exact theta = th0 + M (t - 1.5 dt)^2 / 2I + M dt^2 / 24 I.
worst = 0.0
for r in rows("weak"):
    t = float(r["time"])
    if t < 2 * dt - 1e-12: continue
    th = float(r["theta_left"])
    # Newmark's average acceleration adds exactly (M/I) dt^2/12 in the ramp window, exact after it.
    expect = th0 + M * (t - 1.5 * dt) ** 2 / (2 * I) + M * dt * dt / (8 * I)
    if expect >= th1: break
    worst = max(worst, abs(th - expect))
if worst > 1e-11:
    print("weak: deviation from the delayed closed form", worst); ok = False
ew = [e for e in events("weak") if e["event"] == "impact" and e["stop"] == "open"]
Tw = 1.5 * dt + math.sqrt(2 * I * (th1 - th0 - M * dt * dt / (8 * I)) / M)
if not ew or abs(float(ew[0]["time"]) - Tw) > 1e-9:
    print("weak: impact", ew, "expected", Tw); ok = False
print(f"weak: max deviation {worst:.3e} rad, opening {float(ew[0]['time'])*1e3:.5f} ms vs {Tw*1e3:.5f} ms")
sys.exit(0 if ok else 1)
PYEOF
pass "prescribed moment: closed-form opening for strong and weak coupling"
echo "$checks passed, 0 failed"
