#!/bin/sh
# The Octave package: pkg install TARBALL into a temporary prefix (with its own package
# list), then in a fresh octave-cli pkg load gfst, check help gfst and the version, run
# examples/quick_start.m from the installed doc/examples, and pkg test gfst (every test
# block of the installed functions, with control loaded).
# First checks INDEX and octave/gfst.m against octave/gfst_*.m, and the error ids.
set -e
tarball=$1
OCTAVE=${OCTAVE:-octave-cli}
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
sh scripts/check-ids.sh
$OCTAVE --no-gui --norc --no-history --eval "addpath('scripts'); exit (~gfst_contents ('check'))"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp "$tarball" "$tmp/"
cd "$tmp"
setup="pkg prefix '$tmp/pkgs' '$tmp/pkgs'; pkg local_list '$tmp/octave_packages';"
t0=$(date +%s)
$OCTAVE --no-gui --norc --no-history --eval "$setup pkg install -local $(basename "$tarball")" > install.log 2>&1 || {
  echo "check-pkg: pkg install failed:"; tail -30 install.log; exit 1; }
t1=$(date +%s)
cat > smoke.m <<'EOS'
pkg load gfst
if ~isempty (pkg ('list', 'control')), pkg load control; end
d = pkg ('describe', 'gfst');
printf ('gfst %s loaded from %s\n', d{1}.version, fileparts (which ('gfst_sscs')));
assert (strcmp (gfst (), d{1}.version));
assert (~isempty (strfind (evalc ('help gfst'), 'gfst_flutter_pk')));
assert (~isempty (strfind (which ('gfst_sscs'), [filesep 'pkgs' filesep])));
% the examples ship in doc/examples with their private helpers; the quick start runs there
l = pkg ('list', 'gfst');
ex = fullfile (l{1}.dir, 'doc', 'examples');
assert (exist (fullfile (ex, 'private', 'example_path.m'), 'file') == 2);
assert (exist (fullfile (ex, 'c', 'gfst_rt_loop.c'), 'file') == 2);
run (fullfile (ex, 'quick_start.m'));
assert (abs (rc.Vf / ri.Vf - 1) < 0.01);
pkg test gfst
EOS
$OCTAVE --no-gui --norc --no-history --eval "$setup source ('smoke.m')" > smoke.log 2>&1 || {
  echo "check-pkg: smoke test failed:"; tail -30 smoke.log; exit 1; }
sed -n '1p' smoke.log
grep -A3 '^Summary' smoke.log | grep -q 'FAIL *0$' || { echo "check-pkg: pkg test gfst failed:"; grep -B2 -A12 '!!!!!' fntests.log | head -60; exit 1; }
pass=$(sed -n 's/^ *PASS *\([0-9]*\)$/\1/p' smoke.log)
[ "${pass:-0}" -gt 0 ] || { echo "check-pkg: pkg test gfst ran no tests"; tail -20 smoke.log; exit 1; }
echo "check-pkg: pkg test gfst: $pass passed, 0 failed"
echo "check-pkg: $(basename "$tarball") installed in $((t1 - t0)) s, loaded and tested: ok"
