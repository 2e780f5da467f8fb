#!/bin/bash
# make_seeds.sh SOURCE_DIR SEEDS_DIR HFVOX: the seed corpora of the fuzz targets.
#   compile/   every .hf file of models/, tests/ and bench/
#   evaluate/  a few byte strings (the target derives programs from any bytes)
#   interval/  the same byte strings
#   df3/       small volumes in every DF3 format hfvox writes (stock 8/16/32-bit, extended
#              binary float and text), made by hfvox voxelize at 4^3 and 6x5x3
#   povray_density_file/  the extended ones of df3/ (the only files the glue reads)
#   slice_stack/  3x4-pixel slices in each image type (bmp, png, tif, exr) from hfvox slice,
#              prefixed with the two choice bytes fuzz_slice_stack.cpp reads
#   hyperfun.dict  libFuzzer dictionary: keywords, operators, built-ins, library names
set -euo pipefail
src=$1 seeds=$2 hfvox=$3
rm -rf "$seeds"
mkdir -p "$seeds"/{compile,evaluate,interval,df3,povray_density_file,slice_stack}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

find "$src/models" "$src/tests" "$src/bench" -name '*.hf' | while read -r f; do
  cp "$f" "$seeds/compile/$(echo "$f" | md5sum | cut -c1-12).hf"
done
printf 'ball(x[3], a[1]) {\n  array v[3];\n  v = [1, 2, 3];\n  ball = hfsphere(x, v, 2) | hfblock(x, v, 1, 1, 1);\n}\n' > "$seeds/compile/call.hf"
printf 'my_model(x[3], a[1]) {\n  i = 0;\n  while i < 5 loop i = i + 1; endloop;\n  if (x[1] > 0) then my_model = i; else my_model = -i; endif;\n}\n' > "$seeds/compile/loop.hf"

for i in 0 1 2 3 4 5 6 7; do head -c $((16 + i * 24)) /dev/urandom > "$seeds/evaluate/random$i"; done
printf '\x00\x00\x00\x00' > "$seeds/evaluate/zeros"
cp "$seeds"/evaluate/* "$seeds/interval/"  # the interval target reads its bytes the same way

ball="$src/tests/cli/ball.hf"
box=-3,-3,-3,3,3,3
for fmt in df3-8 df3-16 df3-32 df3-float df3-text; do
  "$hfvox" voxelize "$ball" --field f --range -5,4 -o "$tmp/$fmt.df3" --res 4 --bbox $box --format $fmt --quiet
  "$hfvox" voxelize "$ball" --field f --range -5,4 -o "$tmp/${fmt}_b.df3" --res 6,5,3 --bbox $box --format $fmt --quiet
  cp "$tmp/$fmt.df3" "$tmp/${fmt}_b.df3" "$seeds/df3/"
done
cp "$seeds/df3/"df3-float* "$seeds/df3/"df3-text* "$seeds/povray_density_file/"
# Extended headers with other types, endianness and cyclic flags (shared/formats/df3-extended.md).
printf '[Type] Int\n[Format] Text\n[X_size] 2\n[Y_size] 2\n[Z_size] 1\n[Cyclic] On\n[Data]\n0 65535\n7 8\n' > "$seeds/povray_density_file/int_text.df3"
printf '[Type] Char\n[Format] Binary\n[X_size] 2\n[Y_size] 1\n[Z_size] 2\n[Data]\n\x01\x02\x03\x04' > "$seeds/povray_density_file/char_binary.df3"
printf '[Type] Float\n[Format] Binary\n[X_size] 1\n[Y_size] 1\n[Z_size] 1\n[Endian] Big\n[Data]\n\x3f\x80\x00\x00' > "$seeds/povray_density_file/float_big.df3"
cp "$seeds/povray_density_file/"{int_text,char_binary,float_big}.df3 "$seeds/df3/"

# Slices: choice byte 0 = extension index (bmp 0, png 1, tif 2, exr 3) + 4 * format index.
exts=(bmp png tif exr)
for e in 0 1 2 3; do
  ext=${exts[$e]}
  "$hfvox" slice "$ball" -nslice 1 -bmp "$tmp/s_$ext" -b $box -w 3 -h 4 --ext "$ext" --quiet
  for fmt in 0 1 3; do
    { printf "\\x$(printf %02x $((e + 4 * fmt)))\\x00"; cat "$tmp"/s_"$ext"*."$ext"; } > "$seeds/slice_stack/${ext}_$fmt"
  done
done

{
  for w in array if then else endif while loop endloop and or not x a s my_model; do echo "\"$w\""; done
  for w in '(' ')' '[' ']' '{' '}' ',' ';' '+' '-' '*' '/' '^' '|' '&' '\\' '@' '~' '=' '/=' '<' '>' '<=' '>=' '--' 'e+' '1e300'; do
    echo "\"$w\""
  done
  for w in sqrt exp log logd sin cos tan asin acos atan atan2 abs sinh cosh tanh sign mod max min ceil floor int frac; do echo "\"$w\""; done
  grep -o 'hf[A-Z][A-Za-z0-9_]*' "$src/hfvox/src/lib/README.md" | sort -u | sed 's/.*/"&"/'
} > "$seeds/hyperfun.dict"
{
  for w in '[Type]' '[Format]' '[X_size]' '[Y_size]' '[Z_size]' '[Endian]' '[Cyclic]' '[Data]' Float Int Char Binary Text Little Big On Off; do echo "\"$w\""; done
  echo '"\x0a"'
} > "$seeds/df3.dict"
echo "seeds in $seeds: $(find "$seeds" -type f | wc -l) files"
