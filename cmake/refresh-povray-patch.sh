#!/usr/bin/env bash
# Rewrite one patch of the series from the work tree, the way quilt's `refresh` does.
#
#   cmake/refresh-povray-patch.sh build/povray NAME.patch FILE...
#
# FILEs (paths inside POV-Ray's tree, e.g. source/backend/interior/media.cpp) are diffed between
# the pristine source with the series applied up to, not including, NAME.patch and the work
# tree build/povray/work (where you edited them). The patch's header (everything before its
# first "--- a/" line) is kept; a new patch gets a header to fill in. Add a new patch's name to
# povray-patches/series yourself, at the place it belongs.
set -euo pipefail
die() { echo "refresh-povray-patch: $*" >&2; exit 1; }
[ $# -ge 3 ] || die "usage: refresh-povray-patch.sh POVRAY_DIR NAME.patch FILE..."
dir=$(cd "$1" && pwd) name=$2; shift 2
repo=$(cd "$(dirname "$0")/.." && pwd)
patches=$repo/povray-patches
[ -d "$dir/pristine" ] && [ -d "$dir/work" ] || die "no pristine/ and work/ in $dir (build once first)"

stage=$(mktemp -d); trap 'rm -rf "$stage"' EXIT
mkdir -p "$stage/a"
for f in "$@"; do
  [ -f "$dir/work/$f" ] || die "no such file in the work tree: $f"
  mkdir -p "$stage/a/$(dirname "$f")"
  if [ -f "$dir/pristine/$f" ]; then cp "$dir/pristine/$f" "$stage/a/$f"; fi
done
# the patches before NAME, applied to the staged copies (hunks on other files are skipped)
while read -r p; do
  p=${p%%#*}; p=$(echo "$p" | xargs); [ -n "$p" ] || continue
  [ "$p" = "$name" ] && break
  for f in "$@"; do
    if grep -q "^+++ b/$f\$" "$patches/$p"; then
      filterdiff_out=$(awk -v f="$f" '
        /^--- a\// { keep = 0 } /^\+\+\+ b\// { keep = ($2 == "b/" f) }
        /^--- a\// { hdr = $0; next }
        keep && /^\+\+\+ b\// { print hdr }
        keep' "$patches/$p")
      patch -s -d "$stage/a" -p1 --no-backup-if-mismatch <<<"$filterdiff_out" || die "$p does not apply to $f"
    fi
  done
done <"$patches/series"

out=$(mktemp)
if [ -f "$patches/$name" ]; then
  sed '/^--- a\//,$d' "$patches/$name" >"$out"
else
  printf 'Description: WHAT THE PATCH DOES\n WHY, in a line or two.\nForwarded: not-needed\n\n' >"$out"
fi
for f in "$@"; do
  (cd "$stage" && diff -u --label "a/$f" --label "b/$f" "a/$f" "$dir/work/$f") >>"$out" || true
done
mv "$out" "$patches/$name"
echo "refresh-povray-patch: wrote povray-patches/$name"
