# Shared by the volume CLI test scripts: a scratch folder removed at exit, fail().
set -euo pipefail
: "${HFVOX:?}" "${MODELS:?}" "${CASES:?}"
WORK=$(mktemp -d /tmp/hfvox-volume-cli.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
fail() { echo "FAIL: $*" >&2; exit 1; }
# No temporary files may be left beside the outputs.
no_leftovers() { if ls -A | grep -q '\.tmp'; then ls -la; fail "temporary files left behind"; fi; }
