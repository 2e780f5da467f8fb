#!/usr/bin/env bash
# run_case.sh [options] -- COMMAND ARGS...: one bad-input case. Runs COMMAND in a scratch
# folder and checks, in this order:
#   - it ends within --timeout seconds (default 60): no hang;
#   - its exit code is --exit N (or "nonzero");
#   - its output (stdout and stderr, POV-Ray's wrapped lines joined) contains --message TEXT
#     (each one given);
#   - the scratch folder holds nothing but the inputs (no partial output), unless --writes F
#     names a file the command may leave.
# Options: --make KIND FILE (generate an input with make_input.sh first; repeatable),
#   --copy FILE (copy an input from tests/bad/inputs or scenes), --stdin FILE,
#   --memory-mb M (run under ulimit -v: a refusal must come before any big allocation; skipped
#   when BAD_SANITIZED=1, as AddressSanitizer cannot run under ulimit -v).
# Environment: BAD_DIR (this folder), HFVOX, BAD_SANITIZED.
set -euo pipefail
: "${BAD_DIR:?}"
expect_exit= timeout_s=60 memory_mb= stdin=/dev/null
messages=() writes=()
work=$(mktemp -d "${TMPDIR:-/tmp}/hfnpr-bad.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
while [ $# -gt 0 ]; do
  case $1 in
    --exit) expect_exit=$2; shift 2 ;;
    --message) messages+=("$2"); shift 2 ;;
    --timeout) timeout_s=$2; shift 2 ;;
    --memory-mb) memory_mb=$2; shift 2 ;;
    --stdin) stdin=$2; shift 2 ;;
    --writes) writes+=("$2"); shift 2 ;;
    --make) bash "$BAD_DIR/make_input.sh" "$2" "$3"; shift 3 ;;
    --copy) cp "$2" .; shift 2 ;;
    --) shift; break ;;
    *) echo "run_case.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$expect_exit" ] || { echo "run_case.sh: --exit is required" >&2; exit 2; }
if [ -n "$memory_mb" ] && [ "${BAD_SANITIZED:-0}" = 1 ]; then
  echo "(sanitized build: no ulimit -v $memory_mb MB)"
  memory_mb=
fi
before=$(ls -A | sort)

set +e
(
  [ -z "$memory_mb" ] || ulimit -v $((memory_mb * 1024))
  exec timeout -s KILL "$timeout_s" "$@" < "$stdin"
) > out.log 2>&1
rc=$?
set -e
echo "\$ $*"
echo "-> exit $rc"
head -c 4000 out.log
fail() { echo "FAIL: $*"; exit 1; }
[ $rc -ne 137 ] || fail "killed after ${timeout_s} s (a hang) or by the memory limit"
if [ "$expect_exit" = nonzero ]; then
  [ $rc -ne 0 ] || fail "exit code 0, expected a failure"
else
  [ $rc -eq "$expect_exit" ] || fail "exit code $rc, expected $expect_exit"
fi
joined=$(tr '\n' ' ' < out.log | tr -s ' ')
for m in "${messages[@]}"; do
  case $joined in
    *"$m"*) ;;
    *) fail "the output does not contain: $m" ;;
  esac
done
after=$(ls -A | grep -v -x out.log | sort || true)
for w in "${writes[@]}"; do after=$(echo "$after" | grep -v -x -- "$w" || true); done
new=$(comm -13 <(echo "$before") <(echo "$after"))
[ -z "$new" ] || fail "files left behind: $new"
echo PASS
