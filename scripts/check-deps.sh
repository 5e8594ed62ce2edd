#!/bin/sh
# Quick check (no dpkg, no apt) that what scripts/packages.txt lists is there; name the
# Debian packages that are missing and how to install them.  Installs nothing.
here=$(dirname "$0")
CC=${CC:-cc}
missing=""
octpkgs=""
while read -r pkg probe; do
  case "$pkg" in ''|'#'*) continue ;; esac
  kind=${probe%%:*}
  what=${probe#*:}
  ok=1
  case "$kind" in
    cmd) command -v "$what" > /dev/null 2>&1 || ok=0 ;;
    h) echo "#include <$what>" | $CC -E -x c - > /dev/null 2>&1 || ok=0 ;;
    file) [ -e "$what" ] || ok=0 ;;
    octpkg) octpkgs="$octpkgs $pkg:$what" ;;
    optional) ;;   # used when present (e.g. octave-parallel for gfst_model_error), not required
    *) ;;   # no probe given: not checked
  esac
  [ $ok -eq 1 ] || missing="$missing $pkg"
done < "$here/packages.txt"
if [ -n "$octpkgs" ] && command -v octave-cli > /dev/null 2>&1; then
  names=""
  for p in $octpkgs; do names="$names '${p#*:}'"; done
  have=$(octave-cli --no-gui --norc --no-history --eval \
    "c = {$names}; for i = 1:numel (c), if ~isempty (pkg ('list', c{i})), printf ('%s ', c{i}); end, end" 2>/dev/null)
  for p in $octpkgs; do
    case " $have " in *" ${p#*:} "*) ;; *) missing="$missing ${p%%:*}" ;; esac
  done
fi
[ -z "$missing" ] && exit 0
echo "check-deps: missing Debian packages:$missing" >&2
echo "check-deps: install them with 'make deps' (as root), or:" >&2
echo "  apt-get update && apt-get install -y --no-install-recommends$missing" >&2
exit 1
