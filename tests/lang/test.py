#!/usr/bin/env python3
"""The one runner of geovm's script tests (in the style of Wren's util/test.py). Every
tests/lang/<feature>/<case>.geo (or .pos) states in comments what geovm must do, and the
runner checks it:

  // expect: TEXT                           the next line geovm prints on stdout (Printf
                                            output; Info/Warning/Error lines are not stdout)
  // expect error line L, column C: TEXT    geovm prints exactly
                                            "Error   : '<case file>', line L, column C: TEXT"
                                            (with -check_syntax: then the source line L and
                                            a caret under column C)
  // expect error: TEXT                     an error line reads exactly "Error   : TEXT"
                                            (errors located in other files, or nowhere)
  // expect warning: TEXT                   a warning line contains TEXT
  // expect status: N                       the exit status (default: 1 with an expected
                                            error, else 0)
  // args: FLAGS                            command-line flags (default -parse_and_exit)
  // stdin                                  the case is given on standard input

Any error not expected fails the case. A case with a golden file beside it is compared
with geovm's dump of it instead: CASE.ast with `geovm CASE -dump_ast`, CASE.bytecode with
`geovm CASE -dump_bytecode`; --update rewrites the golden files (review the diff).

Each case runs in a fresh temporary copy of its feature folder (tests/lang/<feature>/,
without any out/ folder: cases write their files under out/), so no case can pass on
files left by an earlier run. Files whose name starts with '_' are helpers (included by
other cases), not cases.

  test.py --bin build/bin/geovm [--dir tests/lang] [--filter REGEX] [--update] [-v]"""
import argparse
import difflib
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

CASE_EXT = ('.geo', '.pos')
GOLDEN = (('.ast', '-dump_ast'), ('.bytecode', '-dump_bytecode'))
LOG_LINE = re.compile(r'^(Info|Warning|Error)\s*:')
DIRECTIVES = [
    ('out', re.compile(r'//\s*expect:\s?(.*)$')),
    ('located', re.compile(r'//\s*expect error line (\d+), column (\d+):\s?(.*)$')),
    ('error', re.compile(r'//\s*expect error:\s?(.*)$')),
    ('warning', re.compile(r'//\s*expect warning:\s?(.*)$')),
    ('status', re.compile(r'//\s*expect status:\s*(\d+)\s*$')),
    ('args', re.compile(r'//\s*args:\s*(.*)$')),
    ('stdin', re.compile(r'//\s*stdin\s*$')),
]
# A comment that looks like a directive but is none of the above is a mistake in the case.
LOOKS_LIKE = re.compile(r'//\s*(expect\b|args\b)')


def cases(root, filt, exclude=None):
    for dirpath, dirnames, files in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if d != 'out' and d != '__pycache__')
        for f in sorted(files):
            if f.endswith(CASE_EXT) and not f.startswith('_'):
                p = os.path.join(dirpath, f)
                rel = os.path.relpath(p, root)
                if (not filt or re.search(filt, rel)) and not (exclude and re.search(exclude, rel)):
                    yield p


class Case:
    """The expectations read from one case's comments."""

    def __init__(self, text):
        self.out, self.located, self.errors, self.warnings, self.problems = [], [], [], [], []
        self.status, self.args, self.stdin = None, ['-parse_and_exit'], False
        for n, line in enumerate(text.splitlines(), 1):
            for kind, rx in DIRECTIVES:
                m = rx.search(line)
                if m:
                    self.add(kind, m)
                    break
            else:
                if LOOKS_LIKE.search(line):
                    self.problems.append(f'line {n}: unknown directive: {line.strip()}')
        if self.status is None:
            self.status = 1 if self.located or self.errors else 0

    def add(self, kind, m):
        if kind == 'out':
            self.out.append(m.group(1).rstrip())
        elif kind == 'located':
            self.located.append((int(m.group(1)), int(m.group(2)), m.group(3).rstrip()))
        elif kind == 'error':
            self.errors.append(m.group(1).rstrip())
        elif kind == 'warning':
            self.warnings.append(m.group(1).strip())
        elif kind == 'status':
            self.status = int(m.group(1))
        elif kind == 'args':
            self.args = shlex.split(m.group(1))
        else:
            self.stdin = True


def fresh_copy(path, root):
    """Copies the case's feature folder (without out/ folders) to a new temporary folder;
    returns (temporary folder, the case's folder inside it)."""
    rel = os.path.relpath(path, root)
    feature = rel.split(os.sep)[0] if os.sep in rel else ''
    tmp = tempfile.mkdtemp(prefix='geovm-test-')
    shutil.copytree(os.path.join(root, feature), os.path.join(tmp, feature or 'cases'),
                    ignore=shutil.ignore_patterns('out', '__pycache__'))
    return tmp, os.path.join(tmp, feature or 'cases', os.path.dirname(rel)[len(feature) + 1:])


def run(bin_, cwd, args, stdin_text=''):
    return subprocess.run([bin_] + args, cwd=cwd, capture_output=True, text=True,
                          timeout=120, input=stdin_text)


def check_golden(bin_, path, cwd, golden, flag, update):
    name = os.path.basename(path)
    p = run(bin_, cwd, [name, flag])
    if p.returncode != 0:
        return [f'{flag} failed ({p.returncode}): {p.stderr.strip()}']
    if update:
        with open(golden, 'w') as f:
            f.write(p.stdout)
        return []
    with open(golden) as f:
        want = f.read()
    if p.stdout == want:
        return []
    diff = difflib.unified_diff(want.splitlines(), p.stdout.splitlines(), 'expected', 'got',
                                lineterm='')
    return [f'{flag} output differs from {os.path.basename(golden)}'] + list(diff)[:40]


def check_stdout(c, stdout):
    out = [l.rstrip() for l in stdout.splitlines() if not LOG_LINE.match(l)]
    if out == c.out:
        return []
    problems = ['stdout differs:']
    for i in range(max(len(out), len(c.out))):
        e = c.out[i] if i < len(c.out) else '<nothing>'
        g = out[i] if i < len(out) else '<nothing>'
        if e != g:
            problems.append(f'  line {i + 1}: expected {e!r}, got {g!r}')
    return problems


def check_errors(c, name, text, lines, stderr):
    """The expected errors are there, exactly, and no other; with -check_syntax each located
    one is followed by its source line and a caret under its column."""
    problems, matched = [], set()
    err_lines = stderr.splitlines()
    errs = [l for l in err_lines if l.startswith('Error')]
    for ln, col, msg in c.located:
        want = f"Error   : '{name}', line {ln}, column {col}: {msg}"
        if want not in errs:
            problems.append(f'no error {want!r}; errors: {errs}')
            continue
        matched.add(want)
        if '-check_syntax' in c.args:
            i = err_lines.index(want)
            quote = err_lines[i + 1:i + 3]
            source = lines[ln - 1] if 0 < ln <= len(lines) else ''
            caret = quote[1] if len(quote) > 1 else ''
            if quote[:1] != [source] or len(caret) != col or not caret.endswith('^') or caret[:-1].strip():
                problems.append(f'error at line {ln} not quoted with a caret under column {col}: {quote}')
    for msg in c.errors:
        want = f'Error   : {msg}'
        if want in errs:
            matched.add(want)
        else:
            problems.append(f'no error {want!r}; errors: {errs}')
    unexpected = [e for e in errs if e not in matched]
    if unexpected:
        problems.append(f'unexpected errors: {unexpected}')
    warns = [l for l in stderr.splitlines() if l.startswith('Warning')]
    for msg in c.warnings:
        if not any(msg in w for w in warns):
            problems.append(f'no warning with {msg!r}; warnings: {warns}')
    return problems


def check(bin_, path, root, update):
    with open(path, encoding='utf-8', errors='replace') as f:
        text = f.read()
    name = os.path.basename(path)
    tmp, cwd = fresh_copy(path, root)
    try:
        for ext, flag in GOLDEN:
            golden = os.path.splitext(path)[0] + ext
            if os.path.exists(golden):
                return check_golden(bin_, path, cwd, golden, flag, update)
        c = Case(text)
        if c.problems:
            return c.problems
        p = run(bin_, cwd, ([] if c.stdin else [name]) + c.args, text if c.stdin else '')
        # Errors and warnings go to stderr, but a script's messages may reach stdout too.
        problems = check_stdout(c, p.stdout)
        if p.returncode != c.status:
            problems.append(f'exit status {p.returncode}, expected {c.status}')
        problems += check_errors(c, '<stdin>' if c.stdin else name, text, text.splitlines(),
                                 p.stderr + '\n' + '\n'.join(l for l in p.stdout.splitlines()
                                                             if LOG_LINE.match(l)))
        return problems
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--bin', required=True, help='the geovm executable')
    ap.add_argument('--dir', default=os.path.dirname(os.path.abspath(__file__)),
                    help='the folder of the cases (default: this one)')
    ap.add_argument('--filter', help='only the cases whose path (below --dir) matches')
    ap.add_argument('--exclude', help='leave out the cases whose path (below --dir) matches')
    ap.add_argument('--update', action='store_true', help='rewrite the golden files')
    ap.add_argument('-v', '--verbose', action='store_true', help='name every case run')
    a = ap.parse_args()
    bin_, root = os.path.abspath(a.bin), os.path.abspath(a.dir)
    failed = total = 0
    for c in cases(root, a.filter, a.exclude):
        total += 1
        problems = check(bin_, c, root, a.update)
        if problems:
            failed += 1
            print(f'FAIL {os.path.relpath(c, root)}')
            for pr in problems:
                print('     ' + pr)
        elif a.verbose:
            print(f'pass {os.path.relpath(c, root)}')
    print(f'{total - failed} passed, {failed} failed')
    sys.exit(1 if failed or total == 0 else 0)


if __name__ == '__main__':
    main()
