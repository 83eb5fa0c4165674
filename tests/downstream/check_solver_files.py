#!/usr/bin/env python3
"""Downstream checks of geovm's mesh files, read by the programs users feed them to.

For models made of each element family (tetrahedra, hexahedra, prisms, pyramids,
triangles and quadrangles) at orders 1 and 2 (complete and incomplete), geovm writes
MSH 4.1, MSH 2.2, VTK, SU2, Abaqus INP, Medit, UNV and Nastran BDF files, then:
  - meshio reads every format it knows (MSH, VTK, SU2, INP, Medit) and finds the same
    nodes, cell types and counts as in the MSH file, the group names made valid for the
    format (INP: spaces become '_');
  - from each file, every cell's signed volume (or its area's orientation in z) is
    computed in the format's own node convention and must be positive, summing to the
    model's volume (area); second-order cells must have each edge node at the middle of
    the edge the format's convention puts it on (the models are straight-sided);
  - VTK (python3-vtk9) reads the VTK files: vtkCellValidator finds no invalid cell and
    vtkIntegrateAttributes gives the model's volume (area);
  - Gmsh's Python API (python3-gmsh) reads the MSH, UNV and BDF files back with the same
    physical groups (names and dimensions) and element counts.
Usage: check_solver_files.py GEOVM_BINARY  (exit status 1 on any failure)
"""
import os
import subprocess
import sys
import tempfile

import numpy as np

FAILURES = []


def check(cond, what):
    if not cond:
        FAILURES.append(what)
        print("FAIL:", what)


# The models: (name, script, dimension, exact volume or area). Straight-sided, so that
# second-order nodes lie at the middle of their edges.
BOX = """
Point(1) = {0,0,0,lc}; Point(2) = {2,0,0,lc}; Point(3) = {2,1,0,lc}; Point(4) = {0,1,0,lc};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
"""
MODELS = [
    ("tets", "lc = 0.4;" + BOX + """
e[] = Extrude {0,0,0.5} { Surface{1}; };
Physical Volume("solid part") = {e[1]};
Physical Surface("the bottom") = {-1};
Physical Surface(12) = {e[0]};
""", 3, 1.0),
    ("hexes", "lc = 0.5;" + BOX + """
Transfinite Surface{1}; Recombine Surface{1};
e[] = Extrude {0,0,0.5} { Surface{1}; Layers{2}; Recombine; };
Physical Volume("solid part") = {e[1]};
Physical Surface("the bottom") = {1};
""", 3, 1.0),
    ("prisms", "lc = 0.5;" + BOX + """
e[] = Extrude {0,0,0.5} { Surface{1}; Layers{2}; Recombine; };
Physical Volume("solid part") = {e[1]};
Physical Surface("the bottom") = {1};
""", 3, 1.0),
    ("pyramids", "lc = 0.5;" + BOX + """
Transfinite Surface{1}; Recombine Surface{1};
e[] = Extrude {0,0,0.5} { Surface{1}; };
Physical Volume("solid part") = {e[1]};
Physical Surface("the bottom") = {1};
""", 3, 1.0),
    ("tris", "lc = 0.3;" + BOX + """
Physical Surface("my plate") = {1};
Physical Curve("in let") = {-4};
Physical Curve(7) = {2};
""", 2, 2.0),
    ("quads", "lc = 0.3;" + BOX + """
Recombine Surface{1};
Physical Surface("my plate") = {1};
Physical Curve("in let") = {4};
""", 2, 2.0),
]
# (name, geovm options, Mesh.SecondOrderIncomplete: 8-node quadrangles, 20-node hexahedra...)
ORDERS = [("o1", [], False), ("o2", ["-order", "2"], False), ("s2", ["-order", "2"], True)]

# Edge nodes of second-order cells, in VTK's (and meshio's) convention: pairs of corners.
EDGES = {
    "line3": [(0, 1)],
    "triangle6": [(0, 1), (1, 2), (2, 0)],
    "quad8": [(0, 1), (1, 2), (2, 3), (3, 0)],
    "quad9": [(0, 1), (1, 2), (2, 3), (3, 0)],
    "tetra10": [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)],
    "hexahedron20": [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4),
                     (0, 4), (1, 5), (2, 6), (3, 7)],
    "hexahedron27": [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4),
                     (0, 4), (1, 5), (2, 6), (3, 7)],
    "wedge15": [(0, 1), (1, 2), (2, 0), (3, 4), (4, 5), (5, 3), (0, 3), (1, 4), (2, 5)],
    "wedge18": [(0, 1), (1, 2), (2, 0), (3, 4), (4, 5), (5, 3), (0, 3), (1, 4), (2, 5)],
    "pyramid13": [(0, 1), (1, 2), (2, 3), (3, 0), (0, 4), (1, 4), (2, 4), (3, 4)],
}
CORNERS = {"line": 2, "triangle": 3, "quad": 4, "tetra": 4, "hexahedron": 8, "wedge": 6,
           "pyramid": 5}


def family(cell_type):
    return cell_type.rstrip("0123456789")


def tet_volume(p, a, b, c, d):
    return np.einsum("ij,ij->i", np.cross(p[b] - p[a], p[c] - p[a]), p[d] - p[a]) / 6.0


def signed_measure(points, cell_type, conn, wedge_gmsh=False):
    """Each cell's signed volume (3D) or z-oriented area (2D) from its corners, in VTK's
    convention (wedge_gmsh: the first triangle wound Gmsh's way, as Abaqus's C3D6)."""
    p = np.asarray(points, dtype=float)
    if p.shape[1] == 2:
        p = np.hstack([p, np.zeros((len(p), 1))])
    c = np.asarray(conn)
    fam = family(cell_type)
    if fam == "triangle":
        return np.cross(p[c[:, 1]] - p[c[:, 0]], p[c[:, 2]] - p[c[:, 0]])[:, 2] / 2
    if fam == "quad":
        return np.cross(p[c[:, 2]] - p[c[:, 0]], p[c[:, 3]] - p[c[:, 1]])[:, 2] / 2
    if fam == "tetra":
        return tet_volume(p, c[:, 0], c[:, 1], c[:, 2], c[:, 3])
    if fam == "pyramid":  # base 0-1-2-3 counter-clockwise seen from the apex 4
        return (tet_volume(p, c[:, 0], c[:, 1], c[:, 2], c[:, 4]) +
                tet_volume(p, c[:, 0], c[:, 2], c[:, 3], c[:, 4]))
    if fam == "wedge":
        w = c[:, [0, 1, 2, 3, 4, 5]] if wedge_gmsh else c[:, [0, 2, 1, 3, 5, 4]]
        # Gmsh's order: 0-1-2 counter-clockwise seen from 3-4-5; three tetrahedra
        return (tet_volume(p, w[:, 0], w[:, 1], w[:, 2], w[:, 3]) +
                tet_volume(p, w[:, 1], w[:, 2], w[:, 3], w[:, 4]) +
                tet_volume(p, w[:, 2], w[:, 3], w[:, 4], w[:, 5]))
    if fam == "hexahedron":  # bottom 0-1-2-3 counter-clockwise seen from the top 4-5-6-7
        v = 0
        for t in [(0, 1, 3, 4), (1, 2, 3, 6), (1, 6, 3, 4), (1, 5, 6, 4), (3, 6, 7, 4)]:
            v = v + tet_volume(p, *(c[:, i] for i in t))
        return v
    return None


def check_cells(tag, points, cells, dim, measure, wedge_gmsh=False):
    """Signed measures positive and summing to the model's; edge nodes at edge middles."""
    total = 0.0
    p = np.asarray(points, dtype=float)
    for cell_type, conn in cells:
        fam = family(cell_type)
        if fam not in CORNERS or {"line": 1, "triangle": 2, "quad": 2}.get(fam, 3) != dim:
            continue
        conn = np.asarray(conn)
        m = signed_measure(p, cell_type, conn, wedge_gmsh and fam == "wedge")
        check(m is not None and (m > 0).all(),
              f"{tag}: {cell_type}: {int((m <= 0).sum()) if m is not None else '?'} of {len(conn)} cells inside out")
        total += float(m.sum()) if m is not None else 0
        for k, (a, b) in enumerate(EDGES.get(cell_type, [])):
            mid = (p[conn[:, a], :3] + p[conn[:, b], :3]) / 2
            off = np.abs(p[conn[:, CORNERS[fam] + k], :3] - mid).max()
            check(off < 1e-9, f"{tag}: {cell_type}: node {CORNERS[fam] + k} is not on edge {a}-{b} ({off:g})")
    if measure is not None:
        check(abs(total - measure) < 1e-9 * max(1, measure), f"{tag}: measure {total} != {measure}")


# Element types a format has no element for (Gmsh writes them anyway, with another
# type's name, which no reader takes): geovm refuses them with a clear error.
NO_ELEMENT = {"unv": {7, 10, 12, 13, 14, 19}, "inp": {13, 14, 19}, "vtk": {14},
              "medit": {12, 13, 14, 16, 17, 18, 19}}


def run_geovm(binary, workdir, name, script, dim, opts, incomplete, out, fmt=""):
    geo = os.path.join(workdir, name + ".geo")
    with open(geo, "w") as f:
        f.write(script + ("Mesh.SecondOrderIncomplete = 1;\n" if incomplete else ""))
    r = subprocess.run([binary, geo, f"-{dim}"] + opts + ["-o", out], cwd=workdir,
                       capture_output=True, text=True)
    refused = [t for t in NO_ELEMENT.get(fmt, ()) if f"elements of type {t} (" in r.stderr]
    if r.returncode != 0 and refused and "cannot be saved in" in r.stderr:
        print(f"note: {name} {' '.join(opts)} {fmt}: {r.stderr.strip()}")
        return False
    check(r.returncode == 0, f"geovm {name} {' '.join(opts)} -o {os.path.basename(out)}: {r.stderr.strip()}")
    return r.returncode == 0


def check_meshio(tag, files, dim, measure, names, linear):
    import meshio
    def type_counts(m):
        counts = {}
        for c in m.cells:
            counts[c.type] = counts.get(c.type, 0) + len(c.data)
        return counts
    try:
        ref = meshio.read(files["msh"])
    except BaseException as e:  # meshio 5.0 cannot make a wedge15 block (its own KeyError)
        print(f"note: {tag}: meshio cannot read the MSH file: {e!r}")
        return
    ref_counts = type_counts(ref)
    # meshio keeps Gmsh's prism orientation and leaves 18-node prisms in Gmsh's order
    check_cells(tag + " msh", ref.points, [(c.type, c.data) for c in ref.cells if c.type != "wedge18"],
                dim, measure if "wedge18" not in ref_counts else None, wedge_gmsh=True)
    for fmt, path in files.items():
        if fmt in ("msh", "unv", "bdf", "msh22") or path is None:
            continue
        what = f"{tag} {fmt}"
        try:
            m = meshio.read(path)
        except BaseException as e:  # meshio's own limits: its Abaqus reader has no CPS6,
            # CPS8, M3D9 or C3D5, its Medit reader no P2 sections
            check(fmt in ("inp", "medit") and not linear, f"{what}: meshio cannot read it: {e!r}")
            print(f"note: {what}: meshio cannot read it")
            continue
        counts = type_counts(m)
        check(len(m.points) == len(ref.points), f"{what}: {len(m.points)} nodes, msh {len(ref.points)}")
        if fmt == "su2":  # SU2: the model's dimension, markers of the one below
            top = {t: n for t, n in ref_counts.items() if family(t) in CORNERS and
                   {"line": 1, "triangle": 2, "quad": 2}.get(family(t), 3) == dim}
            for t, n in top.items():
                check(counts.get(t, 0) >= n, f"{what}: {counts.get(t, 0)} {t}, msh {n}")
        else:
            for t, n in ref_counts.items():
                if t == "vertex" and fmt in ("inp", "medit"):
                    continue  # no point elements in Abaqus and Medit files
                check(counts.get(t) == n, f"{what}: {counts.get(t)} {t}, msh {n}")
        # meshio's VTK reader turns linear wedges to Gmsh's orientation (its SU2 reader
        # does not), quadratic ones are written so; Abaqus keeps Gmsh's prism orientation (C3D6 and C3D15), and so
        # does our Medit writer (Gmsh writes no prisms there)
        check_cells(what, m.points, [(c.type, c.data) for c in m.cells], dim, measure,
                    wedge_gmsh=fmt in ("inp", "medit", "vtk"))
        if fmt == "inp":
            for n in names:
                check(n.replace(" ", "_") in m.cell_sets, f"{what}: no ELSET {n.replace(' ', '_')}: {list(m.cell_sets)}")


def check_vtk(tag, path, measure):
    import vtk
    r = vtk.vtkUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    grid = r.GetOutput()
    v = vtk.vtkCellValidator()
    v.SetInputData(grid)
    v.Update()
    states = v.GetOutput().GetCellData().GetArray("ValidityState")
    bad = [i for i in range(states.GetNumberOfTuples()) if states.GetValue(i) != 0]
    check(not bad, f"{tag} vtk: {len(bad)} invalid cells (first: cell {bad[:1]}, type "
                   f"{grid.GetCellType(bad[0]) if bad else ''}, state {states.GetValue(bad[0]) if bad else ''})")
    types = {grid.GetCellType(i) for i in range(grid.GetNumberOfCells())}
    if types & {26, 29, 32}:  # VTK 9.1 skips 27-node hexahedra; for quadratic wedges its
        # validator and its integration disagree on the orientation (we keep the
        # validator's, which is Gmsh's)
        print(f"note: {tag} vtk: VTK 9.1 does not integrate these cells ({sorted(types)})")
        return
    integ = vtk.vtkIntegrateAttributes()
    integ.SetInputData(grid)
    integ.Update()
    cd = integ.GetOutput().GetCellData()
    key = "Volume" if cd.GetArray("Volume") is not None else "Area"
    got = cd.GetArray(key).GetValue(0)
    check(abs(got - measure) < 1e-6 * measure, f"{tag} vtk: integrated {key} {got} != {measure}")


def gmsh_groups(path):
    import gmsh
    gmsh.initialize(["gmsh", "-v", "0"])
    try:
        gmsh.open(path)
        groups = sorted((d, t, gmsh.model.getPhysicalName(d, t)) for d, t in gmsh.model.getPhysicalGroups())
        types, tags, _ = gmsh.model.mesh.getElements()
        counts = {int(t): len(e) for t, e in zip(types, tags)}
        return groups, counts
    finally:
        gmsh.finalize()


def check_gmsh(tag, files):
    ref_groups, ref_counts = gmsh_groups(files["msh"])
    check(ref_groups, f"{tag}: gmsh finds no physical group in our MSH file")
    g22, c22 = gmsh_groups(files["msh22"])
    check(g22 == ref_groups, f"{tag} msh22: groups {g22} != {ref_groups}")
    check(c22 == ref_counts, f"{tag} msh22: elements {c22} != {ref_counts}")
    if files.get("unv"):
        gu, cu = gmsh_groups(files["unv"])
        # UNV names groups as Gmsh does: '_' for spaces, PhysicalSurface12 for no name
        kinds = ["Line", "Line", "Surface", "Volume"]
        want = sorted(n.replace(" ", "_") if n else f"Physical{kinds[d]}{t}" for d, t, n in ref_groups)
        check(sorted(n for _, _, n in gu) == want, f"{tag} unv: groups {gu} != {want}")
        check({t: n for t, n in cu.items() if t != 15} == {t: n for t, n in ref_counts.items() if t != 15},
              f"{tag} unv: elements {cu} != {ref_counts}")
    if files.get("bdf"):
        _, cb = gmsh_groups(files["bdf"])
        check({t: n for t, n in cb.items() if t != 15} == {t: n for t, n in ref_counts.items() if t != 15},
              f"{tag} bdf: elements {cb} != {ref_counts}")


def main():
    binary = os.path.abspath(sys.argv[1])
    with tempfile.TemporaryDirectory(prefix="downstream-") as work:
        for name, script, dim, measure in MODELS:
            names = [l.split('"')[1] for l in script.splitlines() if l.startswith("Physical") and '"' in l]
            for order, opts, incomplete in ORDERS:
                tag = f"{name} {order}"
                files = {}
                for fmt, ext, more in [("msh", "msh", []), ("msh22", "msh", ["-format", "msh22"]),
                                       ("vtk", "vtk", []), ("su2", "su2", []), ("inp", "inp", []),
                                       ("medit", "mesh", []), ("unv", "unv", []), ("bdf", "bdf", [])]:
                    if fmt == "su2" and order != "o1":
                        continue  # SU2 meshes are linear
                    if fmt == "bdf" and order != "o1":
                        continue  # Gmsh reads linear BDF cards only
                    out = os.path.join(work, f"{name}_{order}_{fmt}.{ext}")
                    if run_geovm(binary, work, name, script, dim, opts + more, incomplete, out, fmt):
                        files[fmt] = out
                if "msh" not in files or "msh22" not in files:
                    continue
                check_meshio(tag, files, dim, measure, names, order == "o1" and name != "pyramids")
                if "vtk" in files:
                    check_vtk(tag, files["vtk"], measure)
                check_gmsh(tag, files)
    print(f"{len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
