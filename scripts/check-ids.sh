#!/bin/sh
# Every gfst:<id> raised or warned in the sources is listed in DEVELOPING.md.
cd "$(dirname "$0")/.." || exit 2
rc=0
for id in $(grep -ohE "gfst:[A-Za-z]+" octave/*.m octave/private/*.m mex/*.c mex/*.h src/*.c blocks/*.c | sort -u); do
  grep -q "\`${id#gfst:}\`\|\`$id\`" DEVELOPING.md || { echo "DEVELOPING.md does not list the error id $id"; rc=1; }
done
exit $rc
