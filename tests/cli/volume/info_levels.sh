# hfvox info FILE --levels N [--method volume|otsu] prints N strictly increasing thresholds in
# the words POV-Ray's npr_threshold auto N prints them, for stock and extended DF3 files alike;
# a volume of zeros gets a message naming the file and exit code 1.
source "$(dirname "$0")/lib.sh"
"$HFVOX" voxelize "$MODELS/cylinder.hf" -o f.df3 --res 24 --bbox -8,-8,-8,8,8,8 --format df3-float --quiet
"$HFVOX" voxelize "$MODELS/cylinder.hf" -o s.df3 --res 24 --bbox -8,-8,-8,8,8,8 --format df3-16 --quiet
increasing() {  # LINE N: the thresholds after the colon are N and strictly increasing
  awk -v line="$1" -v n="$2" 'BEGIN { sub(/.*: /, "", line); sub(/ [(].*/, "", line); m = split(line, t, ", ")
    if (m != n) exit 1; for (k = 2; k <= m; k++) if (!(t[k] + 0 > t[k - 1] + 0)) exit 1 }'
}
for file in f.df3 s.df3; do
  for method in volume otsu; do
    "$HFVOX" info "$file" --levels 4 --method "$method" > out.txt
    line=$(grep "^  levels      auto 4 method $method: " out.txt) || { cat out.txt; fail "$file: no levels line for $method"; }
    echo "$file: $line"
    increasing "$line" 4 || fail "$file: the $method thresholds are not 4 increasing numbers"
    grep -q "occupied samples)$" <<<"$line" || fail "$file: the line does not say how many samples were split"
  done
done
"$HFVOX" info f.df3 --levels 3 | grep -q "auto 3 method volume: " || fail "--method volume is not the default"
"$HFVOX" voxelize "$MODELS/cylinder.hf" -o zero.df3 --res 4 --bbox 100,100,100,101,101,101 --format df3-float --quiet
set +e
"$HFVOX" info zero.df3 --levels 3 > out.txt 2> err.txt; rc=$?
set -e
cat err.txt
[ $rc -eq 1 ] && grep -q "zero.df3: auto: every density sample is 0" err.txt || fail "a volume of zeros was not refused"
echo PASS
