#!/usr/bin/env python3
"""Writes pressure.csv: the transvalvular pressure difference (ventricle minus aorta, Pa) of one
systolic ejection at 72 bpm and 2 l/min, built from what the study reports (its measured
waveform is not published as numbers):

  * the drop rises throughout the opening (about 46 ms) up to 570 Pa, with zero slope at the
    start (quiescent fluid) and at full opening: 570 sin^2(pi t / (2 T_o)), T_o = 46 ms;
  * at full opening the flow is at its peak, 213 ml/s, where the steady-flow drop is 542 Pa:
    the quasi-steady flow of the table is Q = 213 ml/s * sqrt(dp / 542 Pa);
  * after the opening the drop falls as 570 cos^2(pi (t - T_o) / (2 T_d)) to zero at the end of
    ejection; T_d is set so that the quasi-steady flow ejects the stroke volume 2 l/min / 72 bpm
    = 27.8 ml (the opening phase with its flow taken to rise linearly to 213 ml/s: 4.9 ml).

With --leakage P T, the table starts with a leakage phase of T seconds before the ejection: the
closed valve under a back pressure of P Pa (P < 0, aorta above the ventricle) for T - 2 ms, a
linear ramp to zero over the last 2 ms, then the ejection's table shifted by T; the fluid leaks
back through the closed valve's gaps when the ejection starts.

usage: make_pressure.py [--leakage P T] [OUTPUT]
       (default OUTPUT: pressure.csv beside this script, pressure_leakage.csv with --leakage)
"""
import math
import os
import sys

PEAK_DROP = 570.0          # Pa, end of opening
OPENING_TIME = 0.046       # s
PEAK_FLOW = 213e-6         # m^3/s, fully open
STEADY_DROP = 542.0        # Pa at PEAK_FLOW in steady flow
STROKE_VOLUME = 2e-3 / 72  # m^3 (2 l/min at 72 bpm)
STEP = 0.5e-3              # s between rows


LEAKAGE_RAMP = 2e-3        # s, from the back pressure to zero before the ejection


def main():
    args = sys.argv[1:]
    leakage = None
    if args[:1] == ["--leakage"]:
        if len(args) < 3:
            sys.exit("make_pressure.py: --leakage needs the back pressure [Pa] and the duration [s]")
        leakage = (float(args[1]), float(args[2]))
        if leakage[0] >= 0 or leakage[1] <= LEAKAGE_RAMP:
            sys.exit(f"make_pressure.py: --leakage {args[1]} {args[2]}: the back pressure must be negative and "
                     f"the duration longer than the {LEAKAGE_RAMP * 1e3:.0f} ms ramp")
        args = args[3:]
    name = "pressure_leakage.csv" if leakage else "pressure.csv"
    out = args[0] if args else os.path.join(os.path.dirname(os.path.abspath(__file__)), name)
    shift = leakage[1] if leakage else 0.0
    opening_volume = 0.5 * PEAK_FLOW * OPENING_TIME
    # quasi-steady flow after the opening: Q = Qmax cos(psi), Qmax = 213 sqrt(570/542) ml/s,
    # volume Qmax * 2 T_d / pi
    q_max = PEAK_FLOW * math.sqrt(PEAK_DROP / STEADY_DROP)
    decay_time = math.pi * (STROKE_VOLUME - opening_volume) / (2 * q_max)
    end = OPENING_TIME + decay_time
    rows = int(math.floor(end / STEP - 1e-9))
    with open(out, "w") as f:
        f.write("# Transvalvular pressure difference (ventricle minus aorta) of one systolic ejection,\n")
        f.write("# 72 bpm, 2 l/min, built by make_pressure.py from the figures the study reports\n")
        f.write(f"# (570 Pa at the end of the {OPENING_TIME * 1e3:.0f} ms opening, 213 ml/s at 542 Pa in steady "
                f"flow, stroke volume {STROKE_VOLUME * 1e6:.1f} ml; ejection ends at {end * 1e3:.1f} ms).\n")
        f.write("# Not the measured waveform.\n")
        if leakage:
            f.write(f"# Leakage phase first: {leakage[0]:.0f} Pa for {(leakage[1] - LEAKAGE_RAMP) * 1e3:.0f} ms, a ramp "
                    f"to 0 over {LEAKAGE_RAMP * 1e3:.0f} ms; the ejection starts at {shift * 1e3:.0f} ms.\n")
        f.write("time_s,pressure_drop_Pa\n")
        if leakage:
            f.write(f"0.0000,{leakage[0]:.3f}\n{shift - LEAKAGE_RAMP:.4f},{leakage[0]:.3f}\n")
        for i in range(rows + 1):
            t = i * STEP
            if t <= OPENING_TIME:
                dp = PEAK_DROP * math.sin(math.pi * t / (2 * OPENING_TIME)) ** 2
            else:
                dp = PEAK_DROP * math.cos(math.pi * (t - OPENING_TIME) / (2 * decay_time)) ** 2
            f.write(f"{t + shift:.4f},{dp:.3f}\n")
        f.write(f"{end + shift:.6f},0.000\n")
    print(f"{out}: ejection {end * 1e3:.1f} ms, peak {PEAK_DROP:.0f} Pa at {OPENING_TIME * 1e3:.0f} ms, "
          f"quasi-steady peak flow {q_max * 1e6:.1f} ml/s")


if __name__ == "__main__":
    main()
