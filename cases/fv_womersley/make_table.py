#!/usr/bin/env python3
"""Writes inlet_pressure.csv: p(t) = A cos(w t), A = 0.04 Pa, w = alpha^2 nu / R^2, alpha = 3."""
import math

A, nu, R, alpha = 0.04, 0.01, 0.5, 3.0
w = alpha * alpha * nu / R**2
period = 2 * math.pi / w
with open("inlet_pressure.csv", "w") as f:
    f.write("time,pressure\n")
    for i in range(2001):
        t = period * i / 2000
        f.write(f"{t:.10g},{A * math.cos(w * t):.10g}\n")
