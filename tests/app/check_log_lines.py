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


def skeleton(cmd, cwd):
    r = subprocess.run(cmd, capture_output=True, text=True, cwd=cwd)
    return r.returncode, [mask(l) for l in r.stdout.splitlines() if SKELETON.match(l)]


def main():
    geovm, tutorials = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in ("t1.geo", "t2.geo", "t3.geo"):
            shutil.copy(os.path.join(tutorials, name), tmp)
        for name, dim in (("t1", 2), ("t2", 3), ("t3", 3)):
            gs, want = skeleton(["gmsh", name + ".geo", f"-{dim}", "-o", "g.msh"], tmp)
            os_, got = skeleton([geovm, name + ".geo", f"-{dim}", "-o", "o.msh"], tmp)
            ok = gs == 0 and os_ == 0 and got == want and len(want) >= 12
            print(f"{'ok  ' if ok else 'FAIL'} {name} -{dim}: {len(got)} lines, gmsh {len(want)}")
            if not ok:
                failures.append(name)
                for a, b in zip(want + [""] * len(got), got + [""] * len(want)):
                    if a or b:
                        print(f"   gmsh: {a:50} geovm: {b}")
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
