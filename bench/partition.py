#!/usr/bin/env python3
"""Times mesh partitioning, geovm against gmsh, from the same mesh file (issue 24):
../shared/bench/cube3d.geo is meshed once (-3, by geovm) to a .msh, then

  gmsh cube.msh -0 -part N -o p.msh      and      geovm cube.msh -0 -part N -o p.msh

are run alternately --repeat times; the best (or with --median the median) wall-clock and
CPU (user + system) times are printed with the ratios gmsh/geovm (above 1: geovm is
faster), and the two files' $PartitionedEntities headers are compared.

  bench/partition.py [--geovm build/bin/geovm] [--gmsh gmsh] [--parts 64] [--repeat 3] [--median]
"""
import argparse, os, resource, statistics, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHARED = os.environ.get('GEOVM_SHARED_DIR', os.path.join(os.path.dirname(ROOT), 'shared'))


def timed(cmd, cwd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    wall = time.perf_counter() - t
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit(f"failed: {' '.join(cmd)}\n{p.stdout[-2000:]}{p.stderr[-2000:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def header(path):
    """The partition count and entity counts of $PartitionedEntities."""
    with open(path, errors='replace') as f:
        for line in f:
            if line.startswith('$PartitionedEntities'):
                parts, ghosts = next(f).strip(), next(f).strip()
                return parts, ghosts, next(f).strip()
    return None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--geovm', default=os.path.join(ROOT, 'build', 'bin', 'geovm'))
    ap.add_argument('--gmsh', default='gmsh')
    ap.add_argument('--parts', type=int, default=64)
    ap.add_argument('--repeat', type=int, default=3)
    ap.add_argument('--median', action='store_true')
    a = ap.parse_args()
    geo = os.path.join(SHARED, 'bench', 'cube3d.geo')
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([a.geovm, geo, '-3', '-o', 'cube.msh'], cwd=tmp, check=True, capture_output=True)
        runs = {'gmsh': [], 'geovm': []}
        for _ in range(a.repeat):
            for name, exe in (('gmsh', a.gmsh), ('geovm', a.geovm)):
                runs[name].append(timed([exe, 'cube.msh', '-0', '-part', str(a.parts), '-o', name + '.msh'], tmp))
        pick = statistics.median if a.median else min
        res = {n: (pick(w for w, c in r), pick(c for w, c in r)) for n, r in runs.items()}
        for n, (w, c) in res.items():
            print(f"{n:6s} -part {a.parts}: wall {w:.3f} s, CPU {c:.3f} s")
        print(f"ratio gmsh/geovm: wall {res['gmsh'][0] / res['geovm'][0]:.2f}x, "
              f"CPU {res['gmsh'][1] / res['geovm'][1]:.2f}x")
        h1, h2 = header(os.path.join(tmp, 'geovm.msh')), header(os.path.join(tmp, 'gmsh.msh'))
        print(f"$PartitionedEntities: geovm {h1}, gmsh {h2}{'' if h1 == h2 else '  DIFFERENT'}")


if __name__ == '__main__':
    main()
