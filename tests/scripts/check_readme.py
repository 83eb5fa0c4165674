#!/usr/bin/env python3
"""Checks that README.md's tables say what geovm does: the command-line table lists
exactly the flags of `geovm -help`, and the output-format table lists exactly the
-format names geovm accepts, each marked "yes" when geovm writes a mesh in that format
(tried here on a meshed square) and "not yet" when it stops with an error.
  check_readme.py README GEOVM"""
import os
import re
import subprocess
import sys
import tempfile

SQUARE = ('Point(1)={0,0,0};Point(2)={1,0,0};Point(3)={1,1,0};Point(4)={0,1,0};'
          'Line(1)={1,2};Line(2)={2,3};Line(3)={3,4};Line(4)={4,1};'
          'Curve Loop(1)={1:4};Plane Surface(1)={1};')


def section(text, title):
    m = re.search(r'^## ' + re.escape(title) + r'\n(.*?)(?=^## |\Z)', text, re.S | re.M)
    if not m:
        sys.exit(f'check_readme: README has no "## {title}" section')
    return m.group(1)


def first_cells(sec):
    return [l.split('|')[1].strip() for l in sec.splitlines()
            if l.startswith('|') and not l.startswith('| ---') and len(l.split('|')) > 2]


def main():
    readme, geovm = sys.argv[1], os.path.abspath(sys.argv[2])
    text = open(readme, encoding='utf-8').read()
    problems = []

    # Flags: every `-x` in the first column of the command-line table.
    documented = set()
    for cell in first_cells(section(text, 'Command line'))[1:]:
        documented |= set(re.findall(r'`(--?[A-Za-z0-9_]*)', cell))
    help_text = subprocess.run([geovm, '-help'], capture_output=True, text=True).stdout
    flags = set(re.findall(r'^  (--?[A-Za-z0-9_]*)(?:\s|$)', help_text, re.M))
    if len(flags) < 20:
        problems.append(f'read only {len(flags)} flags from geovm -help')
    for f in sorted(flags - documented):
        problems.append(f'flag {f} (geovm -help) is not in the README\'s command-line table')
    for f in sorted(documented - flags):
        problems.append(f'flag {f} in the README\'s command-line table is not a geovm flag')

    # Formats: the README rows, then what geovm accepts and writes.
    rows = {}
    for l in section(text, 'Output formats').splitlines():
        cells = [c.strip() for c in l.split('|')[1:-1]]
        m = re.fullmatch(r'`([a-z0-9]+)`', cells[0]) if cells else None
        if m:
            rows[m.group(1)] = cells[-1]
    err = subprocess.run([geovm, '-format', 'no_such_format'], capture_output=True, text=True).stderr
    m = re.search(r'valid formats: ([^)]*)\)', err)
    if not m:
        sys.exit(f'check_readme: no list of formats in: {err}')
    names = [n.strip() for n in m.group(1).split(',')]
    for n in names:
        if n not in rows:
            problems.append(f'format {n} (accepted by -format) has no row in the README')
    for n in rows:
        if n not in names:
            problems.append(f'format {n} in the README is not accepted by -format')
    with tempfile.TemporaryDirectory() as tmp:
        for n in names:
            if n not in rows:
                continue
            out = os.path.join(tmp, f'{n}.msh' if n == 'auto' else f'{n}.out')
            p = subprocess.run([geovm, '-string', SQUARE, '-2', '-format', n, '-o', out, '-v', '1'],
                               capture_output=True, text=True, cwd=tmp)
            # neu: like gmsh 4.8.4, an empty file for a model without physical volumes
            written = (p.returncode == 0 and (os.path.getsize(out) > 0 or n == 'neu')
                       if os.path.exists(out) else False)
            if p.returncode == 0 and not written:
                problems.append(f'-format {n}: exit status 0 but no file written')
            want = 'yes' if written else 'not yet'
            if rows[n] != want:
                problems.append(f'format {n}: README says "{rows[n]}", geovm: "{want}" '
                                f'({p.stderr.strip()[:100]})')
    for pr in problems:
        print(pr)
    print(f'check_readme: {len(problems)} problem(s)' if problems else
          f'check_readme: {len(flags)} flags and {len(names)} formats as documented')
    sys.exit(1 if problems else 0)


if __name__ == '__main__':
    main()
