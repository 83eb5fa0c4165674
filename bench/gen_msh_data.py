#!/usr/bin/env python3
"""Writes an ASCII MSH 2.2 file of N x N cells, two triangles each, with an $ElementData
view (one value per triangle), for timing mesh-based view loading against gmsh
(bench/RESULTS.md):

  bench/gen_msh_data.py OUT.msh [N]      (N = 708: 1,002,528 triangles)
  /usr/bin/time -v geovm OUT.msh -parse_and_exit;  /usr/bin/time -v gmsh OUT.msh -parse_and_exit"""
import sys

out = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 708
h = 1.0 / n
with open(out, 'w') as f:
    f.write('$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n%d\n' % ((n + 1) * (n + 1)))
    for j in range(n + 1):
        f.write(''.join('%d %g %g 0\n' % (j * (n + 1) + i + 1, i * h, j * h) for i in range(n + 1)))
    f.write('$EndNodes\n$Elements\n%d\n' % (2 * n * n))
    e = 0
    for j in range(n):
        lines = []
        for i in range(n):
            a = j * (n + 1) + i + 1
            b, c, d = a + 1, a + n + 2, a + n + 1
            lines.append('%d 2 2 1 1 %d %d %d\n%d 2 2 1 1 %d %d %d\n' % (e + 1, a, b, c, e + 2, a, c, d))
            e += 2
        f.write(''.join(lines))
    f.write('$EndElements\n$ElementData\n1\n"bench"\n1\n0\n3\n0\n1\n%d\n' % (2 * n * n))
    for k in range(0, 2 * n * n, 4096):
        f.write(''.join('%d %g\n' % (t + 1, (t % 1000) * 0.001) for t in range(k, min(k + 4096, 2 * n * n))))
    f.write('$EndElementData\n')
