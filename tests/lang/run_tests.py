#!/usr/bin/env python3
"""Runs the script tests of tests/lang: every <feature>/<case>.geo states what geovm must
do in comments, and this runner checks it.

  // expect: TEXT                  the next line geovm prints on stdout (Printf output)
  // expect error line N: TEXT     geovm stops with exit status 1 and prints
                                   "Error   : '<file>', line N, column C: TEXT"
  // expect error: TEXT            an "Error   : ..." line contains TEXT (exit status 1)
  // expect warning: TEXT          stderr has a line "Warning : ...TEXT..."
  // expect status: N              the exit status (default 0, 1 with an error)
  // args: FLAGS                   command-line flags (default -parse_and_exit)
  // stdin                         the file is given on standard input, not as an argument

A case with a CASE.bytecode file beside it is a golden test of `geovm CASE.geo
-dump_bytecode` (--update rewrites the golden files). Folders syntax/ and ast/ belong to
the front end's own tests and files whose name starts with '_' are helpers (included by
other cases), all skipped here.

  run_tests.py --bin build/bin/geovm [--dir tests/lang] [--filter REGEX] [--update]"""
import argparse, os, re, shlex, subprocess, sys

SKIP_DIRS = {'syntax', 'ast'}


def cases(root, filt):
    for dirpath, dirnames, files in os.walk(root):
        rel = os.path.relpath(dirpath, root)
        if rel.split(os.sep)[0] in SKIP_DIRS:
            continue
        for f in sorted(files):
            if f.endswith('.geo') and not f.startswith('_'):
                p = os.path.join(dirpath, f)
                if not filt or re.search(filt, p):
                    yield p


def check(bin_, path, update):
    text = open(path, encoding='utf-8', errors='replace').read()
    d, name = os.path.split(path)
    golden = path[:-4] + '.bytecode'
    if os.path.exists(golden):
        p = subprocess.run([bin_, name, '-dump_bytecode'], cwd=d, capture_output=True, text=True, timeout=60)
        if p.returncode != 0:
            return [f'-dump_bytecode failed ({p.returncode}): {p.stderr.strip()}']
        if update:
            open(golden, 'w').write(p.stdout)
            return []
        if p.stdout != open(golden).read():
            import difflib
            diff = difflib.unified_diff(open(golden).read().splitlines(), p.stdout.splitlines(),
                                        'expected', 'got', lineterm='')
            return ['bytecode differs from ' + os.path.basename(golden)] + list(diff)[:40]
        return []
    expect_out, expect_err, expect_warn = [], [], []
    status, args, use_stdin = None, ['-parse_and_exit'], False
    for line in text.splitlines():
        m = re.search(r'//\s*expect:\s?(.*)$', line)
        if m: expect_out.append(m.group(1).rstrip())
        m = re.search(r'//\s*expect error line (\d+):\s*(.*)$', line)
        if m: expect_err.append((int(m.group(1)), m.group(2).strip()))
        m = re.search(r'//\s*expect error:\s*(.*)$', line)
        if m: expect_err.append((None, m.group(1).strip()))
        m = re.search(r'//\s*expect warning:\s*(.*)$', line)
        if m: expect_warn.append(m.group(1).strip())
        m = re.search(r'//\s*expect status:\s*(\d+)', line)
        if m: status = int(m.group(1))
        m = re.search(r'//\s*args:\s*(.*)$', line)
        if m: args = shlex.split(m.group(1))
        if re.search(r'//\s*stdin\s*$', line): use_stdin = True
    if status is None:
        status = 1 if expect_err else 0
    cmd = [bin_] + ([] if use_stdin else [name]) + args
    p = subprocess.run(cmd, cwd=d, capture_output=True, text=True, timeout=60,
                       input=text if use_stdin else '')
    problems = []
    out = [l.rstrip() for l in p.stdout.splitlines() if not re.match(r'^(Info|Warning|Error)\s*:', l)]
    if out != expect_out:
        problems.append('stdout differs:')
        for i in range(max(len(out), len(expect_out))):
            e = expect_out[i] if i < len(expect_out) else '<nothing>'
            g = out[i] if i < len(out) else '<nothing>'
            if e != g: problems.append(f'  line {i + 1}: expected {e!r}, got {g!r}')
    if p.returncode != status:
        problems.append(f'exit status {p.returncode}, expected {status}')
    errs = [l for l in (p.stderr + p.stdout).splitlines() if l.startswith('Error')]
    for ln, msg in expect_err:
        if ln is None:
            if not any(msg in l for l in errs): problems.append(f'no error with {msg!r}; errors: {errs}')
            continue
        pat = re.compile(r"^Error   : '[^']*', line %d, column \d+: (.*)$" % ln)
        if not any((m := pat.match(l)) and msg in m.group(1) for l in errs):
            problems.append(f'no error at line {ln} with {msg!r}; errors: {errs}')
    if not expect_err and errs:
        problems.append(f'unexpected errors: {errs}')
    warns = [l for l in p.stderr.splitlines() if l.startswith('Warning')]
    for msg in expect_warn:
        if not any(msg in w for w in warns):
            problems.append(f'no warning with {msg!r}; warnings: {warns}')
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--bin', required=True)
    ap.add_argument('--dir', default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument('--filter')
    ap.add_argument('--update', action='store_true')
    a = ap.parse_args()
    bin_ = os.path.abspath(a.bin)
    failed = total = 0
    for c in cases(a.dir, a.filter):
        total += 1
        problems = check(bin_, c, a.update)
        if problems:
            failed += 1
            print(f'FAIL {os.path.relpath(c, a.dir)}')
            for pr in problems: print('     ' + pr)
    print(f'{total - failed} passed, {failed} failed')
    sys.exit(1 if failed or total == 0 else 0)


if __name__ == '__main__':
    main()
