#!/usr/bin/env python3
"""Times geovm against gmsh side by side, in one run, on the benchmark scripts of
../shared/bench (and any given .geo file), and prints the time ratios.

  bench/run.py [--geovm build/bin/geovm] [--gmsh gmsh] [--repeat 3] [--filter REGEX] [files...]
  bench/run.py --median --repeat 7 --geovm-flags=-check_syntax /tmp/p200k.geo  # the front end

Each script is run the way its kind needs (interpreter and geometry scripts with
-parse_and_exit, 2D and 3D scripts with -2 or -3 and an output mesh), the two programs
alternately --repeat times; the best wall-clock time and the best CPU time (user +
system) are kept for each program, and the ratios gmsh/geovm are printed (above 1: geovm
is faster; on a loaded machine the CPU ratio is the steadier one). With --median the
medians of the runs are printed instead (the ratios are the medians of the runs' ratios).
--geovm-flags replaces the flags geovm gets (gmsh keeps the script's), e.g. to time
geovm's parser alone (-check_syntax) against gmsh -parse_and_exit. A run that fails is
reported, never timed."""
import argparse, os, re, resource, shutil, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHARED = os.path.join(os.path.dirname(ROOT), 'shared', 'bench')

# How each shared benchmark is run: the flags after the file name.
MODES = {
    'loop.geo': ['-parse_and_exit'],
    'lists.geo': ['-parse_and_exit'],
    'points.geo': ['-parse_and_exit'],
    'square2d.geo': ['-2'],
    'plate_holes.geo': ['-2'],
    'cube3d.geo': ['-3'],
    'sphere_box.geo': ['-3'],
    'hex_layers.geo': ['-3'],
}


def flags_for(path):
    name = os.path.basename(path)
    if name in MODES: return MODES[name]
    head = open(path, errors='replace').readline()
    m = re.search(r'bench:\s*(.*)$', head)  # a file may say "// bench: -2 -algo del2d"
    return m.group(1).split() if m else ['-parse_and_exit']


def run_once(cmd, cwd, timeout):
    """Runs cmd once: (wall seconds, CPU seconds of the child (user + system), output), or
    (None, None, reason) when it fails."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, None, f'timeout after {timeout}s'
    dt = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    out = p.stdout.decode('utf-8', 'replace')
    if p.returncode != 0 or re.search(r'^Error\s*:', out, re.M):
        first = next((l for l in out.splitlines() if l.startswith('Error')), f'exit {p.returncode}')
        return None, None, first[:120]
    return dt, cpu, out


def time_pair(cmds, cwd, repeat, timeout):
    """Runs the programs' commands alternately `repeat` times (so both see the same machine
    load) and keeps each one's best wall and best CPU time: {prog: (wall, cpu, output)}."""
    best = {prog: (None, None, '') for prog in cmds}
    failed = set()
    for _ in range(repeat):
        for prog, cmd in cmds.items():
            if prog in failed: continue
            dt, cpu, out = run_once(cmd, cwd, timeout)
            if dt is None:
                best[prog] = (None, None, out)
                failed.add(prog)
                continue
            w, c, _ = best[prog]
            best[prog] = (dt if w is None else min(w, dt), cpu if c is None else min(c, cpu), out)
    return best


def median(xs):
    xs = sorted(xs)
    n = len(xs)
    return xs[n // 2] if n % 2 else (xs[n // 2 - 1] + xs[n // 2]) / 2


def time_median(cmds, cwd, repeat, timeout):
    """Runs the programs alternately `repeat` times; returns their median wall and CPU
    times ({prog: (wall, cpu)}), the medians of the per-run ratios gmsh/geovm (wall, CPU),
    and the first failure (or None)."""
    times = {prog: [] for prog in cmds}
    for _ in range(repeat):
        for prog, cmd in cmds.items():
            dt, cpu, out = run_once(cmd, cwd, timeout)
            if dt is None: return None, None, f'{prog}: {out}'
            times[prog].append((dt, cpu))
    ratio = lambda i: median([g[i] / v[i] for g, v in zip(times['gmsh'], times['geovm']) if v[i] > 0])
    med = {p: (median([t[0] for t in ts]), median([t[1] for t in ts])) for p, ts in times.items()}
    return med, (ratio(0), ratio(1)), None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--geovm', default=os.path.join(ROOT, 'build', 'bin', 'geovm'))
    ap.add_argument('--gmsh', default='gmsh')
    ap.add_argument('--repeat', type=int, default=3)
    ap.add_argument('--timeout', type=float, default=600)
    ap.add_argument('--filter')
    ap.add_argument('--extra', default='', help='extra flags given to both programs')
    ap.add_argument('--geovm-flags', help="geovm's flags instead of the script's (e.g. -check_syntax)")
    ap.add_argument('--median', action='store_true', help='print the medians of alternating runs')
    ap.add_argument('files', nargs='*')
    a = ap.parse_args()
    files = a.files or sorted(os.path.join(SHARED, f) for f in os.listdir(SHARED) if f.endswith('.geo'))
    if a.filter: files = [f for f in files if re.search(a.filter, f)]
    if not shutil.which(a.gmsh):
        sys.exit(f'no {a.gmsh} on the PATH (apt-get install gmsh)')
    work = tempfile.mkdtemp(prefix='bench-')
    print(f'{"script":<18} {"flags":<28} {"gmsh s":>9} {"geovm s":>9} {"ratio":>8}'
          f' {"gmsh cpu":>9} {"geovm cpu":>9} {"cpu ratio":>9}')
    for f in files:
        flags = flags_for(f) + a.extra.split()
        src = os.path.join(work, os.path.basename(f))
        shutil.copy(f, src)
        cmds = {}
        for prog, exe in (('gmsh', a.gmsh), ('geovm', a.geovm)):
            fl = a.geovm_flags.split() + a.extra.split() if prog == 'geovm' and a.geovm_flags else flags
            cmd = [exe, os.path.basename(f)] + fl + ['-nt', '1']
            if '-2' in fl or '-3' in fl: cmd += ['-o', f'{prog}.msh']
            cmds[prog] = cmd
        if a.geovm_flags: flags = flags + ['/'] + a.geovm_flags.split()
        if a.median:
            med, r, err = time_median(cmds, work, a.repeat, a.timeout)
            if err:
                print(f'{os.path.basename(f):<18} {" ".join(flags):<28} failed: {err}')
            else:
                (g, gc), (v, vc) = med['gmsh'], med['geovm']
                print(f'{os.path.basename(f):<18} {" ".join(flags):<28} {g:9.3f} {v:9.3f} {r[0]:7.1f}x'
                      f' {gc:9.3f} {vc:9.3f} {r[1]:8.1f}x')
            continue
        res = time_pair(cmds, work, a.repeat, a.timeout)
        (g, gc, _), (v, vc, _) = res['gmsh'], res['geovm']
        col = lambda x: f'{x:9.3f}' if x is not None else f'{"failed":>9}'
        ratio = lambda x, y: f'{x / y:7.1f}x' if x and y else f'{"-":>8}'
        print(f'{os.path.basename(f):<18} {" ".join(flags):<28} {col(g)} {col(v)} {ratio(g, v)}'
              f' {col(gc)} {col(vc)} {ratio(gc, vc):>9}')
        for prog in ('gmsh', 'geovm'):
            if res[prog][0] is None: print(f'    {prog}: {res[prog][2]}')
    shutil.rmtree(work, ignore_errors=True)


if __name__ == '__main__':
    main()
