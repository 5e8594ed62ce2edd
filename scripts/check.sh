#!/bin/sh
# Run the C unit tests (cmocka, TAP output) and the Octave tests; end with one
# summary line "N passed, N failed" and a non-zero exit on any failure.
# Usage: check.sh [c|octave|layers|install|pkg|badinput|all]
#   all: the C and Octave tests under two OpenBLAS core types (GFST_CHECK_CORES), then
#   the packaging and bad-input checks once.
#   layers: the layers of blocks/ (scripts/include_graph.sh);
#   install: make install + a C program built with pkg-config; pkg: the Octave package;
#   badinput: a fixed sample of the bad-input matrix (BADINPUT_STRIDE, default 15).
what=${1:-all}
BUILD=${BUILD:-build}
OCTAVE=${OCTAVE:-octave-cli}
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top" || exit 2
mkdir -p "$BUILD/logs"
pass=0
fail=0

# the OpenBLAS kernels in use (OPENBLAS_CORETYPE, or the CPU's), as OpenBLAS reports them
blas_core() {
  if [ -x "$BUILD/openblas_core" ]; then "$BUILD/openblas_core"; else echo "unknown (no $BUILD/openblas_core)"; fi
}

# the C unit tests, their logs in $logs
run_c() {
  echo "== C unit tests"
  for t in "$BUILD"/tests/test_*; do
    [ -x "$t" ] || continue
    log="$logs/$(basename "$t").log"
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
}

# the Octave tests (two shards in parallel), their logs in $logs
run_octave() {
  echo "== Octave tests"
  n=2
  i=1
  while [ $i -le $n ]; do
    $OCTAVE --no-gui --norc --no-history --eval "addpath('$top/scripts'); gfst_run_tests('$logs/octave-$i.log', $i, $n)" \
      > "$logs/octave-$i.out" 2>&1 &
    i=$((i + 1))
  done
  wait
  i=1
  while [ $i -le $n ]; do
    out="$logs/octave-$i.out"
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
          "$logs/octave-$i.log" | head -80
      fi
    fi
    i=$((i + 1))
  done
}

# C and Octave tests once per OpenBLAS core type: results must not depend on the kernels.
# "all" runs them under each of GFST_CHECK_CORES (default: Haswell and, on an AVX-512 CPU,
# SkylakeX, otherwise Sandybridge), "c" and "octave" once under the environment's.
if [ "$what" = all ]; then
  if [ -z "${GFST_CHECK_CORES:-}" ]; then
    other=Sandybridge
    grep -q avx512f /proc/cpuinfo 2>/dev/null && other=SkylakeX
    GFST_CHECK_CORES="Haswell $other"
  fi
  core0=${OPENBLAS_CORETYPE-__unset__}
  for core in $GFST_CHECK_CORES; do
    logs="$BUILD/logs/$core"
    mkdir -p "$logs"
    export OPENBLAS_CORETYPE="$core"
    echo "== OpenBLAS core: $(blas_core) (OPENBLAS_CORETYPE=$core)"
    run_c
    run_octave
  done
  if [ "$core0" = __unset__ ]; then unset OPENBLAS_CORETYPE; else export OPENBLAS_CORETYPE="$core0"; fi
elif [ "$what" = c ] || [ "$what" = octave ]; then
  logs="$BUILD/logs"
  echo "== OpenBLAS core: $(blas_core) (OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset})"
  if [ "$what" = c ]; then run_c; else run_octave; fi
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
if [ "$what" = all ] || [ "$what" = layers ]; then
  echo "== Layers of blocks/ (scripts/include_graph.sh: no cycle, no edge upwards)"
  run_one check-layers sh scripts/include_graph.sh "$BUILD"
fi
if [ "$what" = all ] || [ "$what" = install ]; then
  echo "== C library install (make install, pkg-config)"
  run_one check-install sh scripts/check-install.sh
fi
if [ "$what" = all ] || [ "$what" = pkg ]; then
  echo "== Octave package (make dist, pkg install, pkg load)"
  v=$(sed -n 's/^#define GFST_VERSION "\(.*\)"/\1/p' include/gfst/gfst.h)
  run_one check-pkg sh -c "${MAKE:-make} -s dist && sh scripts/check-pkg.sh gfst-$v.tar.gz"
fi
if [ "$what" = all ] || [ "$what" = badinput ]; then
  # bad-input matrix (tests/badinput): a fixed sample here (every STRIDE-th case);
  # the whole matrix is make check-badinput
  stride=${BADINPUT_STRIDE:-15}
  echo "== Bad-input matrix (every ${stride}th case)"
  if $OCTAVE --no-gui --norc --no-history --eval "addpath('$top/tests/badinput'); exit(~gfst_badinput_check($stride))" \
      > "$BUILD/logs/badinput.out" 2>&1; then
    pass=$((pass + 1))
    tail -3 "$BUILD/logs/badinput.out"
  else
    fail=$((fail + 1))
    echo "  FAIL bad-input matrix: see $BUILD/logs/badinput.out"
    grep '^NEW\|^total' "$BUILD/logs/badinput.out" | head -40
  fi
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ] && [ "$pass" -gt 0 ]
