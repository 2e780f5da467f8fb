#!/usr/bin/env bash
# A corrupted download stops fetch-povray.sh with one line naming the file, and no tree is left.
set -euo pipefail
fetch=$1 download=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
mkdir "$dir/from"
cp "$download"/povray_3.7.0.10-2.dsc "$download"/povray_3.7.0.10-2.debian.tar.xz "$dir/from/"
head -c 1000 "$download/povray_3.7.0.10.orig.tar.gz" >"$dir/from/povray_3.7.0.10.orig.tar.gz"
set +e
out=$("$fetch" "$dir/dest" --from "$dir/from" 2>&1); rc=$?
set -e
echo "$out"
[ $rc -ne 0 ] || { echo "FAIL: exit code 0"; exit 1; }
[ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] || { echo "FAIL: not one line"; exit 1; }
grep -q 'checksum mismatch for povray_3.7.0.10.orig.tar.gz' <<<"$out" || { echo "FAIL: reason"; exit 1; }
[ ! -e "$dir/dest/pristine" ] || { echo "FAIL: a tree was left"; exit 1; }
ls "$dir/dest" | grep -q 'pristine.tmp' && { echo "FAIL: a temporary tree was left"; exit 1; }
echo "PASS"
