# gmshToFoam makes every physical group a patch of type patch: check that the mesh has exactly
# the patches inlet, outlet, walls and cylinder (no faces left in a default patch) and make walls
# and cylinder of type wall. Usage, in the OpenFOAM case folder: python3 setwalls.py
import re
import sys

path = "constant/polyMesh/boundary"
text = open(path).read()
body = text[text.index("\n(") + 2:text.rindex(")")]
patches = dict(re.findall(r"(\w+)\s*\{([^}]*)\}", body))
n_faces = {k: int(re.search(r"nFaces\s+(\d+)", v).group(1)) for k, v in patches.items()}
want = {"inlet", "outlet", "walls", "cylinder"}
extra = {k for k, n in n_faces.items() if k not in want and n > 0}
missing = want - set(patches)
if missing or extra or any(n_faces[k] == 0 for k in want):
    sys.exit(f"patches {n_faces}: missing {sorted(missing)}, unexpected {sorted(extra)}")
for k in ("walls", "cylinder"):
    new = re.sub(r"type\s+\w+;", "type            wall;", patches[k])
    new = re.sub(r"\s*physicalType\s+\w+;", "", new)
    if "inGroups" not in new:
        new = new.rstrip() + "\n        inGroups        1(wall);\n    "
    text = re.sub(r"(\n\s*" + k + r"\s*\{)[^}]*\}", lambda m, new=new: m.group(1) + new + "}", text)
open(path, "w").write(text)
print("patches " + ", ".join(f"{k} {n}" for k, n in n_faces.items()))
