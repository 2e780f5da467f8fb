# hfvox info names the file and the problem of a damaged volume and exits 1.
source "$(dirname "$0")/lib.sh"
"$HFVOX" voxelize "$MODELS/cylinder.hf" -o good.df3 --res 8 --bbox -8,-8,-8,8,8,8 --quiet
head -c 300 good.df3 > truncated.df3
set +e
"$HFVOX" info truncated.df3 > out.txt 2> err.txt; rc=$?
set -e
cat err.txt
[ $rc -eq 1 ] || fail "exit code $rc for a truncated file"
grep -q "truncated.df3" err.txt || fail "the message does not name the file"
"$HFVOX" voxelize "$MODELS/cylinder.hf" -o f.df3 --res 8 --bbox -8,-8,-8,8,8,8 --format df3-float --quiet
sed 's/\[X_size\] 8/[X_size] 9/' f.df3 > lying.df3
set +e
"$HFVOX" info lying.df3 > out.txt 2> err.txt; rc=$?
set -e
cat err.txt
[ $rc -eq 1 ] && grep -q "lying.df3" err.txt || fail "a lying header was not refused"
"$HFVOX" info good.df3 f.df3 > out.txt || fail "info refused good files"
echo PASS
