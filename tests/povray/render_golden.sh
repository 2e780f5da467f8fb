#!/usr/bin/env bash
# Golden-image regression: render a scene and compare it with its golden PNG in tests/povray/golden
# (OpenImageIO; on a mismatch the statistics are printed and a difference image written).
# Set HFNPR_UPDATE_GOLDEN=1 to write the golden image instead (after checking it by eye).
#
#   render_golden.sh POVRAY IMGCMP SCENE GOLDEN OUT VOLUMES [POV-Ray options...]
set -euo pipefail
povray=$1 imgcmp=$2 scene=$3 golden=$4 out=$5 volumes=$6
shift 6
mkdir -p "$out"
name=$(basename "$golden" .png)
"$povray" +I"$scene" +O"$out/$name.png" -D -P +FN8 +L"$volumes" "$@" >"$out/$name.log" 2>&1 || {
  tail -n 20 "$out/$name.log"; exit 1; }
if [ "${HFNPR_UPDATE_GOLDEN:-0}" = 1 ]; then
  cp "$out/$name.png" "$golden"; echo "golden image updated: $golden"; exit 0
fi
[ -f "$golden" ] || { echo "no golden image $golden (HFNPR_UPDATE_GOLDEN=1 writes it)"; exit 1; }
# At most 1/255 on at most 0.1% of the pixels: the renders are deterministic; the tolerance only
# absorbs floating-point differences between compilers.
"$imgcmp" "$out/$name.png" "$golden" --max-diff 0.0040 --max-fraction 0.001 --diff-out "$out/$name.diff.png"
