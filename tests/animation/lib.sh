# Shared by the animation tests: the tools come from the environment CTest sets (CMakeLists.txt).
set -euo pipefail
: "${POVRAY:?} ${HFVOX:?} ${IMGCMP:?} ${TOOLS:?} ${SCENES:?} ${MODELS:?} ${OUT:?}"
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$OUT"; mkdir -p "$OUT"; cd "$OUT"

# render LOG [POV-Ray options...]: one render, its log kept; the end of the log on failure.
render() {
  local log=$1; shift
  "$POVRAY" -D -P -V +FN8 "$@" >"$log" 2>&1 || { tail -n 15 "$log" >&2; fail "POV-Ray failed (log $OUT/$log)"; }
}

# The steam model at test size: steam.df3 and steam.inc in the test's folder.
make_steam() {
  "$HFVOX" voxelize "$MODELS/steam.hf" -o steam.df3 --res 48 --bbox -8,-8,-8,8,8,8 --format df3-float --quiet
}
