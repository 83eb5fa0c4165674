#!/usr/bin/env python3
"""gmsh's batch modes other than meshing, against gmsh 4.8.4's own output (recorded in
batch_modes/ with gmsh 4.8.4 (square.msh by `gmsh square.geo -2 -save_all`): NAME.bary.gmsh.msh by `gmsh NAME.msh -barycentric_refine -o
...`, NAME.check.gmsh.txt by `gmsh NAME -check`, its Running/Started/Stopped lines removed,
conv.*_new.gmsh and convert.gmsh.txt by `gmsh -convert conv.msh conv.pos`):
  - -barycentric_refine of a 2D mesh (MSH 4.1 and 2.2) and of a 3D mesh: byte-identical
    files (triangles into three, tetrahedra into four, the new nodes at the barycentres);
  - -check of a mesh with a duplicate node, a duplicate element, a zero-area triangle and
    a node no triangle uses: the same log lines, exit status 1 (errors were found) and
    the same duplicate_nodes.pos; -check of a script: its variables printed as gmsh;
  - -convert of a mesh and of a file of two views: byte-identical files and log.
Usage: check_batch_modes.py GEOVM_BINARY"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "batch_modes")


def run(geovm, args, cwd):  # stdout and stderr in one stream, in the order printed
    return subprocess.run([geovm] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, cwd=cwd, timeout=120)


def log_lines(text):
    return [l for l in text.splitlines()
            if not re.match(r"^Info    : (Running|Started|Stopped)", l)]


def main():
    geovm = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for f in os.listdir(HERE):
            shutil.copy(os.path.join(HERE, f), tmp)
        for name, fmt in (("square", []), ("square22", ["-format", "msh22"]), ("cube", [])):
            out = name + ".bary.msh"
            r = run(geovm, [name + ".msh", "-barycentric_refine", "-o", out] + fmt, tmp)
            with open(os.path.join(tmp, name + ".bary.gmsh.msh"), "rb") as f:
                want = f.read()
            got = open(os.path.join(tmp, out), "rb").read() if r.returncode == 0 else b""
            ok = r.returncode == 0 and got == want
            print(f"{'ok  ' if ok else 'FAIL'} {name}.msh -barycentric_refine {' '.join(fmt)}")
            if not ok:
                failures.append(name + " barycentric")
        for name, status in (("dup.msh", 1), ("vars.geo", 0)):
            r = run(geovm, [name, "-check"], tmp)
            base = name.split(".")[0]
            with open(os.path.join(tmp, base + ".check.gmsh.txt")) as f:
                want = f.read().splitlines()
            got = log_lines(r.stdout)
            ok = r.returncode == status and got == want
            pos = os.path.join(tmp, "duplicate_nodes.pos")
            if name == "dup.msh":
                with open(os.path.join(tmp, "dup.duplicate_nodes.gmsh.pos")) as f:
                    ok = ok and os.path.exists(pos) and open(pos).read() == f.read()
            print(f"{'ok  ' if ok else 'FAIL'} {name} -check: status {r.returncode}")
            if not ok:
                print("\n".join(["  got:"] + got + ["  want:"] + want))
                failures.append(name + " check")
        # -convert: every argument after it converted; the mesh to binary MSH 4.1, the
        # views to binary POS 1.3 (the second appended), no Running/Stopped lines
        r = run(geovm, ["-convert", "conv.msh", "conv.pos"], tmp)
        with open(os.path.join(tmp, "convert.gmsh.txt")) as f:
            ok = r.returncode == 0 and r.stdout.splitlines() == f.read().splitlines()
        for out in ("conv.msh_new", "conv.pos_new"):
            with open(os.path.join(tmp, out + ".gmsh"), "rb") as f:
                want = f.read()
            path = os.path.join(tmp, out)
            ok = ok and os.path.exists(path) and open(path, "rb").read() == want
        print(f"{'ok  ' if ok else 'FAIL'} -convert conv.msh conv.pos: status {r.returncode}")
        if not ok:
            print(r.stdout)
            failures.append("convert")
    print(f"{len(failures)} failures {' '.join(failures)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
