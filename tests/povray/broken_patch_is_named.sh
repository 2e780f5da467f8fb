#!/usr/bin/env bash
# A series whose patch does not apply must stop with the patch's name and the failing hunk.
set -euo pipefail
apply=$1 pristine=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
cat >"$dir/9999-does-not-apply.patch" <<'P'
Description: a deliberately stale hunk
--- a/vfe/unix/unixconsole.cpp
+++ b/vfe/unix/unixconsole.cpp
@@ -200,3 +200,3 @@
 this line is not in the file
-neither is this one
+so the hunk cannot apply
P
echo "9999-does-not-apply.patch" >"$dir/series"
if out=$("$apply" --check "$pristine" "$dir" 2>&1); then
  echo "FAIL: a broken patch was accepted: $out"; exit 1
fi
echo "$out"
grep -q '9999-does-not-apply.patch does not apply' <<<"$out" || { echo "FAIL: patch not named"; exit 1; }
grep -qi 'hunk #1 FAILED' <<<"$out" || { echo "FAIL: hunk not named"; exit 1; }
echo "PASS"
