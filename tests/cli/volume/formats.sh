# Every --format: the file reads back (hfvox info, npr's reader) with the header it should have;
# every format gets its .inc (vdb's names its grid and has no transform); nothing temporary is left.
source "$(dirname "$0")/lib.sh"
box=-8,-8,-8,8,8,8
check() {  # FORMAT FILE REGEX...
  local fmt=$1 file=$2; shift 2
  "$HFVOX" voxelize "$MODELS/cylinder.hf" -o "$file" --res 24,20,16 --bbox $box --format "$fmt" --quiet
  "$HFVOX" info "$file" > info.txt || { cat info.txt; fail "info refused $file"; }
  cat info.txt
  for re in "$@"; do grep -Eq -- "$re" info.txt || fail "$fmt: info does not show: $re"; done
}
check df3-8 c8.df3 "stock DF3, 7686 bytes" "24 x 20 x 16 = 7680 samples" "8-bit unsigned" "max 1 "
check df3-16 c16.df3 "stock DF3, 15366 bytes" "16-bit unsigned"
check df3-32 c32.df3 "stock DF3, 30726 bytes" "32-bit unsigned"
check df3-float cf.df3 "extended DF3" "Float" "\[Format\] +Binary" "\[Endian\] +Little" "\[Cyclic\] +Off" "voxel-centred"
check df3-text ct.df3 "extended DF3" "\[Format\] +Text" "\[Cyclic\] +Off"
check vdb c.vdb "OpenVDB" "grid 'density' +Tree_float" "voxel size +0.666666667, 0.8, 1" \
  "voxel [(]0,0,0[)] centred at -7.66666667, -7.6, -7.5"
for f in c8 c16 c32 cf ct; do [ -f $f.inc ] || fail "$f.inc missing"; grep -q "#declare ${f}_File = \"$f.df3\";" $f.inc || fail "$f.inc"; done
grep -q '#declare c_File = "c.vdb";' c.inc && grep -q '#declare c_Grid = "density";' c.inc &&
  grep -q '#declare c_Min = <-8, -8, -8>;' c.inc || fail "c.inc (vdb) does not name the file, the grid and the box"
! grep -q "_Transform" c.inc || fail "c.inc (vdb) has a transform, but the grid is in world coordinates"
head -c 6 c8.df3 | od -An -tx1 | grep -q "00 18 00 14 00 10" || fail "stock header is not 24, 20, 16 big-endian"
# The float and text files hold the same samples.
grep "density" <("$HFVOX" info cf.df3) > a.txt
grep "density" <("$HFVOX" info ct.df3) > b.txt
cmp a.txt b.txt || fail "float and text statistics differ"
no_leftovers
echo PASS
