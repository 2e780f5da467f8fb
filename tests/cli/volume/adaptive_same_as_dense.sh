# Adaptive voxelize (the default) writes the same file as --dense, which evaluates every sample:
# byte for byte for DF3, the same tree for VDB (read back by OpenVDB's Python module); the
# summary says how much was culled. (The unit tests compare every model of models/ with every
# sample type and random programs; here the command line, on a 3-D, a 4-D and a masked model.)
source "$(dirname "$0")/lib.sh"
for model in "$MODELS"/steam.hf "$MODELS"/smoke4d.hf "$MODELS"/cylinder.hf; do
  name=$(basename "$model" .hf)
  extra=()
  grep -q 'x\[4\]' "$model" && extra=(--time 0.6)
  for format in df3-8 df3-float df3-text vdb; do
    ext=df3; [ $format = vdb ] && ext=vdb
    for range in 0,0.25; do
      "$HFVOX" voxelize "$model" -o "a_$name.$ext" --res 40 --bbox -8,-8,-8,8,8,8 --format $format --range $range \
        "${extra[@]}" > a.txt
      "$HFVOX" voxelize "$model" -o "d_$name.$ext" --res 40 --bbox -8,-8,-8,8,8,8 --format $format --range $range \
        "${extra[@]}" --dense > d.txt
      grep -q "culled [0-9.]*% of the samples, [0-9]* leaf blocks evaluated" a.txt || fail "$name $format: no culling summary"
      if [ $format = vdb ]; then
        /usr/bin/python3 "$CASES/vdb_compare.py" "a_$name.vdb" "d_$name.vdb" >/dev/null || fail "$name $format $range: trees differ"
      else
        cmp -s "a_$name.df3" "d_$name.df3" || fail "$name $format $range: files differ"
      fi
    done
  done
done
no_leftovers
echo PASS
