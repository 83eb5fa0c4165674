#!/usr/bin/env python3
"""Triangle quality of an ASCII MSH 2.2 file (gmsh ... -format msh2): the number of
triangles and the min and mean gamma = 2 * inradius / circumradius (1: equilateral), the
measure bench_tri2d prints, to compare geovm's 2D kernel with Gmsh.

  gmsh ../shared/bench/square2d.geo -2 -nt 1 -format msh2 -o sq.msh && bench/msh_gamma.py sq.msh"""
import math, sys


def read_msh2(path):
    nodes, tris = {}, []
    with open(path) as f:
        lines = f.read().split('\n')
    i = 0
    while i < len(lines):
        tag = lines[i].strip()
        if tag == '$Nodes':
            n = int(lines[i + 1])
            for k in range(n):
                p = lines[i + 2 + k].split()
                nodes[int(p[0])] = (float(p[1]), float(p[2]))
            i += n + 2
        elif tag == '$Elements':
            n = int(lines[i + 1])
            for k in range(n):
                p = lines[i + 2 + k].split()
                if p[1] == '2':  # 3-node triangle
                    ntags = int(p[2])
                    tris.append([int(x) for x in p[3 + ntags:6 + ntags]])
            i += n + 2
        else:
            i += 1
    return nodes, tris


def gamma(a, b, c):
    la, lb, lc = math.dist(b, c), math.dist(a, c), math.dist(a, b)
    area = abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2
    if area == 0:
        return 0.0
    return 16 * area * area / ((la + lb + lc) * la * lb * lc)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    nodes, tris = read_msh2(sys.argv[1])
    if not tris:
        sys.exit(f'{sys.argv[1]}: no triangles (is it an ASCII MSH 2.2 file?)')
    g = [gamma(*(nodes[v] for v in t)) for t in tris]
    print(f'{sys.argv[1]}: {len(tris)} triangles  gamma min {min(g):.5f} mean {sum(g) / len(g):.5f}')


if __name__ == '__main__':
    main()
