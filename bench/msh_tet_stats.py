#!/usr/bin/env python3
"""Tetrahedron statistics of ASCII MSH 2.2 files (gmsh/geovm ... -format msh2), to compare
geovm's 3D kernel with Gmsh: the number of nodes and tetrahedra, the min and mean gamma
(3 * inradius / circumradius, Gmsh's measure: 1 for the regular tetrahedron), the share
of tetrahedra with gamma below 0.2, and the mean, p5 and p95 length of the tetrahedra's
(unique) edges.

  gmsh ../shared/bench/cube3d.geo -3 -nt 1 -format msh2 -o g.msh
  build/bin/geovm ../shared/bench/cube3d.geo -3 -format msh2 -o v.msh
  bench/msh_tet_stats.py g.msh v.msh"""
import math, sys


def read_msh2(path):
    """The nodes (tag -> xyz) and the 4-node tetrahedra (lists of 4 tags) of the file."""
    nodes, tets = {}, []
    with open(path) as f:
        it = iter(f)
        for line in it:
            tag = line.strip()
            if tag == '$Nodes':
                for _ in range(int(next(it))):
                    p = next(it).split()
                    nodes[int(p[0])] = (float(p[1]), float(p[2]), float(p[3]))
            elif tag == '$Elements':
                for _ in range(int(next(it))):
                    p = next(it).split()
                    if p[1] == '4':
                        k = 3 + int(p[2])
                        tets.append([int(x) for x in p[k:k + 4]])
    return nodes, tets


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


def gamma(p0, p1, p2, p3):
    """3 r / R, as Gmsh 4.8.4's qmTetrahedron::gamma."""
    a, b, c = sub(p1, p0), sub(p2, p0), sub(p3, p0)
    det = dot(a, cross(b, c))
    if det == 0:
        return 0.0
    faces = 0.5 * (norm(cross(a, b)) + norm(cross(b, c)) + norm(cross(c, a)) +
                   norm(cross(sub(p2, p1), sub(p3, p1))))
    r = abs(det) / 2 / faces
    ab, bc, ca = cross(a, b), cross(b, c), cross(c, a)
    o = tuple(dot(a, a) * bc[i] + dot(b, b) * ca[i] + dot(c, c) * ab[i] for i in range(3))
    R = norm(o) / (2 * abs(det))
    return 3 * r / R if R > 0 else 0.0


def stats(path):
    nodes, tets = read_msh2(path)
    g = [gamma(*(nodes[v] for v in t)) for t in tets]
    edges = set()
    for t in tets:
        for i in range(4):
            for j in range(i + 1, 4):
                edges.add((min(t[i], t[j]), max(t[i], t[j])))
    lengths = sorted(norm(sub(nodes[a], nodes[b])) for a, b in edges)
    n = len(lengths)
    return {
        'nodes': len(nodes), 'tets': len(tets), 'gmin': min(g) if g else 0,
        'gmean': sum(g) / len(g) if g else 0, 'below02': sum(1 for x in g if x < 0.2),
        'emean': sum(lengths) / n if n else 0, 'p5': lengths[n // 20] if n else 0,
        'p95': lengths[(19 * n) // 20] if n else 0
    }


def main():
    print(f"{'file':30s} {'nodes':>8s} {'tets':>8s} {'gmin':>6s} {'gmean':>6s} {'<0.2':>6s} "
          f"{'edge':>8s} {'p5':>8s} {'p95':>8s}")
    for path in sys.argv[1:]:
        s = stats(path)
        print(f"{path:30s} {s['nodes']:8d} {s['tets']:8d} {s['gmin']:6.3f} {s['gmean']:6.4f} "
              f"{s['below02']:6d} {s['emean']:8.4g} {s['p5']:8.4g} {s['p95']:8.4g}")


if __name__ == '__main__':
    main()
