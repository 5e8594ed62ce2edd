#!/bin/sh
# Run the C unit tests (cmocka, TAP output) and the Octave tests; end with one
# summary line "N passed, N failed" and a non-zero exit on any failure.
# Usage: check.sh [c|octave|install|pkg|all]
#   install: make install + a C program built with pkg-config; pkg: the Octave package.
what=${1:-all}
BUILD=${BUILD:-build}
OCTAVE=${OCTAVE:-octave-cli}
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top" || exit 2
mkdir -p "$BUILD/logs"
pass=0
fail=0

if [ "$what" = all ] || [ "$what" = c ]; then
  echo "== C unit tests"
  for t in "$BUILD"/tests/test_*; do
    [ -x "$t" ] || continue
    log="$BUILD/logs/$(basename "$t").log"
    CMOCKA_MESSAGE_OUTPUT=TAP "$t" > "$log" 2>&1
    rc=$?
    p=$(grep -c '^ok ' "$log")
    f=$(grep -c '^not ok ' "$log")
    if [ $rc -ne 0 ] && [ "$f" -eq 0 ]; then
      f=1   # crashed or sanitizer abort without a TAP line
    fi
    pass=$((pass + p)); fail=$((fail + f))
    if [ "$f" -gt 0 ]; then
      echo "  FAIL $(basename "$t") ($p passed, $f failed): see $log"
      grep -A3 '^not ok ' "$log" | head -20
      [ $rc -ne 0 ] && tail -20 "$log"
    else
      echo "  ok   $(basename "$t") ($p)"
    fi
  done
fi

if [ "$what" = all ] || [ "$what" = octave ]; then
  echo "== Octave tests"
  n=2
  i=1
  while [ $i -le $n ]; do
    $OCTAVE --no-gui --norc --no-history --eval "addpath('$top/scripts'); gfst_run_tests('$BUILD/logs/octave-$i.log', $i, $n)" \
      > "$BUILD/logs/octave-$i.out" 2>&1 &
    i=$((i + 1))
  done
  wait
  i=1
  while [ $i -le $n ]; do
    out="$BUILD/logs/octave-$i.out"
    grep -v '^octave: ' "$out" | grep -v '^$'
    line=$(grep '^octave: [0-9]* passed, [0-9]* failed' "$out" | tail -1)
    if [ -z "$line" ]; then
      echo "  FAIL Octave shard $i did not finish: see $out"
      tail -20 "$out"
      fail=$((fail + 1))
    else
      p=$(echo "$line" | sed 's/octave: \([0-9]*\) passed.*/\1/')
      f=$(echo "$line" | sed 's/.* \([0-9]*\) failed/\1/')
      pass=$((pass + p)); fail=$((fail + f))
      if [ "$f" -gt 0 ]; then
        # each failing block: the lines from its '*****' header to the '!!!!!' verdict
        awk '/^>>> /{file=$0; n=0} n>0{print; n--; next} /^\*\*\*\*\* /{blk=""} {blk=blk $0 "\n"} /^!!!/{printf "%s\n%s", file, blk; blk=""; n=6}' \
          "$BUILD/logs/octave-$i.log" | head -80
      fi
    fi
    i=$((i + 1))
  done
fi

# one pass or fail per packaging check, its log in $BUILD/logs
run_one() {
  name=$1; shift
  log="$BUILD/logs/$name.log"
  if "$@" > "$log" 2>&1; then
    pass=$((pass + 1))
    echo "  ok   $(tail -1 "$log")"
  else
    fail=$((fail + 1))
    echo "  FAIL $name: see $log"
    tail -20 "$log"
  fi
}
if [ "$what" = all ] || [ "$what" = install ]; then
  echo "== C library install (make install, pkg-config)"
  run_one check-install sh scripts/check-install.sh
fi
if [ "$what" = all ] || [ "$what" = pkg ]; then
  echo "== Octave package (make dist, pkg install, pkg load)"
  v=$(sed -n 's/^#define GFST_VERSION "\(.*\)"/\1/p' include/gfst/gfst.h)
  run_one check-pkg sh -c "${MAKE:-make} -s dist && sh scripts/check-pkg.sh gfst-$v.tar.gz"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
