#!/usr/bin/env bash
# Stock parity: render one scene with our patched POV-Ray and with Debian's stock povray, with
# the same options, and require identical images (imgcmp with no tolerance).
#
#   render_parity.sh OURS STOCK IMGCMP SCENE.pov OUTDIR [POV-Ray options...]
#
# The scene is rendered from its own folder (stock's I/O restrictions allow reading there and
# writing to /tmp); the images and logs go to OUTDIR.
set -euo pipefail
ours=$1 stock=$2 imgcmp=$3 scene=$4 outdir=$5
shift 5
mkdir -p "$outdir"
outdir=$(cd "$outdir" && pwd)
name=$(basename "$scene" .pov)
cd "$(dirname "$scene")"
common=(+I"$(basename "$scene")" -D -P +FN8 +MB3 +WT2 "$@")
for which in ours stock; do
  bin=$ours; [ "$which" = stock ] && bin=$stock
  if ! "$bin" "${common[@]}" +O"$outdir/$name.$which.png" >"$outdir/$name.$which.log" 2>&1; then
    echo "render_parity: $which povray failed on $scene:" >&2
    tail -n 15 "$outdir/$name.$which.log" >&2
    exit 1
  fi
done
"$imgcmp" "$outdir/$name.ours.png" "$outdir/$name.stock.png" --diff-out "$outdir/$name.diff.png"
