# refused.sh REGEX COMMAND ARGS...: hfvox COMMAND ARGS exits 2 with REGEX on stderr, and the
# scratch folder (holding only model.hf, a copy of models/steam.hf) is unchanged afterwards.
source "$(dirname "$0")/lib.sh"
regex=$1
shift
cp "$MODELS/steam.hf" model.hf
set +e
"$HFVOX" "$@" > stdout.txt 2> stderr.txt
rc=$?
set -e
echo "hfvox $* -> exit $rc"; cat stderr.txt
[ "$rc" -eq 2 ] || fail "exit code $rc, expected 2"
grep -Eq -- "$regex" stderr.txt || fail "stderr does not match: $regex"
cmp -s model.hf "$MODELS/steam.hf" || fail "the model was changed"
left=$(ls -A | grep -v -x -e model.hf -e stdout.txt -e stderr.txt || true)
[ -z "$left" ] || fail "files written: $left"
echo PASS
