#!/bin/sh
# make install into a temporary prefix, then, from the C programs' side, the README's
# recipes for both examples/c programs:
#   shared: cc prog.c $(pkg-config --cflags --libs gfst) -Wl,-rpath,<libdir>
#   static: cc prog.c $(pkg-config --static --cflags --libs gfst-static)
# each run without LD_LIBRARY_PATH (the static one must not need libgfst.so); the
# public headers compile as C++ (g++); make uninstall leaves nothing.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
CC=${CC:-cc}
CXX=${CXX:-g++}
make -s install PREFIX="$tmp/usr" > /dev/null
v=$(sed -n 's/^#define GFST_VERSION "\(.*\)"/\1/p' include/gfst/gfst.h)
so=$(readelf -d "$tmp/usr/lib/libgfst.so.$v" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
[ "$so" = "libgfst.so.${v%%.*}" ] || { echo "check-install: soname is '$so'"; exit 1; }
export PKG_CONFIG_PATH="$tmp/usr/lib/pkgconfig"
[ "$(pkg-config --modversion gfst)" = "$v" ]
[ "$(pkg-config --modversion gfst-static)" = "$v" ]
libdir=$(pkg-config --variable=libdir gfst)
unset LD_LIBRARY_PATH
for prog in closed_loop gfst_rt_loop; do
  src=examples/c/$prog.c
  $CC -Wall -Wextra -Werror -o "$tmp/$prog" $src $(pkg-config --cflags --libs gfst) -Wl,-rpath,"$libdir"
  readelf -d "$tmp/$prog" | grep -q "NEEDED.*libgfst.so.${v%%.*}" || {
    echo "check-install: $prog (shared) does not link libgfst.so"; exit 1; }
  "$tmp/$prog" > "$tmp/$prog.shared.out" || { echo "check-install: $prog (shared, rpath) failed: $?"; exit 1; }
  $CC -Wall -Wextra -Werror -o "$tmp/$prog.static" $src $(pkg-config --static --cflags --libs gfst-static)
  if readelf -d "$tmp/$prog.static" | grep -q "NEEDED.*libgfst"; then
    echo "check-install: $prog built with gfst-static needs libgfst.so"; exit 1
  fi
  "$tmp/$prog.static" > "$tmp/$prog.static.out" || { echo "check-install: $prog (static) failed: $?"; exit 1; }
  cmp "$tmp/$prog.shared.out" "$tmp/$prog.static.out"
done
# the installed headers from C++
printf '#include <gfst/gfst.h>\nint main() { gfst_complex z(1.0, 0.0); return (int)z.imag(); }\n' > "$tmp/h.cpp"
$CXX -std=c++11 -Wall -Wextra -Werror -pedantic -o "$tmp/h" "$tmp/h.cpp" $(pkg-config --cflags --libs gfst) -Wl,-rpath,"$libdir"
"$tmp/h"
make -s uninstall PREFIX="$tmp/usr"
left=$(find "$tmp/usr" -type f | wc -l)
[ "$left" -eq 0 ] || { echo "check-install: make uninstall left $left files"; find "$tmp/usr" -type f; exit 1; }
echo "check-install: libgfst $v installed; closed_loop and gfst_rt_loop built with pkg-config (shared with rpath, static with gfst-static), run without LD_LIBRARY_PATH; C++ headers: ok"
