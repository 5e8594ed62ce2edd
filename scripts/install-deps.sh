#!/bin/sh
# Install the Debian packages listed in scripts/packages.txt that are missing.
# As root it runs apt-get; otherwise it prints the command to run.
set -e
here=$(dirname "$0")
missing=""
for p in $(grep -v "^#" "$here/packages.txt" | awk "{print \$1}"); do
  st=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  case "$st" in
    *"install ok installed"*) ;;
    *) missing="$missing $p" ;;
  esac
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" -eq 0 ]; then
  echo "install-deps: installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends $missing
else
  echo "install-deps: missing Debian packages:$missing" >&2
  echo "install-deps: run as root:  apt-get update && apt-get install -y --no-install-recommends$missing" >&2
  exit 1
fi
