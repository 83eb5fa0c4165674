#!/usr/bin/env python3
"""Signals in batch mode (issue 22): SIGINT or SIGTERM stops a runaway script at its next
loop iteration with "Interrupted" at the loop's line and exit status 1; one that arrives
while a long command runs (meshing) ends geovm one second later with a message, as the
signal would; a geovm killed while TetGen runs in its child leaves no child and no output
file behind.

  signals.py --bin build/bin/geovm"""
import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time

LOOP = 'For i In {1:1e18}\n  x = i;\nEndFor\n'
# A cube meshed at -3 fine enough for TetGen to run for seconds.
CUBE = '''Mesh.MeshSizeMax = 0.012;
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Extrude {0, 0, 1} { Surface{1}; }
'''


def children(pid):
    try:
        with open(f'/proc/{pid}/task/{pid}/children') as f:
            return [int(x) for x in f.read().split()]
    except OSError:
        return []


def alive(pid):
    try:
        with open(f'/proc/{pid}/stat') as f:
            return f.read().split(')')[-1].split()[0] != 'Z'
    except OSError:
        return False


def stop_loop(bin_, d, sig, problems):
    path = os.path.join(d, 'loop.geo')
    with open(path, 'w') as f:
        f.write(LOOP)
    p = subprocess.Popen([bin_, path, '-0'], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(1.0)
    p.send_signal(sig)
    try:
        _, err = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        problems.append(f'{signal.Signals(sig).name}: the loop did not stop')
        return
    errors = [l for l in err.splitlines() if l.startswith('Error')]
    want = f"Error   : '{path}', line 2, column 3: Interrupted"
    if p.returncode != 1 or errors != [want]:
        problems.append(f'{signal.Signals(sig).name}: status {p.returncode}, errors {errors}, expected [{want}]')


# A square meshed fine enough for `Mesh 2;` to run for many seconds.
FINE_SQUARE = '''Mesh.MeshSizeMax = 0.0007;
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Mesh 2;
Save "fine.msh";
'''


def stop_long_command(bin_, d, problems):
    path = os.path.join(d, 'fine.geo')
    with open(path, 'w') as f:
        f.write(FINE_SQUARE)
    p = subprocess.Popen([bin_, path, '-0'], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(1.5)
    if p.poll() is not None:
        problems.append(f'long command: the run ended before the signal (status {p.returncode})')
        return
    sent = time.time()
    p.send_signal(signal.SIGTERM)
    try:
        _, err = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        problems.append('long command: SIGTERM did not end the run within 30 s')
        return
    took = time.time() - sent
    want = 'Error   : Interrupted (the running command did not stop within 1 s)'
    if p.returncode != -signal.SIGTERM or want not in err.splitlines():
        problems.append(f'long command: status {p.returncode}, stderr tail {err.splitlines()[-2:]}')
    if took > 10:
        problems.append(f'long command: ended {took:.1f} s after SIGTERM')
    if [n for n in os.listdir(d) if n.startswith('fine.msh')]:
        problems.append('long command: an output file was left')


def kill_while_meshing(bin_, d, problems):
    path = os.path.join(d, 'cube.geo')
    with open(path, 'w') as f:
        f.write(CUBE)
    p = subprocess.Popen([bin_, path, '-3', '-o', os.path.join(d, 'cube.msh')],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    child, deadline = None, time.time() + 120
    while child is None and p.poll() is None and time.time() < deadline:
        kids = children(p.pid)
        child = kids[0] if kids else None
        time.sleep(0.02)
    if child is None:
        p.kill()
        p.wait()
        problems.append('no TetGen child was seen (the run ended first)')
        return
    p.kill()
    p.wait()
    for _ in range(200):
        if not alive(child):
            break
        time.sleep(0.01)
    if alive(child):
        os.kill(child, signal.SIGKILL)
        problems.append('the TetGen child outlived its killed parent')
    left = [n for n in os.listdir(d) if n.startswith('cube.msh')]
    if left:
        problems.append(f'files left by the killed run: {left}')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--bin', required=True)
    a = ap.parse_args()
    problems = []
    with tempfile.TemporaryDirectory() as d:
        stop_loop(a.bin, d, signal.SIGINT, problems)
        stop_loop(a.bin, d, signal.SIGTERM, problems)
        stop_long_command(a.bin, d, problems)
        kill_while_meshing(a.bin, d, problems)
    for p in problems:
        print('FAIL ' + p)
    print('signals: ' + ('ok' if not problems else f'{len(problems)} problems'))
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
