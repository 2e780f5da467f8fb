#!/usr/bin/env bash
# When apt cannot fetch the source, fetch-povray.sh stops with one line naming the reason.
set -euo pipefail
fetch=$1
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
mkdir "$dir/bin"
cat >"$dir/bin/apt-get" <<'A'
#!/bin/sh
echo "Reading package lists..."
echo "E: Unable to find a source package for povray" >&2
exit 100
A
chmod +x "$dir/bin/apt-get"
set +e
out=$(PATH="$dir/bin:$PATH" "$fetch" "$dir/dest" 2>&1); rc=$?
set -e
echo "$out"
[ $rc -ne 0 ] || { echo "FAIL: exit code 0"; exit 1; }
[ "$(printf '%s\n' "$out" | wc -l)" -eq 1 ] || { echo "FAIL: not one line"; exit 1; }
grep -q "cannot fetch the POV-Ray source.*Unable to find a source package" <<<"$out" || { echo "FAIL: reason not given"; exit 1; }
[ ! -e "$dir/dest/pristine" ] || { echo "FAIL: a tree was left"; exit 1; }
echo PASS
