#!/usr/bin/env python3
"""Writes a parsed .pos view of N x N cells, two scalar triangles (ST) each, for timing
view loading against gmsh (bench/RESULTS.md):

  bench/gen_pos.py OUT.pos [N]       (N = 708: 1,002,528 triangles)
  /usr/bin/time -v geovm OUT.pos -parse_and_exit;  /usr/bin/time -v gmsh OUT.pos -parse_and_exit"""
import sys

out = sys.argv[1]
n = int(sys.argv[2]) if len(sys.argv) > 2 else 708
h = 1.0 / n
with open(out, 'w') as f:
    f.write('View "bench" {\n')
    for i in range(n):
        x = i * h
        for j in range(n):
            y = j * h
            f.write('ST(%g,%g,0,%g,%g,0,%g,%g,0){%g,%g,%g};\n' % (x, y, x + h, y, x, y + h, x * y, (x + h) * y, x * (y + h)))
            f.write('ST(%g,%g,0,%g,%g,0,%g,%g,0){%g,%g,%g};\n' % (x + h, y, x + h, y + h, x, y + h, (x + h) * y, (x + h) * (y + h), x * (y + h)))
    f.write('};\n')
