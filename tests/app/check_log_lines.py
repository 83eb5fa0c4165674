#!/usr/bin/env python3
"""geovm's log against gmsh 4.8.4's (run here) on the tutorials t1, t2 and t3:
  - the Info lines of Gmsh's run skeleton (Running, Started, Reading / Done reading,
    Meshing nD... / Done meshing nD (Wall, CPU), N nodes M elements, Writing / Done
    writing, Stopped on ... (From start: Wall, CPU)), numbers and names masked, come
    in gmsh's order in geovm's output;
  - output reaches a pipe line by line: the first line of a running geovm is read
    through a pipe while geovm is still running.
Usage: check_log_lines.py GEOVM_BINARY TUTORIALS_DIR"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

SKELETON = re.compile(r"^Info    : (Running '|Started on|Reading '|Done reading '|Meshing \dD\.\.\.$|"
                      r"Done meshing \dD \(Wall|\d+ nodes \d+ elements$|Writing '|Done writing '|"
                      r"Stopped on .*\(From start: Wall)")


def mask(line):
    line = re.sub(r"'[^']*'", "'X'", line)
    line = re.sub(r"\[[^]]*\]", "[X]", line)
    line = re.sub(r"Started on .*", "Started on DATE", line)
    line = re.sub(r"Stopped on .* \(From", "Stopped on DATE (From", line)
    return re.sub(r"\d+(\.\d+)?(e-?\d+)?", "N", line)


ENTITY = re.compile(r"^Info    : (\[...%\] )?Meshing (curve|surface) \d+ \(")
LOG_SKELETON = re.compile(r"^Info: (Running '|Started on|Reading '|Done reading '|Meshing \dD\.\.\.$|"
                          r"Done meshing \dD \(Wall|\d+ nodes \d+ elements$|Writing '|Done writing '|"
                          r"Stopped on .*\(From start: Wall|Meshing (curve|surface) \d+ \()")


def skeleton(cmd, cwd):
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    lines = r.stdout.splitlines()
    return (r.returncode, [mask(l) for l in lines if SKELETON.match(l)],
            [l for l in before_3d(lines, "Info    : ") if ENTITY.match(l)])


def before_3d(lines, prefix):
    """The lines up to 3D meshing: in 3D Gmsh also re-meshes extruded surfaces whose
    layers it recombined ("Remeshing surface 15"), a step of its own not compared."""
    end = next((i for i, l in enumerate(lines) if l == prefix + "Meshing 3D..."), len(lines))
    return lines[:end] + [l for l in lines[end:] if not ENTITY.match(l.replace(prefix, "Info    : "))]


def log_file(path):
    with open(path) as f:
        lines = before_3d(f.read().splitlines(), "Info: ")
    return [mask(l) for l in lines if LOG_SKELETON.match(l)]


def compare(name, what, want, got, failures, minimum):
    ok = got == want and len(want) >= minimum
    print(f"{'ok  ' if ok else 'FAIL'} {name} {what}: {len(got)} lines, gmsh {len(want)}")
    if not ok:
        failures.append(f"{name} {what}")
        for a, b in zip(want + [""] * len(got), got + [""] * len(want)):
            if a != b:
                print(f"   gmsh: {a:50} geovm: {b}")


def main():
    geovm, tutorials = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in ("t1.geo", "t2.geo", "t3.geo"):
            shutil.copy(os.path.join(tutorials, name), tmp)
        for name, dim in (("t1", 2), ("t2", 3), ("t3", 3)):
            gs, want, want_entities = skeleton(
                ["gmsh", name + ".geo", f"-{dim}", "-o", "g.msh", "-log", "g.log"], tmp)
            os_, got, got_entities = skeleton(
                [geovm, name + ".geo", f"-{dim}", "-o", "o.msh", "-log", "o.log"], tmp)
            if gs != 0 or os_ != 0:
                failures.append(name)
                print(f"FAIL {name}: exit status gmsh {gs}, geovm {os_}")
                continue
            compare(name, f"-{dim} skeleton", want, got, failures, 12)
            compare(name, f"-{dim} curves and surfaces", want_entities, got_entities, failures, 5)
            compare(name, "-log file", log_file(os.path.join(tmp, "g.log")),
                    log_file(os.path.join(tmp, "o.log")), failures, 17)
        # A script that works for a while: geovm's first line reaches the pipe while it
        # runs.
        with open(os.path.join(tmp, "slow.geo"), "w") as f:
            f.write('Printf("first line");\nFor i In {1:20}\n  Sleep 0.1;\nEndFor\n')
        p = subprocess.Popen([geovm, "slow.geo"], stdout=subprocess.PIPE, text=True, cwd=tmp)
        start = time.time()
        first = p.stdout.readline().strip()
        running = p.poll() is None
        p.wait()
        ok = first.startswith("Info    : Running '") and running and time.time() - start > 1.0
        print(f"{'ok  ' if ok else 'FAIL'} pipe: read {first!r} while geovm was running: {running}")
        if not ok:
            failures.append("pipe")
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
