#!/bin/sh
# The graph of cross-file references in blocks/: #include "..." of blocks/ headers,
# and (from the objects of a build, when there) the functions and tables a file
# uses from another file.  A file and its header (block_kit.c, block_kit.h) are one
# node.  Prints every edge "from -> to  (what)", then checks the layers written at
# the top of blocks/block_kit.h:
#   1 kit: block_kit;  2 types: lib_*, registry;
#   3 engine: engine, engine_internal, algebraic, assemble, fuse, linearize.
# Exits 1 on an edge to a higher layer, a file of no layer, or a cycle (printed).
# Usage: include_graph.sh [BUILD]   (BUILD: the build tree, default build)
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top" || exit 2
BUILD=${1:-${BUILD:-build}}
edges=$(mktemp) || exit 2
trap 'rm -f "$edges"' EXIT

node() { basename "$1" | sed 's/\.[ch]$//'; }

# includes of blocks/ headers
for f in blocks/*.c blocks/*.h; do
  from=$(node "$f")
  sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f" | while read -r h; do
    [ -f "blocks/$h" ] && echo "$from $(node "$h") include"
  done
done >> "$edges"

# symbol references between the objects (nm): A uses what B defines
objs=$(ls "$BUILD"/obj/blocks/*.o 2>/dev/null)
if [ -n "$objs" ] && command -v nm > /dev/null 2>&1; then
  for o in $objs; do
    nm -g --defined-only "$o" | awk -v n="$(node "${o%.o}.c")" 'NF >= 3 {print "D", n, $3}'
    nm -u "$o" | awk -v n="$(node "${o%.o}.c")" '{print "U", n, $NF}'
  done | awk '$1 == "D" {def[$3] = $2; next} {use[++nu] = $2 " " $3}
    END {for (i = 1; i <= nu; i++) {split(use[i], a, " "); if (a[2] in def && def[a[2]] != a[1])
           print a[1], def[a[2]], a[2]}}' >> "$edges"
else
  echo "include_graph: no objects in $BUILD/obj/blocks (make lib): includes only"
fi

awk '
function layer(n) {
  if (n == "block_kit") return 1
  if (n ~ /^lib_/ || n == "registry") return 2
  if (n ~ /^engine/ || n == "algebraic" || n == "assemble" || n == "fuse" || n == "linearize") return 3
  return 0
}
$1 == $2 { next }
{
  key = $1 " " $2
  if (!(key in what)) { what[key] = $3; order[++ne] = key } else if (index(what[key], $3) == 0 && length(what[key]) < 60)
    what[key] = what[key] ", " $3
  node[$1]; node[$2]
}
END {
  bad = 0
  for (i = 1; i <= ne; i++) {
    split(order[i], e, " ")
    printf "%-16s -> %-16s (%s)\n", e[1], e[2], what[order[i]]
    out[e[1]] = out[e[1]] " " e[2]
  }
  for (n in node) if (layer(n) == 0) { printf "include_graph: %s.[ch] is in no layer (see blocks/block_kit.h)\n", n; bad = 1 }
  for (i = 1; i <= ne; i++) {
    split(order[i], e, " ")
    if (layer(e[2]) > layer(e[1])) {
      printf "include_graph: %s (layer %d) must not reach %s (layer %d): %s\n", e[1], layer(e[1]), e[2], layer(e[2]), what[order[i]]
      bad = 1
    }
  }
  # cycles: strip nodes with no edge to a remaining node; what remains lies on or before a cycle
  for (n in node) alive[n] = 1
  do {
    changed = 0
    for (n in node) if (alive[n]) {
      m = split(out[n], t, " "); live = 0
      for (k = 1; k <= m; k++) if (alive[t[k]]) live = 1
      if (!live) { alive[n] = 0; changed = 1 }
    }
  } while (changed)
  for (n in node) if (alive[n]) {
    # walk along remaining edges until a node repeats: that is a cycle
    delete seen; path = ""; cur = n; step = 0
    while (!(cur in seen)) {
      seen[cur] = ++step; pathn[step] = cur
      m = split(out[cur], t, " ")
      for (k = 1; k <= m; k++) if (alive[t[k]]) { cur = t[k]; break }
    }
    for (k = seen[cur]; k <= step; k++) path = path pathn[k] " -> "
    printf "include_graph: cycle %s%s\n", path, cur
    bad = 1
    break
  }
  if (!bad) printf "include_graph: %d edges in blocks/, three layers, no cycle\n", ne
  exit bad
}' "$edges"
