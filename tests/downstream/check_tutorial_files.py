#!/usr/bin/env python3
"""Issue 16's done-when on real models: Gmsh's tutorials t1, t2, t3, t11 and geovm's
examples, meshed in 2D and (when they have volumes) 3D, at orders 1 and 2:
  - our MSH 4.1 and MSH 2.2 files number their nodes and elements continuously from 1
    (the $Nodes/$Elements headers and every tag);
  - our VTK file is titled with the script's name, as Gmsh's ("t1, Created by ..."),
    vtkCellValidator finds no invalid cell and every cell's signed volume (area
    orientation in z for the planar models' 2D meshes) is positive, from the corners
    (cells that are only non-convex are accepted: see check_vtk_file);
  - the physical names (with their dimensions and tags) are those gmsh 4.8.4 writes for
    the same script (`gmsh NAME.geo -0 -o names.msh`, run here).
Usage: check_tutorial_files.py GEOVM_BINARY TUTORIALS_DIR EXAMPLES_DIR
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_solver_files import CORNERS, FAILURES, check, family, signed_measure  # noqa: E402

# (script, directory key, dimensions to mesh, planar: its 2D mesh lies in z = 0)
MODELS = [("t1", "tut", [2], True), ("t2", "tut", [2, 3], False), ("t3", "tut", [2, 3], False),
          ("t11", "tut", [2], True), ("plate_hole", "ex", [2], True),
          ("extruded_block", "ex", [2, 3], False), ("sphere", "ex", [2, 3], False)]


def sections(path):
    """The lines of each $Section of an ASCII MSH file."""
    out, name = {}, None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line.startswith("$End"):
                name = None
            elif line.startswith("$"):
                name = line[1:]
                out[name] = []
            elif name:
                out[name].append(line)
    return out


def msh41_tags(path):
    """Node and element tags of an MSH 4.1 file, with the headers' (count, min, max)."""
    s = sections(path)
    res = {}
    for sec, per in (("Nodes", "node"), ("Elements", "element")):
        lines = s[sec]
        nb, count, lo, hi = map(int, lines[0].split())
        tags, i = [], 1
        for _ in range(nb):
            n = int(lines[i].split()[3])
            if sec == "Nodes":
                tags += [int(t) for t in lines[i + 1:i + 1 + n]]
                i += 1 + 2 * n
            else:
                tags += [int(l.split()[0]) for l in lines[i + 1:i + 1 + n]]
                i += 1 + n
        res[per] = (tags, (count, lo, hi))
    return res, physical_names(s)


def msh22_tags(path):
    s = sections(path)
    nodes = [int(l.split()[0]) for l in s["Nodes"][1:]]
    elements = [int(l.split()[0]) for l in s["Elements"][1:]]
    return {"node": (nodes, None), "element": (elements, None)}, physical_names(s)


def physical_names(s):
    return sorted(tuple(l.split(" ", 2)) for l in s.get("PhysicalNames", [])[1:])


def check_continuous(what, tags):
    for kind, (t, header) in tags.items():
        n = len(t)
        check(n > 0, f"{what}: no {kind}s")
        check(sorted(t) == list(range(1, n + 1)), f"{what}: {kind} tags are not 1..{n} "
              f"(min {min(t) if t else None}, max {max(t) if t else None})")
        if header is not None:
            check(header == (n, 1, n), f"{what}: $ header of {kind}s {header}, want ({n}, 1, {n})")


def check_vtk_file(what, path, title, dim, planar):
    import meshio
    import vtk
    with open(path) as f:
        f.readline()
        got = f.readline().strip()
    check(got == f"{title}, Created by geovm", f"{what}: VTK title {got!r}, want '{title}, Created by geovm'")
    vtk.vtkObject.GlobalWarningDisplayOff()  # the validator prints every invalid cell
    r = vtk.vtkUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    v = vtk.vtkCellValidator()
    v.SetInputData(r.GetOutput())
    v.Update()
    states = v.GetOutput().GetCellData().GetArray("ValidityState")
    # Nonconvex (16) alone is the twisted prisms of t3's rotating extrusion: gmsh 4.8.4's
    # own t3.vtk has 3740 such prisms. Any other state is a fault.
    bad = sum(1 for i in range(states.GetNumberOfTuples()) if states.GetValue(i) & ~16)
    check(bad == 0, f"{what}: vtkCellValidator finds {bad} invalid cells")
    if dim == 2 and not planar:
        return  # a curved or 3D surface has no orientation to check in z
    m = meshio.read(path)
    for c in m.cells:
        fam = family(c.type)
        if fam not in CORNERS or {"line": 1, "triangle": 2, "quad": 2}.get(fam, 3) != dim:
            continue
        # meshio's VTK reader turns linear wedges to Gmsh's orientation
        v = signed_measure(m.points, c.type, c.data, wedge_gmsh=True)
        check(v is not None and (v > 0).all(), f"{what}: {c.type}: "
              f"{int((v <= 0).sum()) if v is not None else '?'} of {len(c.data)} cells inside out")


def main():
    binary = os.path.abspath(sys.argv[1])
    dirs = {"tut": os.path.abspath(sys.argv[2]), "ex": os.path.abspath(sys.argv[3])}
    with tempfile.TemporaryDirectory(prefix="tutorial-files-") as work:
        for name, key, dims, planar in MODELS:
            geo = os.path.join(dirs[key], name + ".geo")
            ref = os.path.join(work, name + "_names.msh")
            g = subprocess.run(["gmsh", geo, "-0", "-o", ref], capture_output=True, text=True)
            check(g.returncode == 0, f"gmsh {name} -0: {g.stderr.strip()}")
            want = physical_names(sections(ref)) if g.returncode == 0 else None
            for dim in dims:
                for order in (1, 2):
                    what = f"{name} -{dim} order {order}"
                    outs = {}
                    for fmt, ext in (("msh41", "msh"), ("msh22", "msh"), ("vtk", "vtk")):
                        out = os.path.join(work, f"{name}_{dim}_{order}_{fmt}.{ext}")
                        r = subprocess.run([binary, geo, f"-{dim}", "-order", str(order),
                                            "-format", fmt, "-o", out], capture_output=True, text=True)
                        check(r.returncode == 0, f"{what} {fmt}: {r.stderr.strip()[-300:]}")
                        if r.returncode == 0:
                            outs[fmt] = out
                    if "msh41" in outs:
                        tags, names = msh41_tags(outs["msh41"])
                        check_continuous(what + " msh41", tags)
                        if want is not None:
                            check(names == want, f"{what}: physical names {names}, gmsh {want}")
                    if "msh22" in outs:
                        tags, names = msh22_tags(outs["msh22"])
                        check_continuous(what + " msh22", tags)
                        if want is not None:
                            check(names == want, f"{what} msh22: physical names {names}, gmsh {want}")
                    if "vtk" in outs:
                        check_vtk_file(what, outs["vtk"], name, dim, planar)
                    print(f"{what}: checked", flush=True)
    print(f"{len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
