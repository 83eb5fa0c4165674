#!/usr/bin/env bash
# Self-test of scripts/long-functions: in a scratch file, a 151-line function, a
# 150-line one, a multi-line signature and a member defined in a class body; only the
# long ones are listed, and --check fails on them.
set -euo pipefail
root=$1
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
body() { for ((i = 0; i < $1; i++)); do echo "  x += $i;  // {"; done; }
{
  echo "// scratch"; echo "namespace n {"
  echo "int longOne(int x) {"; body 149; echo "}"
  echo "int shortOne(int x) {"; body 148; echo "}"
  echo "static int wrapped(int x,"; echo "                   int y) {"; body 150; echo "}"
  echo "struct S {"; echo "  int member(int x) {"; body 160; echo "  }"; echo "};"
  echo "}  // namespace n"
} >"$dir/a.cpp"
out=$(python3 "$root/scripts/long-functions" "$dir/a.cpp")
echo "$out"
expected="$dir/a.cpp:3: longOne: 151 lines
$dir/a.cpp:304: wrapped: 153 lines
$dir/a.cpp:458: member: 162 lines"
[ "$out" = "$expected" ] || { echo "unexpected listing; expected:"; echo "$expected"; exit 1; }
if python3 "$root/scripts/long-functions" --check "$dir/a.cpp" >/dev/null 2>&1; then
  echo "--check passed on long functions"; exit 1
fi
echo ok
