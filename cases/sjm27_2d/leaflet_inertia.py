#!/usr/bin/env python3
"""Moment of inertia of one SJM 27 HP leaflet about its hinge axis, from the parameters of
valve2d.geo (its DefineConstant defaults, overridden by name=value arguments), compared with
the study's 9.51e-9 kg m^2 (pyrolytic carbon, 2000 kg/m^3).

The leaflet is the flat plate of the geometry scripts: thickness t on the hinge axis at
(x, y) = (0, yh); a point at s along the plate (s > 0 towards the rim) and n across it lies at
y = yh + s cos(th) - n sin(th) for the leaflet angle th. The plate is cut at y = g/2 in the closed
position (the central edge) and, across the span z, it fits the housing cylinder of radius
R - clearance both closed and open: z^2 + y^2 <= (R - clearance)^2 at th = closed and th = open
(the rim is the closed-position intersection with that cylinder, the corners by the central edge
are cut so that the open leaflet clears the housing), and its ends are flat, |z| <= z_end, just
inside the span of the central edge (as ../sjm27_3d/valve3d.geo builds it). In the mid-section
z = 0 this is the leaflet section of valve2d.geo. I = rho * integral of (s^2 + n^2) dV.

usage: leaflet_inertia.py [name=value ...]   (SI units, as in valve2d.geo)
"""
import math
import os
import re
import sys

STUDY_INERTIA = 9.51e-9  # kg m^2
DENSITY = 2000.0          # kg/m^3


def geo_defaults(path):
    """DefineConstant defaults (name -> number) of a gmsh script."""
    text = open(path).read()
    return {m.group(1): float(m.group(2))
            for m in re.finditer(r"(\w+)\s*=\s*\{\s*([-+0-9.eE]+)\s*,\s*Name", text)}


def leaflet(p, ns=4000, nn=16):
    """Volume [m^3], second and first moments about the hinge axis [m^5, m^4] of one leaflet, and
    the second and first moments of its section at z = 0 per unit span [m^4, m^3]."""
    R = p["housing_diameter"] / 2
    t, g, yh = p["leaflet_thickness"], p["leaflet_gap"], p["hinge_offset"]
    thc, tho = math.radians(p["angle_closed_deg"]), math.radians(p["angle_open_deg"])
    if p["leaflet_chord"] > 0:
        clearance = R - g / 2 - p["leaflet_chord"] * math.cos(thc)
    else:
        clearance = p["leaflet_clearance"]
    rc = R - clearance
    s_central = (g / 2 - yh - t / 2 * math.sin(thc)) / math.cos(thc)
    y_open = yh + s_central * math.cos(tho) + t / 2 * math.sin(tho)
    z_end = math.sqrt(rc * rc - y_open * y_open) - p["leaflet_end_clearance"]
    s_lo = (g / 2 - yh - t) / math.cos(thc)
    s_hi = (rc - yh + t) / math.cos(thc)
    ds, dn = (s_hi - s_lo) / ns, t / nn
    volume = second = first = section_second = section_first = 0.0
    for j in range(nn):
        n = -t / 2 + (j + 0.5) * dn
        for i in range(ns):
            s = s_lo + (i + 0.5) * ds
            y_closed = yh + s * math.cos(thc) - n * math.sin(thc)
            y_open = yh + s * math.cos(tho) - n * math.sin(tho)
            y = max(abs(y_closed), abs(y_open))
            if y_closed < g / 2 or y >= rc:
                continue
            dv = 2 * min(math.sqrt(rc * rc - y * y), z_end) * ds * dn
            volume += dv
            second += (s * s + n * n) * dv
            first += s * dv
            section_second += (s * s + n * n) * ds * dn
            section_first += s * ds * dn
    return volume, second, first, section_second, section_first, clearance


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = geo_defaults(os.path.join(here, "valve2d.geo"))
    # the 3-D model must build the same leaflet: its shared defaults agree with the section's
    p3 = geo_defaults(os.path.join(here, "..", "sjm27_3d", "valve3d.geo"))
    differ = [n for n in p if n in p3 and not n.startswith("mesh_") and n != "gap_cells" and p3[n] != p[n]]
    if differ:
        sys.exit("leaflet_inertia.py: valve2d.geo and ../sjm27_3d/valve3d.geo differ in " + ", ".join(differ))
    p["leaflet_end_clearance"] = p3["leaflet_end_clearance"]  # the flat ends exist in 3-D only
    for arg in sys.argv[1:]:
        name, _, value = arg.partition("=")
        if name not in p or not value:
            sys.exit(f"leaflet_inertia.py: {arg}: expected name=value with a parameter of valve2d.geo "
                     f"({', '.join(sorted(p))})")
        p[name] = float(value)
    volume, second, first, section_second, section_first, clearance = leaflet(p)
    inertia = DENSITY * second
    # The slab's strip gets the inertia that gives it the 3-D leaflet's angular acceleration under
    # a uniform pressure difference: I_slab / (slab first moment) = I / (leaflet first moment).
    slab = p["slab_thickness"]
    slab_inertia = STUDY_INERTIA * slab * section_first / first
    print(f"leaflet: thickness {p['leaflet_thickness'] * 1e3:.3f} mm, hinge offset {p['hinge_offset'] * 1e3:.3f} mm, "
          f"clearance {clearance * 1e3:.3f} mm")
    print(f"volume {volume * 1e9:.2f} mm^3, mass {DENSITY * volume * 1e3:.4f} g")
    print(f"inertia about the hinge axis {inertia:.4e} kg m^2 (study {STUDY_INERTIA:.3e}, "
          f"{100 * (inertia / STUDY_INERTIA - 1):+.1f} %)")
    print(f"slab of {slab * 1e3:g} mm (sjm27_2d): inertia {slab_inertia:.4e} kg m^2 from the study's I and the first "
          f"moments (section {section_first * slab:.4e} m^4, leaflet {first:.4e} m^4); the strip's own "
          f"{DENSITY * slab * section_second:.4e}")
    return 0 if abs(inertia / STUDY_INERTIA - 1) <= 0.10 else 1


if __name__ == "__main__":
    sys.exit(main())
