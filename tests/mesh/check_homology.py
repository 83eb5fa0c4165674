#!/usr/bin/env python3
"""Homology and cohomology on the scripts of tests/mesh/homology/, against gmsh 4.8.4.

Each script says in comments what gmsh 4.8.4 gave on it (recorded from a gmsh run):
  // gmsh: -N                        the mesh dimension it is run at
  // gmsh ranks: H_0 = 1, H_1 = 2    the rank lines gmsh logs, in its order (one such
                                     comment per computation)
  // gmsh group: 1 13 "H_1{0}1"      the $PhysicalNames lines of the chains, all of them
  // pairing: H_1{1},{2,3} H^1{1},{2,3}   a basis check (below)
  // ranks here: ...                 where geovm differs from gmsh on purpose (the
  // warning here: TEXT              script says why): the rank lines expected instead,
                                     and a warning geovm must print
geovm runs the script (-N, MSH 2.2 output) and must log the same rank lines and write
the same physical names (dimension, tag, name). The representatives are not gmsh's (its
depend on its cell ordering and its own mesh), so instead of the elements these
invariants are checked on each chain:
  - a homology chain H_k of domain D relative to S is a relative cycle: its boundary
    lies in S (is zero when S is empty);
  - a cohomology cochain H^k is a relative cocycle: its coboundary vanishes on every
    (k+1)-cell of D that is not in S;
  - for each `pairing` line, the matrix of the cochains evaluated on the chains has
    determinant +-1: both sets are bases (of the free part).
Usage: check_homology.py GEOVM_BINARY CASES_DIR"""
import glob
import os
import re
import subprocess
import sys
import tempfile

RANK = re.compile(r'^Info    : ((H_|H\^|b)\d = \d+)$')


def read_msh22(path):
    lines = open(path).read().split('\n')
    nodes, elems, names = {}, [], []
    i = 0
    while i < len(lines):
        s = lines[i].strip()
        if s == '$PhysicalNames':
            n = int(lines[i + 1])
            names = [lines[i + 2 + k].strip() for k in range(n)]
            i += n + 2
        elif s == '$Nodes':
            n = int(lines[i + 1])
            for k in range(n):
                f = lines[i + 2 + k].split()
                nodes[int(f[0])] = tuple(map(float, f[1:4]))
            i += n + 2
        elif s == '$Elements':
            n = int(lines[i + 1])
            for k in range(n):
                f = list(map(int, lines[i + 2 + k].split()))
                nt = f[2]
                elems.append((f[1], f[3], f[3 + nt:]))  # type, physical, nodes
            i += n + 2
        else:
            i += 1
    return nodes, elems, names


DIM = {15: 0, 1: 1, 2: 2, 3: 2, 4: 3}
CORNERS = {15: 1, 1: 2, 2: 3, 3: 4, 4: 4, 8: 2, 9: 3, 11: 4}


def det3(a, b, c, d):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    w = [d[i] - a[i] for i in range(3)]
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
            u[2] * (v[0] * w[1] - v[1] * w[0]))


def perm_sign(seq):
    seq, s = list(seq), 1
    for i in range(len(seq)):
        for j in range(i + 1, len(seq)):
            if seq[i] > seq[j]:
                s = -s
    return s


def oriented(cell, quad=False):
    """(key, sign of the given order relative to the key's): a simplex's key is its
    sorted vertices, a quadrangle's its cycle from the smallest vertex, turning towards
    the smaller neighbour."""
    if not quad:
        return tuple(sorted(cell)), perm_sign(cell)
    i = cell.index(min(cell))
    c = cell[i:] + cell[:i]
    if c[1] < c[3]:
        return tuple(c), 1
    return (c[0], c[3], c[2], c[1]), -1


def boundary(cell, nodes, quad=False):
    """Signed faces of an oriented simplex (a tetrahedron oriented by space) or
    quadrangle."""
    k = len(cell)
    if quad:
        return [(1, [cell[i], cell[(i + 1) % 4]]) for i in range(4)]
    if k == 4 and det3(*[nodes[v] for v in cell]) < 0:
        cell = [cell[1], cell[0], cell[2], cell[3]]
    out = []
    for i in range(k):
        out.append(((-1) ** i, cell[:i] + cell[i + 1:]))
    return out


def add(chain, cell, coef, quad=False):
    key, s = oriented(cell, quad)
    chain[key] = chain.get(key, 0) + s * coef
    if chain[key] == 0:
        del chain[key]


def closure(elements):
    """Every cell (sorted vertex tuple) of these simplices and their faces."""
    cells = set()
    for v in elements:
        todo = [tuple(sorted(v))]
        if len(v) == 4 and v[0] < 0:  # a quadrangle (marked): its four edges
            v = [-x for x in v]
            cells.add(tuple(sorted(v)))
            todo = [tuple(sorted((v[i], v[(i + 1) % 4]))) for i in range(4)]
        while todo:
            c = todo.pop()
            if c in cells:
                continue
            cells.add(c)
            if len(c) > 1:
                todo += [c[:i] + c[i + 1:] for i in range(len(c))]
    return cells


def main():
    geovm, cases = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    failures = 0
    for path in sorted(glob.glob(os.path.join(cases, '*.geo'))):
        text = open(path).read()
        dim = re.search(r'// gmsh: -(\d)', text).group(1)
        which = 'ranks here' if '// ranks here:' in text else 'gmsh ranks'
        ranks = [r.strip() for l in re.findall(r'// ' + which + r': (.*)', text) for r in l.split(',')]
        warnings = re.findall(r'// warning here: (.*)', text)
        groups = re.findall(r'// gmsh group: (.*)', text)
        pairings = re.findall(r'// pairing: (\S+) (\S+)', text)
        why = []
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, 'out.msh')
            r = subprocess.run([geovm, path, '-' + dim, '-format', 'msh22', '-o', out],
                               capture_output=True, text=True, cwd=tmp)
            got = [m.group(1) for m in map(RANK.match, r.stdout.splitlines()) if m]
            if r.returncode != 0:
                why.append(f'exit status {r.returncode}: {r.stdout[-300:]}{r.stderr[-300:]}')
            if got != ranks:
                why.append(f'ranks {got} != gmsh {ranks}')
            for w in warnings:
                if 'Warning : ' + w not in r.stdout + r.stderr:
                    why.append(f'no warning {w!r}')
            if not why:
                why += check_mesh(out, groups, pairings, text)
        print(f"{'ok  ' if not why else 'FAIL'} {os.path.basename(path)}")
        for w in why:
            print('     ' + w)
        failures += bool(why)
    return 1 if failures else 0


def physical_cells(elems, groups):
    out = []
    for ty, ph, v in elems:
        if ph in groups and ty in CORNERS:
            out.append([-x for x in v[:4]] if ty == 3 else v[:CORNERS[ty]])
    return out


def check_mesh(out, groups, pairings, text):
    why = []
    nodes, elems, names = read_msh22(out)
    chains_names = [n for n in names if re.match(r'\d+ \d+ "H[_^]', n)]
    if chains_names != [g.strip() for g in groups]:
        why.append(f'physical names {chains_names} != gmsh {groups}')
        return why
    chains = {}
    for n in chains_names:
        d, tag, name = n.split(' ', 2)
        chains[name.strip('"')] = (int(d), int(tag))
    by_tag = {}
    for ty, ph, v in elems:
        by_tag.setdefault(ph, []).append(v[:CORNERS.get(ty, len(v))])
    values = {}
    for name, (d, tag) in chains.items():
        m = re.match(r'H([_^])(\d)\{([\d,]*)\}(?:,\{([\d,]*)\})?\d+$', name)
        co, dom, sub = m.group(1) == '^', m.group(3), m.group(4)
        dom = [int(x) for x in dom.split(',')] if dom != '0' else None
        sub = [int(x) for x in sub.split(',')] if sub else []
        chain = {}
        quad = {}
        for v in by_tag[tag]:
            q = d == 2 and len(v) == 4
            add(chain, list(v), 1, q)
            quad[oriented(list(v), q)[0]] = q
        values[name] = chain
        subcells = closure(physical_cells(elems, sub)) if dom is not None else set()
        if dom is None:  # the whole model: its elements of the top dimension
            tags = {t for _, t in chains.values()}
            model = [(ty, v) for ty, ph, v in elems if ph not in tags and ty in CORNERS]
            top = max(DIM[ty] for ty, v in model)
            domcells = closure([v[:CORNERS[ty]] for ty, v in model if DIM[ty] == top])
        else:
            domcells = closure(physical_cells(elems, dom))
        if not co:
            bd = {}
            for key, c in chain.items() if d > 0 else []:
                for s, f in boundary(list(key), nodes, quad[key]):
                    add(bd, f, s * c)
            bad = [f for f in bd if f not in subcells]
            if bad:
                why.append(f'{name}: boundary not in the subdomain ({len(bad)} cells)')
        else:
            k = d + 1
            for cell in domcells:
                if len(cell) != k + 1 or cell in subcells:
                    continue
                s = 0
                for sg, f in boundary(list(cell), nodes) if k < 3 else []:
                    key, o = oriented(f)
                    s += sg * o * chain.get(key, 0)
                if s != 0:
                    why.append(f'{name}: coboundary {s} on cell {cell}')
                    break
    for hom, coh in pairings:
        hs = sorted(n for n in values if n.startswith(hom) and re.fullmatch(re.escape(hom) + r'\d+', n))
        cs = sorted(n for n in values if n.startswith(coh) and re.fullmatch(re.escape(coh) + r'\d+', n))
        mat = [[sum(values[c].get(key, 0) * v for key, v in values[h].items()) for h in hs] for c in cs]
        if len(hs) != len(cs) or abs(det(mat)) != 1:
            why.append(f'pairing {hom} x {coh}: {mat} is not unimodular')
    return why


def det(m):
    if not m:
        return 1
    if len(m) == 1:
        return m[0][0]
    return sum((-1) ** j * m[0][j] * det([r[:j] + r[j + 1:] for r in m[1:]]) for j in range(len(m)))


if __name__ == '__main__':
    sys.exit(main())
