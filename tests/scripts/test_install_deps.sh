#!/usr/bin/env bash
# Tests scripts/install-deps on a simulated machine: stand-in dpkg-query, apt-get, id and
# sudo come first on a PATH that holds nothing else but bash, so the real package manager
# is never touched. Each case states which packages are installed, whether we are root and
# whether sudo exists, then checks the commands install-deps ran and its exit status.
#   test_install_deps.sh SOURCE_DIR
set -uo pipefail
src=${1:?usage: test_install_deps.sh SOURCE_DIR}
script="$src/scripts/install-deps"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

# The package list, read from the script itself (one package per line in its array).
mapfile -t all < <(sed -n '/^packages=(/,/^)/p' "$script" | sed -e '1d;$d' -e 's/#.*//' | tr -s ' \t' '\n' | grep -v '^$')
[ ${#all[@]} -ge 10 ] || { echo "FAIL: read only ${#all[@]} packages from $script"; exit 1; }
for p in re2c lemon libtet1.5-dev libeigen3-dev libfmt-dev libgtest-dev libedit-dev libnanoflann-dev liblemon-dev libcairo2-dev libjpeg-dev fonts-urw-base35 libmetis-dev gmsh; do
  [[ " ${all[*]} " == *" $p "* ]] || { echo "FAIL: $p is not in the package list"; failures=$((failures + 1)); }
done

# make_machine DIR INSTALLED UID WITH_SUDO: the stand-ins, logging every call to DIR/calls.
make_machine() {
  local dir=$1 installed=$2 uid=$3 with_sudo=$4
  mkdir -p "$dir/bin"
  ln -s "$(command -v bash)" "$dir/bin/bash"
  : >"$dir/calls"
  # dpkg-query -W -f=FMT PKGS...: a status line for installed ones, exit 1 if any is unknown.
  cat >"$dir/bin/dpkg-query" <<STUB
#!$(command -v bash)
echo "dpkg-query \$*" >>"$dir/calls"
installed=" $installed "
shift 2
rc=0
for p in "\$@"; do
  if [[ "\$installed" == *" \$p "* ]]; then echo "installed \$p"
  else echo "dpkg-query: no packages found matching \$p" >&2; rc=1; fi
done
exit \$rc
STUB
  cat >"$dir/bin/apt-get" <<STUB
#!$(command -v bash)
echo "apt-get(uid=\${FAKE_UID:-$uid}) \$*" >>"$dir/calls"
exit \${FAKE_APT_STATUS:-0}
STUB
  cat >"$dir/bin/id" <<STUB
#!$(command -v bash)
[ "\$1" = -u ] && echo "\${FAKE_UID:-$uid}"
STUB
  if [ "$with_sudo" = yes ]; then
    cat >"$dir/bin/sudo" <<STUB
#!$(command -v bash)
echo "sudo \$*" >>"$dir/calls"
FAKE_UID=0 exec "\$@"
STUB
  fi
  chmod +x "$dir"/bin/*
}

# run_case NAME INSTALLED UID WITH_SUDO EXPECTED_STATUS EXPECTED_CALLS [STDERR_PATTERN]
run_case() {
  local name=$1 installed=$2 uid=$3 with_sudo=$4 want_status=$5 want_calls=$6 pattern=${7:-}
  local dir="$tmp/$name"
  make_machine "$dir" "$installed" "$uid" "$with_sudo"
  PATH="$dir/bin" bash "$script" >"$dir/out" 2>"$dir/err"
  local status=$?
  local calls
  calls=$(cat "$dir/calls")
  if [ "$status" != "$want_status" ]; then
    echo "FAIL $name: exit status $status, expected $want_status"; cat "$dir/err"; failures=$((failures + 1))
  fi
  if [ "$calls" != "$want_calls" ]; then
    echo "FAIL $name: commands run:"; echo "$calls"; echo "expected:"; echo "$want_calls"
    failures=$((failures + 1))
  fi
  if [ -n "$pattern" ] && ! grep -qF -- "$pattern" "$dir/err"; then
    echo "FAIL $name: stderr does not match '$pattern':"; cat "$dir/err"; failures=$((failures + 1))
  fi
  [ -s "$dir/out" ] && { echo "FAIL $name: wrote on stdout:"; cat "$dir/out"; failures=$((failures + 1)); }
  echo "case $name: status $status"
}

query="dpkg-query -W -f=\${db:Status-Status} \${Package}\n ${all[*]}"
flags="-y -qq --no-install-recommends"
some=("${all[@]:0:3}")            # installed in the "some missing" case
rest=("${all[@]:3}")

run_case all_missing "" 0 no 0 "$query
apt-get(uid=0) update -qq
apt-get(uid=0) install $flags ${all[*]}" "installing ${all[*]}"

run_case some_missing "${some[*]}" 0 no 0 "$query
apt-get(uid=0) update -qq
apt-get(uid=0) install $flags ${rest[*]}"

run_case all_present "${all[*]}" 0 no 0 "$query"
run_case all_present_not_root "${all[*]}" 1000 no 0 "$query"

run_case sudo "${some[*]}" 1000 yes 0 "$query
sudo apt-get update -qq
apt-get(uid=0) update -qq
sudo apt-get install $flags ${rest[*]}
apt-get(uid=0) install $flags ${rest[*]}"

run_case no_root_no_sudo "${some[*]}" 1000 no 1 "$query" \
  "apt-get install -y --no-install-recommends ${rest[*]}"

FAKE_APT_STATUS=100 run_case apt_fails "" 0 no 1 "$query
apt-get(uid=0) update -qq" "apt-get update' failed"

[ $failures -eq 0 ] && echo "install-deps: all cases pass" || echo "install-deps: $failures failure(s)"
[ $failures -eq 0 ]
