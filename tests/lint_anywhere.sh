#!/usr/bin/env bash
# lint_anywhere.sh: scripts/lint.sh run from a copy of the tree inside the system's temporary
# folder (where `mktemp -d` makes one), as a clone there would run it. The yowasp tools run
# under WASI, whose /tmp is their own, so this is where absolute paths would fail.
#   tests/lint_anywhere.sh SOURCE_DIR [lint.sh flags: --yosys, --log-dir DIR ...]
set -euo pipefail
src=$(cd "$1" && pwd)
shift
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/tvr"
cp -r "$src/rtl" "$src/scripts" "$tmp/tvr/"
echo "lint_anywhere: scripts/lint.sh $* from a copy of rtl/ and scripts/ in $tmp/tvr"
cd "$tmp/tvr"
scripts/lint.sh "$@"
