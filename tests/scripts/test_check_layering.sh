#!/usr/bin/env bash
# Tests scripts/check-layering on small trees: a clean one passes; each forbidden include,
# at any depth, is reported with its file and line and makes it fail.
#   test_check_layering.sh SOURCE_DIR
set -uo pipefail
src=${1:?usage: test_check_layering.sh SOURCE_DIR}
check="$src/scripts/check-layering"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# A clean tree: allowed includes only (stdlib may see mesh, lang may see vm...).
t="$tmp/clean"
mkdir -p "$t"/{common/numerics,lang,vm,stdlib,geometry/occ,mesh/io,post/render,repl,app}
echo '#include "common/log.h"'            >"$t/common/numerics/lin.h"
echo '#include "vm/value.h"'              >"$t/lang/compiler.cpp"
echo '#include "mesh/io/msh.h"'           >"$t/stdlib/natives.cpp"
echo '#include "geometry/model.h"'        >"$t/mesh/io/msh.h"
printf '#include <vector>\n#include "common/numerics/lin.h"\n' >"$t/post/render/view.cpp"
echo '#include "lang/runner.h"'           >"$t/repl/repl.cpp"
out=$("$check" "$t") || fail "clean tree rejected: $out"

# check_bad FILE INCLUDE: the tree with this one include added must fail, naming it.
check_bad() {
  local file=$1 inc=$2 b="$tmp/bad$failures$RANDOM"
  cp -r "$t" "$b"
  mkdir -p "$(dirname "$b/$file")"
  printf '// a file\n#include "%s"\n' "$inc" >>"$b/$file"
  if out=$("$check" "$b"); then
    fail "$file including $inc passed"
  elif ! grep -qF "$file:" <<<"$out" || ! grep -qF "$inc" <<<"$out"; then
    fail "$file including $inc: message does not name them: $out"
  fi
}
check_bad mesh/io/deep/writer.cpp stdlib/session.h
check_bad mesh/mesher.cpp vm/value.h
check_bad geometry/occ/shape.cpp lang/ast.h
check_bad post/render/image.cpp repl/repl.h
check_bad post/view.h stdlib/session.h
check_bad lang/compiler.cpp stdlib/session.h
check_bad lang/sub/x.cpp mesh/io/msh.h
check_bad lang/parser.cpp geometry/model.h
check_bad common/numerics/solve.h mesh/io/msh.h
check_bad common/log.cpp vm/value.h

[ $failures -eq 0 ] && echo "check-layering: all cases pass" || echo "check-layering: $failures failure(s)"
[ $failures -eq 0 ]
