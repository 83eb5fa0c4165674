#!/usr/bin/env python3
"""Mesh file speed, geovm against gmsh side by side: runs build/bin/mesh_io_bench (which
writes a mesh of n^3 hexahedra in MSH 4.1 and 2.2, ASCII and binary, and times writing,
reading and converting it), then times `gmsh in.msh -0 -o out.msh` (read + write, the same
conversion; `-bin` for binary) on the same files, best of --repeat, and prints the ratios
gmsh/geovm (above 1: geovm is faster).

  bench/mesh_io.py [--bench build/bin/mesh_io_bench] [--gmsh gmsh] [--n 80] [--repeat 3]"""
import argparse, os, re, shutil, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--bench', default=os.path.join(ROOT, 'build', 'bin', 'mesh_io_bench'))
    ap.add_argument('--gmsh', default='gmsh')
    ap.add_argument('--n', type=int, default=80)
    ap.add_argument('--repeat', type=int, default=3)
    a = ap.parse_args()
    if not os.path.exists(a.bench):
        sys.exit(f'{a.bench} not found: cmake --build build --target mesh_io_bench')
    tmp = tempfile.mkdtemp(prefix='geovm-meshio-')
    try:
        ours = {}
        for _ in range(a.repeat):
            out = subprocess.run([a.bench, tmp, str(a.n)], check=True, capture_output=True, text=True).stdout
            for m in re.finditer(r'^(\S+) write ([\d.]+) read ([\d.]+) convert ([\d.]+)', out, re.M):
                t = tuple(float(x) for x in m.groups()[1:])
                old = ours.get(m.group(1))
                ours[m.group(1)] = t if old is None else tuple(min(p, q) for p, q in zip(old, t))
        print(out.splitlines()[0])
        print(f'{"file":14} {"geovm write":>11} {"read":>7} {"convert":>8} {"gmsh convert":>13} {"ratio":>6}')
        for label, (w, r, c) in ours.items():
            src = os.path.join(tmp, label + '.msh')
            flags = ['-format', 'msh22' if 'msh22' in label else 'msh41'] + (['-bin'] if 'binary' in label else [])
            best = None
            if shutil.which(a.gmsh):
                for _ in range(a.repeat):
                    t0 = time.perf_counter()
                    subprocess.run([a.gmsh, src, '-0', '-nt', '1', '-save_all', *flags, '-o',
                                    os.path.join(tmp, 'gmsh_out.msh')], check=True, capture_output=True)
                    dt = time.perf_counter() - t0
                    best = dt if best is None else min(best, dt)
            g = f'{best:13.3f} {best / c:6.2f}' if best else f'{"-":>13} {"-":>6}'
            print(f'{label:14} {w:11.3f} {r:7.3f} {c:8.3f} {g}')
    finally:
        shutil.rmtree(tmp)


if __name__ == '__main__':
    main()
