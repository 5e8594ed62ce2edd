#!/bin/sh
# The Octave tests with MEX files built under AddressSanitizer and UBSan (against the
# sanitized libgfst of build/asan), libasan preloaded into octave-cli.  The MEX files
# go into a mirror tree build/asan-mex/root (links to the sources) so that the normal
# octave/private/*.mex stay untouched.  Fails on a failed test or on any sanitizer report.
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top" || exit 2
ASAN_BUILD=${ASAN_BUILD:-build/asan}
root=build/asan-mex/root
MKOCTFILE=${MKOCTFILE:-mkoctfile}
SAN="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
rm -rf "$root"
mkdir -p "$root/octave/private" "$root/build/logs"
ln -s "$top/scripts" "$root/scripts"
ln -s "$top/tests" "$root/tests"
for f in octave/*.m; do ln -s "$top/$f" "$root/$f"; done
for f in octave/private/*.m; do ln -s "$top/$f" "$root/$f"; done
for src in mex/gfst_*_mex.c; do
  out="$root/octave/private/$(basename "$src" .c).mex"
  CFLAGS="-std=c11 -D_DEFAULT_SOURCE -Wall -Wextra $SAN -fPIC -fopenmp" \
  LDFLAGS="-shared -Wl,-Bsymbolic -fsanitize=address,undefined" \
    $MKOCTFILE --mex -R2018a -Iinclude -Iblocks -Imex -o "$out" "$src" mex/gfst_mex.c \
    "$ASAN_BUILD/libgfst.a" -llapacke -lopenblas -lfftw3 -lm -fopenmp -lgomp || exit 1
  rm -f "$(basename "$src" .c).o" gfst_mex.o
done
asan=$(${CC:-gcc} -print-file-name=libasan.so)
# Octave's own allocations are not ours to judge: no leak check; reports go to log files
OCTAVE="env LD_PRELOAD=$asan ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:log_path=$top/$root/build/logs/asan \
UBSAN_OPTIONS=print_stacktrace=1:log_path=$top/$root/build/logs/ubsan octave-cli"
export OCTAVE
cd "$root" || exit 2
BUILD=build sh scripts/check.sh octave
rc=$?
reports=$(ls build/logs/asan.* build/logs/ubsan.* 2>/dev/null)
if [ -n "$reports" ]; then
  echo "sanitizer reports:"
  head -40 $reports
  exit 1
fi
echo "no sanitizer report"
exit $rc
