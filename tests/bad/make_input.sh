#!/usr/bin/env bash
# make_input.sh KIND FILE: writes one generated bad input (binary or too big to commit).
# HFVOX must be set for the DF3 kinds made from a good volume.
set -euo pipefail
kind=$1 out=$2
good_df3() {  # good_df3 FORMAT RES FILE: a small volume of tests/cli/ball.hf
  "$HFVOX" voxelize "$BAD_DIR/../cli/ball.hf" --field f --range -5,4 -o "$3" --res "$2" \
    --bbox -3,-3,-3,3,3,3 --format "$1" --quiet
  rm -f "${3%.*}.inc"
}
good_vdb() {  # good_vdb FILE: the same volume as an OpenVDB grid "density"
  "$HFVOX" voxelize "$BAD_DIR/../cli/ball.hf" --field f --range -5,4 -o "$1" --res 8 \
    --bbox -3,-3,-3,3,3,3 --format vdb --quiet
  rm -f "${1%.*}.inc"
}
case $kind in
  # HyperFun sources
  empty) : > "$out" ;;
  nul_byte) printf 'my_model(x[3], a[1]) {\n  my_model = 1;\x00\n}\n' > "$out" ;;
  non_ascii) printf 'my_model(x[3], a[1]) {\n  my_model = 1 \xc3\xa9 2;\n}\n' > "$out" ;;
  latin1_name) printf 'my_model(x[3], a[1]) {\n  d\xe9 = 1;\n  my_model = d\xe9;\n}\n' > "$out" ;;
  hundred_mb)  # a valid model followed by 100 MB of a comment
    { printf 'my_model(x[3], a[1]) {\n  my_model = 1;\n}\n-- '; head -c 100000000 /dev/zero | tr '\0' 'x'; echo; } > "$out" ;;
  deep_parentheses)  # 100000 nested parentheses
    python3 -c "import sys; n=100000; sys.stdout.write('my_model(x[3], a[1]) {\n  my_model = ' + '('*n + '1' + ')'*n + ';\n}\n')" > "$out" ;;
  deep_ifs)  # 100000 nested ifs
    python3 -c "import sys; n=100000; sys.stdout.write('my_model(x[3], a[1]) {\n  i = 0;\n' + 'if (i < 1) then\n'*n + 'i = 1;\n' + 'endif;\n'*n + '  my_model = i;\n}\n')" > "$out" ;;
  # DF3 files
  good_float) good_df3 df3-float 8 "$out" ;;
  stock_truncated) good_df3 df3-8 8 good.df3; head -c 300 good.df3 > "$out"; rm good.df3 ;;
  stock_header_only) printf '\x00\x08\x00\x08\x00\x08' > "$out" ;;
  stock_too_short) printf '\x00\x08\x00' > "$out" ;;
  stock_65535_cubed) printf '\xff\xff\xff\xff\xff\xff' > "$out" ;;
  stock_zero_size) printf '\x00\x08\x00\x00\x00\x08' > "$out" ;;
  stock_lying_size)  # header says 9x8x8, the samples are 8x8x8 (8-bit)
    good_df3 df3-8 8 good.df3; { printf '\x00\x09\x00\x08\x00\x08'; tail -c +7 good.df3; } > "$out"; rm good.df3 ;;
  ext_truncated) good_df3 df3-float 8 good.df3; head -c 200 good.df3 > "$out"; rm good.df3 ;;
  ext_header_only) printf '[Type] Float\n[Format] Binary\n[X_size] 8\n[Y_size] 8\n[Z_size] 8\n[Data]\n' > "$out" ;;
  ext_65535_cubed) printf '[Type] Float\n[Format] Binary\n[X_size] 65535\n[Y_size] 65535\n[Z_size] 65535\n[Data]\n' > "$out" ;;
  ext_above_povray_limit)  # 1024 x 1024 x 257 = 2^28 + 2^20 samples: above the POV-Ray patch's 2^28
    printf '[Type] Float\n[Format] Binary\n[X_size] 1024\n[Y_size] 1024\n[Z_size] 257\n[Data]\n' > "$out" ;;
  ext_lying_size)  # header says X_size 9, the samples are 8x8x8
    good_df3 df3-float 8 good.df3; sed '1,/^\[Data\]/s/^\[X_size\] 8$/[X_size] 9/' good.df3 > "$out"; rm good.df3 ;;
  ext_extra_bytes) good_df3 df3-float 4 good.df3; { cat good.df3; printf 'junk'; } > "$out"; rm good.df3 ;;
  ext_unknown_type) printf '[Type] Double\n[Format] Binary\n[X_size] 1\n[Y_size] 1\n[Z_size] 1\n[Data]\n12345678' > "$out" ;;
  ext_no_data_line) printf '[Type] Float\n[Format] Text\n[X_size] 1\n[Y_size] 1\n[Z_size] 1\n0.5\n' > "$out" ;;
  ext_negative_size) printf '[Type] Float\n[Format] Text\n[X_size] -4\n[Y_size] 1\n[Z_size] 1\n[Data]\n0.5\n' > "$out" ;;
  text_garbage) good_df3 df3-text 4 good.df3; sed '/^\[Data\]/,$ s/0\.3125/x.3125/' good.df3 > "$out"; rm good.df3 ;;
  text_too_few) good_df3 df3-text 4 good.df3; head -n -1 good.df3 > "$out"; rm good.df3 ;;
  text_nan) printf '[Type] Float\n[Format] Text\n[X_size] 2\n[Y_size] 1\n[Z_size] 1\n[Data]\n0.5 nan\n' > "$out" ;;
  text_binary_junk) { printf '[Type] Float\n[Format] Text\n[X_size] 2\n[Y_size] 1\n[Z_size] 1\n[Data]\n'; printf '\x00\xff\x01\x80'; } > "$out" ;;
  # OpenVDB files (the patched POV-Ray's density_file vdb)
  vdb_good) good_vdb "$out" ;;
  vdb_truncated) good_vdb good.vdb; head -c "$(( $(stat -c %s good.vdb) / 2 ))" good.vdb > "$out"; rm good.vdb ;;
  vdb_text) printf 'this is not an OpenVDB file\n' > "$out" ;;
  vdb_vec3)  # a vector grid named "density", written by pyopenvdb
    /usr/bin/python3 -c "import pyopenvdb as v, sys; g = v.Vec3SGrid(); g.name = 'density'; v.write(sys.argv[1], grids=[g])" "$out" ;;
  vdb_nan)  # a float grid with a NaN voxel at (1, 2, 3), written by pyopenvdb
    /usr/bin/python3 -c "
import pyopenvdb as v, sys
g = v.FloatGrid(); g.name = 'density'; g.getAccessor().setValueOn((1, 2, 3), float('nan'))
v.write(sys.argv[1], grids=[g])" "$out" ;;
  # slice images
  png_garbage) printf 'this is not a PNG image\n' > "$out" ;;
  png_truncated) "$HFVOX" slice "$BAD_DIR/../cli/ball.hf" -nslice 1 -bmp sl -b -3,-3,-3,3,3,3 -w 16 --ext png --quiet
                 head -c 60 sl0000.png > "$out"; rm sl0000.png ;;
  png_65535_squared)  # a valid 100-byte PNG header claiming 65535 x 65535 grey pixels
    python3 -c "
import struct, sys, zlib
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
sys.stdout.buffer.write(b'\\x89PNG\\r\\n\\x1a\\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', 65535, 65535, 8, 0, 0, 0, 0))
                        + chunk(b'IDAT', zlib.compress(bytes(100))) + chunk(b'IEND', b''))" > "$out" ;;
  *) echo "make_input.sh: unknown kind $kind" >&2; exit 2 ;;
esac
