# Fills the inlet velocity of the U template with the DFG 3D-1Z duct profile
# u = 16 Um y z (H - y)(H - z) / H^4 (Um = 0.45 m/s, H = 0.41 m) at the inlet face centres.
# Usage, in the OpenFOAM case folder (after gmshToFoam): python3 mkinlet.py U-template 0/U
import re
import sys

template, target = sys.argv[1], sys.argv[2]
mesh = "constant/polyMesh/"


def body(name):
    """The list body of an ASCII polyMesh file, comments removed."""
    s = open(mesh + name).read()
    s = s[s.index("FoamFile"):]
    s = s[s.index("}") + 1:]
    s = re.sub(r"//.*", "", s)
    return s[s.index("(") + 1:s.rindex(")")]


points = [tuple(map(float, p.split())) for p in re.findall(r"\(([^()]+)\)", body("points"))]
inlet = re.search(r"\n\s*inlet\s*\{([^}]*)\}", open(mesh + "boundary").read()).group(1)
n_faces = int(re.search(r"nFaces\s+(\d+)", inlet).group(1))
start = int(re.search(r"startFace\s+(\d+)", inlet).group(1))
faces = re.findall(r"\d+\(([^()]+)\)", body("faces"))
H, Um = 0.41, 0.45
values = []
for f in faces[start:start + n_faces]:
    ids = list(map(int, f.split()))
    x, y, z = (sum(points[i][k] for i in ids) / len(ids) for k in range(3))
    assert abs(x) < 1e-12, "an inlet face off the plane x = 0"
    values.append("(%.12g 0 0)" % (16 * Um * y * z * (H - y) * (H - z) / H**4))
inlet_value = "nonuniform List<vector>\n%d\n(\n%s\n)" % (n_faces, "\n".join(values))
open(target, "w").write(open(template).read().replace("@INLET@", inlet_value))
