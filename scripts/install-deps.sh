#!/bin/sh
# Install the Debian packages listed in scripts/packages.txt that are missing.
# As root it runs apt-get; otherwise it prints the command to run.
set -e
here=$(dirname "$0")
missing=""
command -v dpkg-query > /dev/null 2>&1 || {
  echo "install-deps: no dpkg here: install the packages of scripts/packages.txt by hand" >&2; exit 1; }
for p in $(grep -v "^#" "$here/packages.txt" | awk "{print \$1}"); do
  st=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  case "$st" in
    *"install ok installed"*) ;;
    *) missing="$missing $p" ;;
  esac
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" -eq 0 ] && command -v apt-get > /dev/null 2>&1; then
  echo "install-deps: installing:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends $missing
else
  echo "install-deps: missing Debian packages:$missing" >&2
  echo "install-deps: run as root (Debian 12):  apt-get update && apt-get install -y --no-install-recommends$missing" >&2
  exit 1
fi
