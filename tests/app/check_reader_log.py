#!/usr/bin/env python3
"""The mesh readers' log against gmsh 4.8.4's: `geovm FILE -0 -o out.msh` prints the lines
gmsh printed for the same command (recorded in reader_log/FILE.gmsh.txt, its Running,
Started and Stopped lines removed): "9 entities", "2 partitions", "15 partition entities",
"12 nodes", "[  0%] Creating discrete curve 1" (MSH 4.1 entities missing from $Entities),
"14 elements" (MSH 4.1 ASCII and binary, MSH 2.2), "Mesh is in binary format" and
"14 facets in solid 0 NAME" (STL, ASCII with one and two solids, binary), between
Reading and Done reading, and no "N nodes M elements" line (a -0 run meshes nothing).
The inputs were written by gmsh 4.8.4 from a unit square (reader_log/*.msh, *.stl);
noent.msh is sq41.msh without its $Entities, two.stl one.stl twice with other names.
Usage: check_reader_log.py GEOVM_BINARY"""
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "reader_log")
SKIP = ("Info    : Running", "Info    : Started", "Info    : Stopped")


def main():
    geovm = sys.argv[1]
    failures = []
    inputs = sorted(f for f in os.listdir(HERE) if not f.endswith(".gmsh.txt"))
    if len(inputs) != 8:
        sys.exit(f"expected 8 input files in {HERE}, found {len(inputs)}")
    with tempfile.TemporaryDirectory() as tmp:
        for name in inputs:
            shutil.copy(os.path.join(HERE, name), tmp)
            r = subprocess.run([geovm, name, "-0", "-o", "out.msh"], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, cwd=tmp, timeout=60)
            got = [l for l in r.stdout.splitlines() if not l.startswith(SKIP)]
            with open(os.path.join(HERE, name + ".gmsh.txt")) as f:
                want = f.read().splitlines()
            ok = r.returncode == 0 and got == want
            print(f"{'ok  ' if ok else 'FAIL'} {name}: {len(got)} lines, gmsh {len(want)}")
            if not ok:
                failures.append(name)
                for a, b in zip(want + [""] * len(got), got + [""] * len(want)):
                    if a != b:
                        print(f"   gmsh: {a:50} geovm: {b}")
    if failures:
        sys.exit(f"{len(failures)} reader logs differ from gmsh's: {', '.join(failures)}")


if __name__ == "__main__":
    main()
