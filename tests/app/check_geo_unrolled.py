#!/usr/bin/env python3
"""The unrolled model (-0, -o x.geo_unrolled, Save "x.geo_unrolled") against gmsh 4.8.4:
  - byte-identical files: geo_unrolled/NAME.geo run with -0 gives the file gmsh 4.8.4
    wrote for it (geo_unrolled/NAME.gmsh.geo_unrolled, recorded with `gmsh NAME.geo -0`);
    the same with -1 -o x.geo_unrolled and with Save in a script;
  - the round trip: every tutorial geovm writes at -0, read back by geovm and by gmsh
    (both run here), has the same entities (dimension, tag, physical groups, bounding
    entities) as the tutorial itself, from the $Entities of their MSH 4.1 files at -0.
  - the OpenCASCADE tutorials (not read back: their curves become splines through new
    points) against the file gmsh 4.8.4 writes for them here, number by number to 1e-12
    (OCCT's evaluations differ in the last digits).
Usage: check_geo_unrolled.py GEOVM_BINARY TUTORIALS_DIR"""
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
# Tutorials of OpenCASCADE models (their .geo_unrolled compared with gmsh's, not read
# back), and those whose file gmsh 4.8.4 writes differently: t21's partitioned model
# keeps the entities partitioning replaced.
OCC = {"t16", "t17", "t18", "t19", "t20"}
NOT_WRITTEN = {"t21"}
# Tutorials geovm does not run (ClassifySurfaces is not implemented yet).
NOT_RUN = {"t13"}


def run(cmd, cwd):
    return subprocess.run(cmd, capture_output=True, text=True, cwd=cwd, timeout=300)


def entities(path):
    """{(dim, tag): (physical groups, bounding entities)} from a MSH 4.1 file's $Entities,
    a named group by its name (Gmsh's .geo_unrolled gives named groups by name alone, so
    their tags change when the file is read back, in gmsh as in geovm)."""
    with open(path) as f:
        lines = f.read().split("\n")
    if "$Entities" not in lines:  # no model (a tutorial of views)
        return {}
    names = {}
    if "$PhysicalNames" in lines:
        p = lines.index("$PhysicalNames")
        for line in lines[p + 2:p + 2 + int(lines[p + 1])]:
            d, t, n = line.split(" ", 2)
            names[(int(d), int(t))] = n
    i = lines.index("$Entities")
    counts = [int(x) for x in lines[i + 1].split()]
    out, k = {}, i + 2
    for dim in range(4):
        for _ in range(counts[dim]):
            v = lines[k].split()
            k += 1
            tag = int(v[0])
            j = 4 if dim == 0 else 7
            nphys = int(v[j])
            phys = tuple(sorted(names.get((dim, int(x)), x) for x in v[j + 1:j + 1 + nphys]))
            bnd = ()
            if dim > 0:
                nb = int(v[j + 1 + nphys])
                bnd = tuple(sorted(abs(int(x)) for x in v[j + 2 + nphys:j + 2 + nphys + nb]))
            out[(dim, tag)] = (phys, bnd)
    return out


def physical_names(path):
    with open(path) as f:
        text = f.read()
    if "$PhysicalNames" not in text:
        return []
    body = text.split("$PhysicalNames\n", 1)[1].split("$EndPhysicalNames", 1)[0].split("\n")
    return sorted((line.split(" ", 2)[0], line.split(" ", 2)[2]) for line in body[1:int(body[0]) + 1])


def close_texts(a, b):
    """The same text but for numbers differing by at most 1e-12 (relative to 1)."""
    ta, tb = re.split(r"([-+0-9.e]+)", a), re.split(r"([-+0-9.e]+)", b)
    if len(ta) != len(tb):
        return False
    for x, y in zip(ta, tb):
        if x == y:
            continue
        try:
            if abs(float(x) - float(y)) > 1e-12 * max(1.0, abs(float(y))):
                return False
        except ValueError:
            return False
    return True


def same_files(geovm, tmp, failures):
    for src in sorted(glob.glob(os.path.join(HERE, "geo_unrolled", "*.geo"))):
        name = os.path.basename(src)[:-4]
        with open(os.path.join(HERE, "geo_unrolled", name + ".gmsh.geo_unrolled")) as f:
            want = f.read()
        shutil.copy(src, tmp)
        with open(os.path.join(tmp, "save.geo"), "w") as f:
            f.write(f'Include "{name}.geo";\nSave "saved.geo_unrolled";\n')
        runs = [([name + ".geo", "-0"], name + ".geo_unrolled"),
                ([name + ".geo", "-1", "-o", "x.geo_unrolled"], "x.geo_unrolled"),
                (["save.geo"], "saved.geo_unrolled")]
        for args, out in runs:
            r = run([geovm] + args, tmp)
            got = open(os.path.join(tmp, out)).read() if os.path.exists(os.path.join(tmp, out)) else ""
            ok = r.returncode == 0 and got == want
            print(f"{'ok  ' if ok else 'FAIL'} {' '.join(args)}: {len(got)} bytes, gmsh {len(want)}")
            if not ok:
                failures.append(name)
                print(r.stdout[-2000:])
            if os.path.exists(os.path.join(tmp, out)):
                os.remove(os.path.join(tmp, out))


def round_trip(geovm, tutorials, tmp, failures):
    for name in sorted(os.listdir(tutorials)):  # the scripts and their data files
        if os.path.isfile(os.path.join(tutorials, name)):
            shutil.copy(os.path.join(tutorials, name), tmp)
    written = 0
    for src in sorted(glob.glob(os.path.join(tutorials, "t*.geo"))):
        t = os.path.basename(src)[:-4]
        r = run([geovm, t + ".geo", "-0"], tmp)
        unrolled = os.path.join(tmp, t + ".geo_unrolled")
        if t in NOT_RUN:
            ok = r.returncode != 0 and "not implemented yet" in r.stdout + r.stderr
            print(f"{'ok  ' if ok else 'FAIL'} {t}: not run by geovm, a clear error")
            if not ok:
                failures.append(t)
            continue
        if t in NOT_WRITTEN:
            continue
        if t in OCC:
            run(["gmsh", t + ".geo", "-0", "-o", "gmsh.geo_unrolled"], tmp)
            got = open(unrolled).read() if os.path.exists(unrolled) else ""
            want = open(os.path.join(tmp, "gmsh.geo_unrolled")).read()
            ok = r.returncode == 0 and close_texts(got, want)
            print(f"{'ok  ' if ok else 'FAIL'} {t}: OpenCASCADE model, {len(got)} bytes, "
                  f"gmsh {len(want)}")
            if not ok:
                failures.append(t)
            continue
        if r.returncode != 0 or not os.path.exists(unrolled):
            print(f"FAIL {t}: geovm -0 wrote nothing\n{r.stdout[-1500:]}")
            failures.append(t)
            continue
        written += 1
        shutil.copy(unrolled, os.path.join(tmp, "back.geo_unrolled"))  # read by its name
        run([geovm, t + ".geo", "-0", "-o", "orig.msh"], tmp)
        rb = run([geovm, "back.geo_unrolled", "-0", "-o", "back.msh"], tmp)
        rg = run(["gmsh", "back.geo_unrolled", "-0", "-o", "gback.msh"], tmp)
        want = entities(os.path.join(tmp, "orig.msh"))
        names = physical_names(os.path.join(tmp, "orig.msh"))
        for who, r2, out in (("geovm", rb, "back.msh"), ("gmsh", rg, "gback.msh")):
            path = os.path.join(tmp, out)
            # gmsh 4.8.4 cannot read the "DistanceField" it writes itself: it reports the
            # field lines as errors (exit status 1) and writes the model all the same.
            exists = (r2.returncode == 0 or who == "gmsh") and os.path.exists(path)
            got = entities(path) if exists else {}
            ok = exists and got == want and physical_names(path) == names
            counts = [sum(1 for k in got if k[0] == d) for d in range(4)]
            print(f"{'ok  ' if ok else 'FAIL'} {t} read back by {who}: entities {counts}, "
                  f"{len(names)} physical names")
            if not ok:
                failures.append(f"{t} ({who})")
                for k in sorted(set(want) | set(got)):
                    if want.get(k) != got.get(k):
                        print(f"   {k}: tutorial {want.get(k)}, read back {got.get(k)}")
    if written < 14:
        failures.append(f"only {written} tutorials written")


def main():
    geovm, tutorials = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        same_files(geovm, tmp, failures)
    with tempfile.TemporaryDirectory() as tmp:
        round_trip(geovm, tutorials, tmp, failures)
    if failures:
        print("FAILED:", ", ".join(failures))
        return 1
    print("all passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
