#!/usr/bin/env python3
"""Faults (issue 22). Huge garbage given as a script: a 2 GiB file of NUL bytes is
refused at its first byte without being read into memory, a 5 GiB one (past the 32-bit
offsets of the front end) before anything is read (both files sparse: no disk space).
Outputs that cannot be written (a missing folder, a read-only file, a folder) are refused
before anything is read or meshed, the read-only file left as it was. A full disk (the
file size limit) while the mesh is written is an error, with the previous output file
intact and no temporary file left.

  faults.py --bin build/bin/geovm"""
import argparse
import os
import resource
import subprocess
import sys
import tempfile

SQUARE = '''Point(1) = {0, 0, 0, 0.01}; Point(2) = {1, 0, 0, 0.01}; Point(3) = {1, 1, 0, 0.01};
Point(4) = {0, 1, 0, 0.01}; Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
'''


def run(bin_, path):
    p = subprocess.run([bin_, path, '-0'], capture_output=True, text=True, timeout=120,
                       errors='replace')
    return p.returncode, [l for l in p.stderr.splitlines() if l.startswith('Error')]


def unwritable_outputs(bin_, d, problems):
    geo = os.path.join(d, 'square.geo')
    with open(geo, 'w') as f:
        f.write(SQUARE)
    readonly = os.path.join(d, 'readonly.msh')
    with open(readonly, 'w') as f:
        f.write('old')
    os.chmod(readonly, 0o444)
    os.mkdir(os.path.join(d, 'folder.msh'))
    cases = [(os.path.join(d, 'missing', 'x.msh'), "cannot create '{}': No such file or directory"),
             (readonly, "cannot write '{}': the file is read-only"),
             (os.path.join(d, 'folder.msh'), "cannot write '{}': it is a folder")]
    for out, msg in cases:
        p = subprocess.run([bin_, geo, '-2', '-o', out], capture_output=True, text=True, timeout=120)
        errors = [l for l in p.stderr.splitlines() if l.startswith('Error')]
        want = 'Error   : ' + msg.format(out)
        if p.returncode != 1 or errors != [want]:
            problems.append(f'-o {out}: status {p.returncode}, errors {errors}, expected [{want}]')
        if 'Meshing' in p.stderr or 'Reading' in p.stderr:
            problems.append(f'-o {out}: refused only after reading or meshing')
    with open(readonly) as f:
        if f.read() != 'old':
            problems.append('the read-only output was changed')


def full_disk(bin_, d, problems):
    geo = os.path.join(d, 'square.geo')
    out = os.path.join(d, 'full.msh')
    with open(out, 'w') as f:
        f.write('old')

    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (1 << 16, 1 << 16))

    p = subprocess.run([bin_, geo, '-2', '-o', out], capture_output=True, text=True, timeout=120,
                       preexec_fn=limit)
    errors = [l for l in p.stderr.splitlines() if l.startswith('Error')]
    if p.returncode != 1 or len(errors) != 1 or "error while writing '" + out + "'" not in errors[0]:
        problems.append(f'full disk: status {p.returncode}, errors {errors}')
    with open(out) as f:
        if f.read() != 'old':
            problems.append('full disk: the previous output file was changed')
    left = [n for n in os.listdir(d) if n.startswith('full.msh') and n != 'full.msh']
    if left:
        problems.append(f'full disk: temporary files left: {left}')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--bin', required=True)
    # AddressSanitizer builds: its interceptors read the shadow of the whole mapped input
    # (1/8 of its size, 256 MB for 2 GiB), so the peak-memory bound is not checked.
    ap.add_argument('--sanitized', action='store_true')
    a = ap.parse_args()
    problems = []
    with tempfile.TemporaryDirectory() as d:
        nul = os.path.join(d, 'nul.geo')
        with open(nul, 'wb') as f:
            f.truncate(2 << 30)
        rc, errors = run(a.bin, nul)
        rss_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
        want = f"Error   : '{nul}', line 1, column 1: unexpected character (NUL byte)"
        if rc != 1 or errors != [want]:
            problems.append(f'2 GiB of NUL bytes: status {rc}, errors {errors}, expected [{want}]')
        if rss_mb > 200 and not a.sanitized:
            problems.append(f'2 GiB of NUL bytes: peak memory {rss_mb:.0f} MB (the file was read)')
        big = os.path.join(d, 'big.geo')
        with open(big, 'wb') as f:
            f.truncate(5 << 30)
        rc, errors = run(a.bin, big)
        want = (f"Error   : Cannot read file '{big}': {5 << 30} bytes, more than the "
                f"{0xfffffff0} a script may have")
        if rc != 1 or errors != [want]:
            problems.append(f'5 GiB file: status {rc}, errors {errors}, expected [{want}]')
        os.unlink(nul)
        os.unlink(big)
        unwritable_outputs(a.bin, d, problems)
        full_disk(a.bin, d, problems)
    for p in problems:
        print('FAIL ' + p)
    print('faults: ' + ('ok' if not problems else f'{len(problems)} problems'))
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
