#!/usr/bin/env python3
"""Issue 24's done-when for mesh partitioning (geovm -part N, PartitionMesh), on a 2D and
a 3D mesh written by geovm:

- gmsh 4.8.4 (its Python API, python3-gmsh) reads geovm's partitioned MSH 4.1 (ASCII and
  binary) and 2.2 files, and finds the same partitions, entities (tags, parents,
  partitions, physicals, boundaries) and elements as in the file gmsh 4.8.4 writes with
  its own `-part N` from the same mesh file (gmsh is run here for the reference);
- every element of the mesh is in exactly one part; the part sizes are within METIS's
  imbalance; the boundaries between parts are exactly the faces (3D) or edges (2D)
  shared by elements of two parts; ghost cells are exactly the elements of other parts
  that share a node with the part; the parents' physical groups are kept;
- meshio reads the files; geovm reads its partitioned file back (the same file again),
  and turns the partition tags of a MSH 2.2 file into partitioned entities as gmsh does;
- -part 0, more parts than elements, and an empty mesh are errors and write nothing;
- Mesh.PartitionSplitMeshFiles writes name_1.msh ... that gmsh reads.
Usage: check_partition.py GEOVM
data/square.msh and data/box.msh are geovm's meshes of SQUARE (-2) and BOX (-3) below.
"""
import itertools
import os
import shutil
import subprocess
import sys
import tempfile

import gmsh
import meshio

GEOVM = sys.argv[1]
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(cmd, cwd, ok=True):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if ok and p.returncode != 0:
        print(p.stdout, p.stderr)
        raise SystemExit(f"command failed: {' '.join(cmd)}")
    return p


SQUARE = """
Point(1)={0,0,0,0.1}; Point(2)={1,0,0,0.1}; Point(3)={1,1,0,0.1}; Point(4)={0,1,0,0.1};
Point(5)={2,0,0,0.1}; Point(6)={2,1,0,0.1};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1}; Line(5)={2,5}; Line(6)={5,6}; Line(7)={6,3};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1}; Curve Loop(2)={5,6,7,-2}; Plane Surface(2)={2};
Physical Surface("left")={1}; Physical Surface("right")={2}; Physical Curve("bottom")={1,5};
"""

BOX = """
Point(1)={0,0,0,0.3}; Point(2)={1,0,0,0.3}; Point(3)={1,1,0,0.3}; Point(4)={0,1,0,0.3};
Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};
Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};
Extrude {0,0,1} { Surface{1}; }
Physical Volume("solid")={1}; Physical Surface("bottom")={1}; Physical Surface("top")={26};
"""


def structure(path):
    """What gmsh's reader finds in a file: the number of partitions and, by entity, its
    type, partitions, parent, physicals, boundary, elements (tag -> nodes), ghosts."""
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(path)
    out = {}
    parts = set()
    for d, t in gmsh.model.getEntities():
        p = list(gmsh.model.getPartitions(d, t))
        parts.update(p)
        bnd = []
        if d > 0:
            bnd = [b[1] for b in gmsh.model.getBoundary([(d, t)], oriented=True, recursive=False)]
        types, tags, nodes = gmsh.model.mesh.getElements(d, t)
        elems = {}
        for ty, tg, nd in zip(types, tags, nodes):
            n = len(nd) // len(tg) if len(tg) else 0
            for i, e in enumerate(tg):
                elems[int(e)] = (int(ty), tuple(int(x) for x in nd[i * n:(i + 1) * n]))
        ghosts = []
        if d == gmsh.model.getDimension() and gmsh.model.getType(d, t).startswith("Ghost"):
            g, o = gmsh.model.mesh.getGhostElements(d, t)
            ghosts = sorted(zip((int(x) for x in g), (int(x) for x in o)))
        out[(d, t)] = dict(type=gmsh.model.getType(d, t), partitions=p,
                           parent=gmsh.model.getParent(d, t),
                           physicals=sorted(gmsh.model.getPhysicalGroupsForEntity(d, t)),
                           boundary=bnd, elements=elems, ghosts=ghosts)
    gmsh.finalize()
    return len(parts), out


def compare(ours, ref, what):
    np1, e1 = ours
    np2, e2 = ref
    check(np1 == np2, f"{what}: {np1} partitions, gmsh's file has {np2}")
    check(sorted(e1) == sorted(e2), f"{what}: entities {sorted(set(e1) ^ set(e2))[:8]} differ from gmsh's")
    for k in sorted(set(e1) & set(e2)):
        for field in ("type", "partitions", "parent", "physicals", "boundary", "elements", "ghosts"):
            if e1[k][field] != e2[k][field]:
                a, b = e1[k][field], e2[k][field]
                if field == "elements":
                    a, b = sorted(a.items())[:3], sorted(b.items())[:3]
                check(False, f"{what}: entity {k} {field}: {a} vs gmsh {b}")
                break


def invariants(path, dim, nparts, original, with_ghosts):
    """The partition checked from geovm's file alone, against the unpartitioned mesh."""
    _, ents = structure(path)
    owner = {}  # element of dimension `dim` -> part
    for (d, t), e in ents.items():
        if d != dim or not e["partitions"] or e["type"].startswith("Ghost"):
            continue
        if e["parent"][0] != dim:
            continue
        for tag in e["elements"]:
            check(tag not in owner, f"{path}: element {tag} in two parts")
            owner[tag] = e["partitions"][0]
            check(len(e["partitions"]) == 1, f"{path}: entity {(d, t)} of dimension {dim} in parts {e['partitions']}")
    check(sorted(owner) == sorted(original), f"{path}: {len(owner)} elements in parts, the mesh has {len(original)}")
    sizes = [list(owner.values()).count(p) for p in range(1, nparts + 1)]
    avg = len(owner) / nparts
    check(max(sizes) <= 1.03 * avg + 1, f"{path}: part sizes {sizes} beyond METIS's 3% imbalance")
    # boundaries between parts: the sides shared by elements of two parts
    side_len = dim  # a face of a tetrahedron has 3 nodes, an edge of a triangle 2
    shared = {}
    for tag, (ty, nodes) in original.items():
        for side in itertools.combinations(nodes[:dim + 1], side_len):
            shared.setdefault(frozenset(side), set()).add(owner.get(tag))
    expected = {s for s, p in shared.items() if len(p) == 2}
    found = set()
    for (d, t), e in ents.items():
        if d == dim - 1 and e["parent"][0] == dim:
            for ty, nodes in e["elements"].values():
                found.add(frozenset(nodes))
            check(len(e["partitions"]) >= 2, f"{path}: interface {(d, t)} in parts {e['partitions']}")
    check(found == expected, f"{path}: {len(found)} interface sides, {len(expected)} shared by two parts")
    # physicals: those of the parent (Mesh.PartitionOldStyleMsh2)
    for (d, t), e in ents.items():
        if e["partitions"] and e["parent"][1] > 0:
            parent = ents.get(tuple(e["parent"]))
            check(parent is not None and e["physicals"] == parent["physicals"],
                  f"{path}: {(d, t)} physicals {e['physicals']} not its parent's")
    if not with_ghosts:
        return
    by_node = {}
    for tag, (ty, nodes) in original.items():
        for n in nodes:
            by_node.setdefault(n, set()).add(tag)
    for (d, t), e in ents.items():
        if not e["type"].startswith("Ghost"):
            continue
        p = e["partitions"][0] if e["partitions"] else None
        cells = {g for g, o in e["ghosts"]}
        mine = [tag for tag, q in owner.items() if q == p]
        near = set()
        for tag in mine:
            for n in original[tag][1]:
                near |= {x for x in by_node[n] if owner[x] != p}
        check(cells == near, f"{path}: ghost cells of part {p}: {len(cells)}, {len(near)} neighbours across")


def original_elements(path, dim):
    _, ents = structure(path)
    out = {}
    for (d, t), e in ents.items():
        if d == dim:
            out.update(e["elements"])
    return out


def meshio_cells(path):
    try:
        return sorted((c.type, len(c.data)) for c in meshio.read(path).cells)
    except Exception as e:  # noqa: BLE001 (what meshio raises is the result)
        return type(e).__name__


# From gmsh 4.8.4's `-part N -part_ghosts` on data/square.msh (3 parts) and data/box.msh
# (4 parts), geovm's meshes of SQUARE and BOX kept as files so that the numbers stay put:
# partitioned entities per dimension, those that are boundaries between parts (their
# parent is of higher dimension), elements in the file, ghost cells per ghost entity.
GMSH_COUNTS = {
    "square": ([2, 6, 4, 0], [2, 2, 0, 0], 642, [(7, 26), (8, 24), (9, 51)]),
    "box": ([1, 6, 10, 4], [1, 6, 6, 0], 1162, [(6, 154), (7, 136), (8, 129), (9, 113)]),
}


def counts(path):
    _, ents = structure(path)
    part = [k for k, e in ents.items() if e["partitions"] and not e["type"].startswith("Ghost")]
    per = [sum(1 for d, t in part if d == k) for k in range(4)]
    iface = [sum(1 for d, t in part if d == k and ents[(d, t)]["parent"][0] > k) for k in range(4)]
    elems = sum(len(e["elements"]) for e in ents.values())
    ghosts = sorted((t, len(e["ghosts"])) for (d, t), e in ents.items() if e["type"].startswith("Ghost"))
    return per, iface, elems, ghosts


def case(tmp, name, dim, nparts):
    shutil.copy(os.path.join(DATA, name + ".msh"), tmp)
    original = original_elements(os.path.join(tmp, name + ".msh"), dim)
    for flags, tag in (([], "ascii"), (["-bin"], "binary"), (["-part_ghosts"], "ghosts")):
        ours, ref = f"{name}_{tag}.msh", f"{name}_{tag}_gmsh.msh"
        run([GEOVM, name + ".msh", "-0", "-part", str(nparts)] + flags + ["-o", ours], tmp)
        run(["gmsh", name + ".msh", "-0", "-part", str(nparts)] + flags + ["-o", ref], tmp)
        compare(structure(os.path.join(tmp, ours)), structure(os.path.join(tmp, ref)), f"{name} {tag}")
        invariants(os.path.join(tmp, ours), dim, nparts, original, tag == "ghosts")
        if tag == "ghosts":
            got = counts(os.path.join(tmp, ours))
            check(got == GMSH_COUNTS[name], f"{name}: {got}, gmsh 4.8.4 wrote {GMSH_COUNTS[name]}")
        # meshio 7.0 reads a partitioned MSH 4.1 file unless it has physical groups (it
        # then fails on gmsh's own file too): it must read ours exactly as gmsh's
        mine, theirs = meshio_cells(os.path.join(tmp, ours)), meshio_cells(os.path.join(tmp, ref))
        check(mine == theirs, f"meshio on {ours}: {mine}, on gmsh's file: {theirs}")
    # the Mesh.Metis* and Mesh.Partition* options as gmsh maps them onto METIS: the same
    # file, byte for byte (12 parts: k-way, as gmsh chooses above 8)
    for n, flags in ((nparts, ["-setnumber", "Mesh.PartitionTriWeight", "2"]),
                     (nparts, ["-setnumber", "Mesh.PartitionTetWeight", "3"] +
                      [x for w in ("Tri", "Line", "Quad", "Prism", "Hex", "Pyramid")
                       for x in ("-setnumber", f"Mesh.Partition{w}Weight", "1")]),
                     (nparts, ["-part_no_topo"]),
                     (nparts, ["-setnumber", "Mesh.PartitionOldStyleMsh2", "0"]),
                     (nparts, ["-setnumber", "Mesh.MetisMaxLoadImbalance", "100"]),
                     (nparts, ["-setnumber", "Mesh.MetisRefinementAlgorithm", "1",
                               "-setnumber", "Mesh.MetisEdgeMatching", "1"]),
                     (nparts, ["-setnumber", "Mesh.MetisMinConn", "1"]),
                     (12, ["-setnumber", "Mesh.MetisObjective", "2"])):
        run([GEOVM, name + ".msh", "-0", "-part", str(n)] + flags + ["-o", "opt.msh"], tmp)
        run(["gmsh", name + ".msh", "-0", "-part", str(n)] + flags + ["-o", "opt_gmsh.msh"], tmp)
        with open(os.path.join(tmp, "opt.msh"), "rb") as a, open(os.path.join(tmp, "opt_gmsh.msh"), "rb") as b:
            check(a.read() == b.read(), f"{name} -part {n} {' '.join(flags)}: not gmsh's file")
    # MSH 2.2 with partition tags: gmsh reads it back into as many partitions
    run([GEOVM, name + ".msh", "-0", "-part", str(nparts), "-format", "msh22", "-o", name + "_2.msh"], tmp)
    run(["gmsh", name + ".msh", "-0", "-part", str(nparts), "-format", "msh22", "-o", name + "_2_gmsh.msh"], tmp)
    with open(os.path.join(tmp, name + "_2.msh")) as a, open(os.path.join(tmp, name + "_2_gmsh.msh")) as b:
        check(a.read() == b.read(), f"{name}: MSH 2.2 file differs from gmsh's")
    n2, _ = structure(os.path.join(tmp, name + "_2.msh"))
    check(n2 == nparts, f"{name}: gmsh reads {n2} partitions from the MSH 2.2 file")
    cells = meshio_cells(os.path.join(tmp, name + "_2.msh"))
    check(isinstance(cells, list) and cells, f"meshio reads {name}_2.msh: {cells}")
    # a partitioned MSH 2.2 file read (Mesh.PartitionConvertMsh2): gmsh's own 2.2 file,
    # read by geovm and by gmsh, gives the same partitioned 4.1 file
    run([GEOVM, name + "_2_gmsh.msh", "-save", "-o", name + "_conv.msh"], tmp)
    run(["gmsh", name + "_2_gmsh.msh", "-0", "-o", name + "_conv_gmsh.msh"], tmp)
    compare(structure(os.path.join(tmp, name + "_conv.msh")),
            structure(os.path.join(tmp, name + "_conv_gmsh.msh")), f"{name} MSH 2.2 converted")
    # read back by geovm: the same file again
    for f in (name + "_ascii.msh", name + "_binary.msh", name + "_ghosts.msh"):
        run([GEOVM, f, "-save", "-o", "back_" + f] + (["-bin"] if "binary" in f else []), tmp)
        with open(os.path.join(tmp, f), "rb") as a, open(os.path.join(tmp, "back_" + f), "rb") as b:
            check(a.read() == b.read(), f"{name}: geovm's partitioned {f} read back and written differs")
    # one file per part
    run([GEOVM, name + ".msh", "-0", "-part", str(nparts), "-part_split", "-o", name + "_split.msh"], tmp)
    for p in range(1, nparts + 1):
        part = os.path.join(tmp, f"{name}_split_{p}.msh")
        check(os.path.exists(part), f"{part} written")
        if os.path.exists(part):
            _, ents = structure(part)
            check(all(p in e["partitions"] for e in ents.values() if e["partitions"]),
                  f"{part}: entities of other parts")


def simple_partition(tmp):
    """Plugin(SimplePartition): the mesh cut into slabs of its box (NumSlicesX/Y/Z, their
    ends mapped by MappingX/Y/Z), the partitioned entities and their topology made as
    PartitionMesh makes them: the file gmsh 4.8.4 writes for the same mesh and options,
    byte for byte; Mesh.ColorCarousel becomes 3 (partitions); slabs that leave elements
    out are gmsh's error, the mesh left whole."""
    cases = (("square", 'NumSlicesX = 3; NumSlicesY = 2; MappingX = "t*t"'),
             ("square", "NumSlicesX = 5"),
             ("box", "NumSlicesX = 2; NumSlicesY = 2; NumSlicesZ = 2"),
             ("box", 'NumSlicesX = 3; NumSlicesZ = 2; MappingZ = "Sqrt(t)"'),
             ("box", 'NumSlicesX = 2; MappingX = "t/2"'))
    for i, (name, opts) in enumerate(cases):
        shutil.copy(os.path.join(DATA, name + ".msh"), tmp)
        script = f'Merge "{name}.msh";\n'
        script += "".join(f"Plugin(SimplePartition).{o.strip()};\n" for o in opts.split(";"))
        script += 'Plugin(SimplePartition).Run;\nPrintf("carousel %g", Mesh.ColorCarousel);\n'
        script += 'Save "sp.msh";\n'
        with open(os.path.join(tmp, "sp.geo"), "w") as f:
            f.write(script)
        ours = run([GEOVM, "sp.geo", "-parse_and_exit"], tmp, ok="t/2" not in opts)
        os.replace(os.path.join(tmp, "sp.msh"), os.path.join(tmp, "sp_geovm.msh"))
        ref = run(["gmsh", "sp.geo", "-parse_and_exit"], tmp, ok=False)
        if "t/2" not in opts:  # (an error leaves the mesh as read)
            with open(os.path.join(tmp, "sp_geovm.msh"), "rb") as a, open(os.path.join(tmp, "sp.msh"), "rb") as b:
                check(a.read() == b.read(), f"SimplePartition {name} {opts}: not gmsh's file")
        printed = [[x for x in p.stdout.splitlines() if not x.startswith("Info")] for p in (ours, ref)]
        check(printed[0] == printed[1],
              f"SimplePartition {name} {opts}: printed {printed[0]}, gmsh {printed[1]}")
        if "t/2" in opts:
            check("Error   : All elements are not partitioned" in ours.stderr + ours.stdout,
                  f"SimplePartition {opts}: {ours.stderr}")
    # -part N partitions into the Mesh.NbPartitions a script leaves (k-way above 8)
    for n in (5, 12):
        with open(os.path.join(tmp, "np.geo"), "w") as f:
            f.write(f'Merge "square.msh";\nMesh.NbPartitions = {n};\n')
        run([GEOVM, "np.geo", "-0", "-part", "3", "-o", "np.msh"], tmp)
        run(["gmsh", "np.geo", "-0", "-part", "3", "-o", "np_gmsh.msh"], tmp)
        with open(os.path.join(tmp, "np.msh"), "rb") as a, open(os.path.join(tmp, "np_gmsh.msh"), "rb") as b:
            check(a.read() == b.read(), f"-part 3 with Mesh.NbPartitions = {n} in the script: not gmsh's file")


def topology_pro(tmp):
    """Mesh.PartitionTopologyFile (-part_topo_pro): NAME_topology.pro, the GetDP groups of
    the partition topology, as gmsh 4.8.4 writes it, byte for byte (with and without the
    partitions' own physical groups)."""
    for name, n in (("square", 3), ("box", 4)):
        shutil.copy(os.path.join(DATA, name + ".msh"), tmp)
        for flags in ([], ["-setnumber", "Mesh.PartitionOldStyleMsh2", "0"]):
            args = [name + ".msh", "-0", "-part", str(n), "-part_topo_pro"] + flags
            run([GEOVM] + args + ["-o", "topo.msh"], tmp)
            run(["gmsh"] + args + ["-o", "topo_gmsh.msh"], tmp)
            with open(os.path.join(tmp, "topo_topology.pro")) as a, \
                    open(os.path.join(tmp, "topo_gmsh_topology.pro")) as b:
                ours, ref = a.read(), b.read()
            check(ours == ref, f"{name} {' '.join(flags)}: topology .pro differs from gmsh's")
            check("Omega~{1}" in ours or not flags, f"{name}: no Omega~{{1}} in the .pro file")


def errors(tmp):
    with open(os.path.join(tmp, "e.geo"), "w") as f:
        f.write(SQUARE)
    for args, msg in ((["-part", "0"], "-part needs a number of partitions of at least 1"),
                      (["-part", "100000"], "cannot partition the mesh into 100000 parts")):
        p = run([GEOVM, "e.geo", "-2"] + args + ["-o", "bad.msh"], tmp, ok=False)
        check(p.returncode != 0 and msg in p.stderr, f"{args}: exit {p.returncode}, {p.stderr.strip()}")
        check(not os.path.exists(os.path.join(tmp, "bad.msh")), f"{args}: nothing written")
    p = run([GEOVM, "e.geo", "-0", "-part", "2", "-o", "bad.msh"], tmp, ok=False)
    check(p.returncode != 0 and "no elements" in p.stderr, f"empty mesh: {p.stderr.strip()}")
    check(not os.path.exists(os.path.join(tmp, "bad.msh")), "empty mesh: nothing written")


def unpartition(tmp):
    """UnpartitionMesh (beyond gmsh 4.8.4's grammar): the file saved after it has the
    lines of the one saved before partitioning (the nodes of an entity may come back in
    another order)."""
    with open(os.path.join(tmp, "u.geo"), "w") as f:
        f.write(SQUARE + 'Mesh 2; Save "whole.msh"; PartitionMesh 3; UnpartitionMesh; Save "back.msh";\n')
    run([GEOVM, "u.geo", "-0"], tmp)
    whole = open(os.path.join(tmp, "whole.msh")).read()
    back = open(os.path.join(tmp, "back.msh")).read()
    check("$PartitionedEntities" not in back, "UnpartitionMesh: the file still has $PartitionedEntities")
    check(sorted(back.splitlines()) == sorted(whole.splitlines()),
          "UnpartitionMesh: the file differs from the mesh before partitioning")


with tempfile.TemporaryDirectory() as tmp:
    unpartition(tmp)
    simple_partition(tmp)
    topology_pro(tmp)
    case(tmp, "square", 2, 3)
    case(tmp, "box", 3, 4)
    errors(tmp)

print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
