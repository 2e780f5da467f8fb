# The progress bar: on a terminal (a pseudo-terminal made by script(1)) voxelize draws done/total
# samples, the rate and the time left; with stderr not a terminal, or --quiet, nothing.
# HFVOX_PROGRESS_AFTER=0 shows it at once instead of after 2 s.
source "$(dirname "$0")/lib.sh"
# about half a second of work: the bar is redrawn ten times a second
cmd="$HFVOX voxelize $MODELS/steam.hf -o p.df3 --res 200 --bbox -8,-8,-8,8,8,8 --dense --threads 1"
HFVOX_PROGRESS_AFTER=0 script -qec "$cmd >/dev/null" /dev/null > tty.txt
grep -aq "samples, .*/s, .* s left" tty.txt || { cat -v tty.txt; fail "no progress bar on a terminal"; }
HFVOX_PROGRESS_AFTER=0 $cmd > out.txt 2> err.txt
[ ! -s err.txt ] || { cat -v err.txt; fail "a progress bar on a pipe"; }
HFVOX_PROGRESS_AFTER=0 script -qec "$cmd --quiet" /dev/null > tty.txt
! grep -aq "samples" tty.txt || fail "a progress bar with --quiet"
echo PASS
