# --frames F --time-range T0,T1: OUT_0000 ... OUT_{F-1}, one OUT.inc naming them; x[4] of a
# 4-D object is the time, for a 3-D object --time-param K puts it into a[K].
source "$(dirname "$0")/lib.sh"
box=-4,-4,-4,4,4,4
"$HFVOX" voxelize "$CASES/time_ball.hf" -o rise.df3 --res 16 --bbox $box --frames 3 --time-range 0,2 --quiet
for i in 0000 0001 0002; do [ -f rise_$i.df3 ] || fail "rise_$i.df3 missing"; done
[ ! -e rise.df3 ] && [ ! -e rise_0003.df3 ] || fail "unexpected files"
grep -q '#declare rise_File = "rise_0000.df3";' rise.inc || fail "File"
grep -q '#declare rise_Frames = 3;' rise.inc || fail "Frames"
grep -q '#declare rise_Time_Range = <0, 2>;' rise.inc || fail "Time_Range"
grep -q '#macro rise_File_At(I) concat("rise_", str(I, -4, 0), ".df3") #end' rise.inc || fail "File_At"
grep -q '#declare rise_File_Pattern = "rise_%04d.df3";' rise.inc || fail "File_Pattern"
# Frame 1 (t = 1) equals a single volume made with --time 1, and differs from frame 0.
"$HFVOX" voxelize "$CASES/time_ball.hf" -o t1.df3 --res 16 --bbox $box --time 1 --quiet
cmp rise_0001.df3 t1.df3 || fail "frame 1 is not the volume at time 1"
cmp -s rise_0000.df3 rise_0001.df3 && fail "frames 0 and 1 are equal: time had no effect"
# 3-D object, the time as the radius a[1].
"$HFVOX" voxelize "$CASES/param_ball.hf" -o grow.df3 --res 16 --bbox $box --frames 2 --time-range 1,3 \
  --time-param 1 --quiet
"$HFVOX" voxelize "$CASES/param_ball.hf" -o r3.df3 --res 16 --bbox $box --param 3 --quiet
cmp grow_0001.df3 r3.df3 || fail "--time-param did not put the time into a[1]"
# The series' include works in stock POV-Ray: File_At gives frame 2's name.
cat > names.pov <<'POV'
#version 3.7;
#include "rise.inc"
#if (strcmp(rise_File_At(2), "rise_0002.df3") != 0) #error "wrong frame name" #end
#fopen F "names.txt" write
#write (F, rise_File_At(2), "\n")
#fclose F
POV
if [ -x "${POVRAY:-}" ]; then
  "$POVRAY" +Inames.pov -D +W8 +H8 -F +L. > names.log 2>&1 || { cat names.log; fail "povray could not use rise.inc"; }
  grep -q "rise_0002.df3" names.txt || fail "File_At(2)"
fi
no_leftovers
echo PASS
