#!/bin/sh
# make install into a temporary prefix; build examples/c/closed_loop.c with
# `pkg-config --cflags --libs gfst` (shared libgfst) and, from a copy of the prefix without
# the shared library, with `pkg-config --static` (libgfst.a); run both; make uninstall.
set -e
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
CC=${CC:-cc}
make -s install PREFIX="$tmp/usr" > /dev/null
v=$(sed -n 's/^#define GFST_VERSION "\(.*\)"/\1/p' include/gfst/gfst.h)
so=$(readelf -d "$tmp/usr/lib/libgfst.so.$v" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
[ "$so" = "libgfst.so.${v%%.*}" ] || { echo "check-install: soname is '$so'"; exit 1; }
export PKG_CONFIG_PATH="$tmp/usr/lib/pkgconfig"
[ "$(pkg-config --modversion gfst)" = "$v" ]
$CC -Wall -Wextra -Werror -o "$tmp/closed_loop" examples/c/closed_loop.c $(pkg-config --cflags --libs gfst)
LD_LIBRARY_PATH="$tmp/usr/lib" "$tmp/closed_loop" > "$tmp/shared.out"
readelf -d "$tmp/closed_loop" | grep -q "NEEDED.*libgfst.so.${v%%.*}"
# static: the same prefix without the shared library
cp -r "$tmp/usr" "$tmp/static"
rm -f "$tmp"/static/lib/libgfst.so*
sed -i "s|$tmp/usr|$tmp/static|g" "$tmp/static/lib/pkgconfig/gfst.pc"
export PKG_CONFIG_PATH="$tmp/static/lib/pkgconfig"
$CC -Wall -Wextra -Werror -o "$tmp/closed_loop_static" examples/c/closed_loop.c $(pkg-config --static --cflags --libs gfst)
"$tmp/closed_loop_static" > "$tmp/static.out"
if readelf -d "$tmp/closed_loop_static" | grep -q "NEEDED.*libgfst"; then
  echo "check-install: the static build needs libgfst.so"; exit 1
fi
cmp "$tmp/shared.out" "$tmp/static.out"
make -s uninstall PREFIX="$tmp/usr"
left=$(find "$tmp/usr" -type f | wc -l)
[ "$left" -eq 0 ] || { echo "check-install: make uninstall left $left files"; find "$tmp/usr" -type f; exit 1; }
echo "check-install: libgfst $v installed, closed_loop built with pkg-config (shared and static) and run: ok"
