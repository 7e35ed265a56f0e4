# Stops a running simpleFoam once the drag and lift coefficients are steady: over the last 100
# iterations c_D and c_L stay within 1e-5 relative of their newest values (mode "centred": c_L
# within 1e-7 absolute, the lift being about 0). It then sets stopAt writeNow in
# system/controlDict, which simpleFoam re-reads. Runs in the case folder next to simpleFoam and
# ends when the file "solver.done" appears.
# Usage: python3 monitor.py rel|centred
import os
import re
import sys
import time

force_file = "postProcessing/forces1/0/force.dat"
K = 2 / (0.2**2 * 0.1 * 0.41)   # 2 / (rho U^2 D H)


def rows():
    """The rows of force.dat: iteration, total, pressure and viscous force (x, y, z each)."""
    out = []
    try:
        for line in open(force_file):
            if line.startswith("#"):
                continue
            n = [float(x) for x in re.findall(r"[-+0-9.eE]+", line)]
            if len(n) == 10:
                out.append(n)
    except FileNotFoundError:
        pass
    return out


def steady(window, mode):
    """The rows of force.dat over the last 100 iterations (101 rows, the newest last) meet the
    criterion: no c_D or c_L in them is farther from the newest value than the tolerance."""
    cd, cl = K * window[-1][1], K * window[-1][2]
    tol_d = 1e-5 * abs(cd)
    tol_l = 1e-7 if mode == "centred" else 1e-5 * abs(cl)
    return all(abs(K * r[1] - cd) < tol_d and abs(K * r[2] - cl) < tol_l for r in window)


if __name__ == "__main__":
    mode = sys.argv[1]
    while not os.path.exists("solver.done"):
        time.sleep(1)
        r = rows()
        if len(r) > 100 and steady(r[-101:], mode):
            s = open("system/controlDict").read().replace("stopAt endTime;", "stopAt writeNow;")
            open("system/controlDict.new", "w").write(s)
            os.replace("system/controlDict.new", "system/controlDict")  # never half-written when read
            print("criterion met at iteration", int(r[-1][0]))
            break
