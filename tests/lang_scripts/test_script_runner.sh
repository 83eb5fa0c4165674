#!/usr/bin/env bash
# Tests tests/lang/test.py itself on cases written here: a case passes only through what
# geovm does in this run (a stale out/ file from an earlier run in the case's folder does
# not make a broken command pass), and each kind of wrong expectation fails.
#   test_script_runner.sh RUNNER GEOVM
set -uo pipefail
runner=${1:?usage: test_script_runner.sh RUNNER GEOVM}
geovm=${2:?usage: test_script_runner.sh RUNNER GEOVM}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_run STATUS NAME BIN [runner args]: the runner's exit status on $tmp/cases.
expect_run() {
  local want=$1 name=$2 bin=$3
  shift 3
  local out
  out=$(python3 "$runner" --bin "$bin" --dir "$tmp/cases" "$@" 2>&1)
  local got=$?
  [ "$got" = "$want" ] || fail "$name: runner exit status $got, expected $want: $out"
}

# A case that writes a file and checks it is there, with the file already present in the
# checkout from an "earlier run".
mkdir -p "$tmp/cases/files/out"
cat >"$tmp/cases/files/writes.geo" <<'GEO'
CreateDir "out";
Printf("data") > "out/made.txt";
Printf("%g", FileExists("out/made.txt")); // expect: 1
GEO
echo data >"$tmp/cases/files/out/made.txt"
# A broken geovm: writes nothing, but would see the stale file if run in the checkout.
cat >"$tmp/broken" <<'SH'
#!/usr/bin/env bash
[ -f out/made.txt ] && echo 1 || echo 0
SH
chmod +x "$tmp/broken"
expect_run 1 "broken command with a stale out/ file" "$tmp/broken"
expect_run 0 "working geovm" "$geovm"
[ -f "$tmp/cases/files/out/made.txt" ] && [ "$(ls "$tmp/cases/files/out")" = made.txt ] ||
  fail "the runner touched the checkout's out/ folder"
[ "$(ls "$tmp/cases/files")" = "$(printf 'out\nwrites.geo')" ] || fail "the run left files in the checkout"
rm -rf "$tmp/cases/files"

# case NAME TEXT: a one-case folder.
case_file() { rm -rf "$tmp/cases"; mkdir -p "$tmp/cases/f"; printf '%s\n' "$2" >"$tmp/cases/f/$1"; }

case_file ok.geo 'Printf("%g", 6 * 7); // expect: 42'
expect_run 0 "right output" "$geovm"
case_file out.geo 'Printf("%g", 6 * 7); // expect: 41'
expect_run 1 "wrong output" "$geovm"
case_file missing_out.geo 'x = 1; // expect: 1'
expect_run 1 "output expected, none printed" "$geovm"
case_file err.geo 'x = 1;
y = z; // expect error line 2, column 5: Unknown variable '"'z'"
expect_run 0 "right error" "$geovm"
case_file err_col.geo 'x = 1;
y = z; // expect error line 2, column 1: Unknown variable '"'z'"
expect_run 1 "error at the wrong column" "$geovm"
case_file err_msg.geo 'y = z; // expect error line 1, column 1: Unknown variable'
expect_run 1 "error message not exact" "$geovm"
case_file unexpected.geo 'y = z;'
expect_run 1 "unexpected error" "$geovm"
case_file typo.geo 'x = 1; // expect 1'
expect_run 1 "misspelt directive" "$geovm"
case_file syntax.geo '// args: -check_syntax
x = = 1; // expect error line 2, column 5: syntax error near '"'='"
expect_run 0 "syntax error quoted with a caret" "$geovm"
case_file status.geo 'Exit 3; // expect status: 3'
expect_run 0 "exit status" "$geovm"
case_file status2.geo 'Exit 2; // expect status: 3'
expect_run 1 "wrong exit status" "$geovm"
# Golden files: a stale golden file fails; --update rewrites it, then it passes.
case_file g.geo 'x = 1 + 2;'
echo "stale" >"$tmp/cases/f/g.ast"
expect_run 1 "stale golden file" "$geovm"
expect_run 0 "--update" "$geovm" --update
grep -q . "$tmp/cases/f/g.ast" && ! grep -q stale "$tmp/cases/f/g.ast" || fail "--update did not rewrite g.ast"
expect_run 0 "updated golden file" "$geovm"
rm -rf "$tmp/cases"; mkdir -p "$tmp/cases"
expect_run 1 "no case at all" "$geovm"

[ $failures -eq 0 ] && echo "script runner: all cases pass" || echo "script runner: $failures failure(s)"
[ $failures -eq 0 ]
