#!/usr/bin/env bash
# tools/render-frames --slurm and tools/voxelize-series --slurm on the one-node cluster that the
# fixture (cluster.sh) started: real sbatch, job arrays, dependencies and re-queues.
#   slurm.sh turn|retry|keeps_failing|resume|parse_error|keys|requeue
source "$(dirname "$0")/lib.sh"
check=$1
rm -rf "$OUT"; mkdir -p "$OUT"; cd "$OUT"

# A tiny scene whose parse appends its frame number to parsed_NNNN.txt (every render counted);
# while the file slow exists, the parse of frame 2 first counts to a million (it takes a while).
cat > tiny.pov <<POV
#version 3.7;
#fopen Parsed concat("$OUT/parsed_", str(frame_number, -4, 0), ".txt") append
#write (Parsed, frame_number, "\n")
#fclose Parsed
#if (frame_number = 2 & file_exists("$OUT/slow")) #declare I = 0; #while (I < 1e6) #declare I = I + 1; #end #end
camera { location <0, 0, -4> look_at 0 }
light_source { <-3, 3, -3> rgb 1 }
sphere { <2 * clock - 1, 0, 0>, 0.5 pigment { rgb <1, 0.5, 0.2> } }
POV
# (A submission's check parses the first frame it queues once more, before queueing.)
parses_of() { local f; f=$(printf 'parsed_%04d.txt' "$1"); if [ -f "$f" ]; then grep -c . "$f"; else echo 0; fi; }
# A renderer that crashes after POV-Ray's run (not a parse error: worth re-running): frame 3
# once while fail_once exists, frame 2 every time while crash_always exists.
cat > crashing-povray <<SH
#!/usr/bin/env bash
"$POVRAY" "\$@"; rc=\$?
if [[ " \$* " == *" +SF3 "* ]] && [ -e "$OUT/fail_once" ]; then rm "$OUT/fail_once"; echo "crashing-povray: frame 3 crashes this once" >&2; kill -SEGV \$\$; fi
if [[ " \$* " == *" +SF2 "* ]] && [ -e "$OUT/crash_always" ]; then echo "crashing-povray: frame 2 crashes" >&2; kill -SEGV \$\$; fi
exit \$rc
SH
chmod +x crashing-povray

case $check in
  turn)
    # The 8-frame camera turn through Slurm equals a local run pixel for pixel; the assembly
    # job makes the movie.
    "$HFVOX" voxelize "$MODELS/steam.hf" -o steam.df3 --res 48 --bbox -8,-8,-8,8,8,8 --format df3-float --quiet
    scene=("$SCENES/steam_turn.pov" +L. +W80 +H60 +WT1)
    "$rf" --povray "$POVRAY" --out local --frames 8 "${scene[@]}" >local.out 2>&1 &
    local_worker=$!
    "$rf" --povray "$POVRAY" --out cluster --frames 8 --slurm --max-running 2 --wait --movie turn.gif "${scene[@]}" >slurm.out 2>&1 ||
      { cat slurm.out; fail "render-frames --slurm --wait failed"; }
    wait $local_worker || { cat local.out; fail "the local run failed"; }
    cat slurm.out
    grep -Eq '^render-frames: jobs [0-9]+ [0-9]+;' slurm.out || fail "the job ids are not printed"
    grep -q 'queued frame(s) 1-8 as job array [0-9]* (at most 2 at once)' slurm.out || fail "the array is not reported"
    grep -q '^render-frames: 8/8 frames done, 0 failed' slurm.out || fail "no progress line with every frame done"
    same_pictures local cluster steam_turn000{1,2,3,4,5,6,7,8}.png || fail "frames through Slurm differ from the local frames"
    grep -q 'rendered by .*(Slurm task [0-9]*_8)' cluster/.slurm/steam_turn-*_8.out || fail "frame 8 was not rendered by its task"
    grep -q 'gif (8 subimages)' <<<"$(oiiotool --info turn.gif)" || fail "the assembly job's movie turn.gif has not 8 frames"
    ;;
  retry)
    # A frame whose first render crashes is re-run within its task and succeeds.
    touch fail_once
    "$rf" --povray "$OUT/crashing-povray" --out frames --frames 3 --slurm --wait tiny.pov +W40 +H30 >run.out 2>&1 ||
      { cat run.out; fail "the run failed although frame 3 succeeds when re-run"; }
    [ ! -e fail_once ] || fail "frame 3 did not crash (the marker is still there)"
    grep -q 'frame 3 failed (attempt 1 of 3)' frames/.slurm/tiny-*_3.out || fail "the crash of frame 3 is not in its task's output"
    grep -q 'frame 3 rendered by .*(attempt 2)' frames/.slurm/tiny-*_3.out || fail "frame 3 was not rendered on its second attempt"
    [ "$(parses_of 3)" = 2 ] && [ "$(parses_of 2)" = 1 ] || fail "frame 3 parsed $(parses_of 3) times, frame 2 $(parses_of 2)"
    ;;
  keeps_failing)
    # A frame that always fails is reported with its log by the assembly job and by a later
    # run; the exit codes say so, and the later run queues nothing.
    touch crash_always
    rc=0; "$rf" --povray "$OUT/crashing-povray" --out frames --frames 3 --retries 1 --slurm --wait --movie m.gif \
      tiny.pov +W40 +H30 >run.out 2>&1 || rc=$?
    cat run.out
    [ $rc = 1 ] || fail "exit $rc with frame 2 failed, expected 1"
    grep -q 'frame 2 failed for good .*; the end of its log .*tiny0002.attempt2.log' run.out || fail "the assembly does not report frame 2 with its log"
    grep -q 'crashing-povray: frame 2 crashes' run.out || fail "the end of frame 2's log is not shown"
    grep -q 'no movie: not every frame is done' run.out && [ ! -e m.gif ] || fail "a movie was made with frame 2 missing"
    before=$(jobs_known)
    rc=0; "$rf" --povray "$OUT/crashing-povray" --out frames --frames 3 --slurm tiny.pov +W40 +H30 >again.out 2>&1 || rc=$?
    [ $rc = 1 ] || fail "a later run exited $rc with frame 2 failed, expected 1"
    grep -q 'frame 2 failed in an earlier run, not queued (--retry-failed queues it) (by .*); the end of its log' again.out &&
      grep -q 'crashing-povray: frame 2 crashes' again.out || { cat again.out; fail "a later run does not report frame 2 with its log"; }
    [ "$(jobs_known)" = "$before" ] || fail "a later run queued jobs"
    # Fixed, --retry-failed queues frame 2 alone, and the movie is made.
    rm crash_always
    "$rf" --povray "$OUT/crashing-povray" --out frames --frames 3 --slurm --retry-failed --wait --movie m.gif \
      tiny.pov +W40 +H30 >fixed.out 2>&1 || { cat fixed.out; fail "--retry-failed did not render frame 2"; }
    grep -q 'queued frame(s) 2 as job array' fixed.out && [ -s m.gif ] || { cat fixed.out; fail "--retry-failed did not queue frame 2 alone, or made no movie"; }
    ;;
  resume)
    # A second submission while the first is queued adds nothing; after it, a submission
    # queues only the frames that are missing. (The first is held, through --slurm-args, until
    # the second has looked: every frame is still queued then, however loaded the machine.)
    "$rf" --povray "$POVRAY" --out frames --frames 4 --slurm --slurm-args "--hold" tiny.pov +W40 +H30 >first.out 2>&1 ||
      { cat first.out; fail "the first submission failed"; }
    "$rf" --povray "$POVRAY" --out frames --frames 4 --slurm tiny.pov +W40 +H30 >second.out 2>&1 ||
      { cat second.out; fail "the second submission failed"; }
    cat second.out
    ! grep -q 'queued frame(s)' second.out || fail "the second submission queued frames again"
    grep -q 'frames 1-4 are queued already' second.out || fail "the second submission does not see the queued frames"
    scontrol release $(job_ids first.out | tr ' ' ',') || fail "the held jobs of the first submission were not released"
    wait_jobs $(job_ids first.out)
    [ "$(parses_of 1)" = 2 ] || fail "frame 1 was parsed $(parses_of 1) times (its check, its render)"
    for k in 2 3 4; do [ "$(parses_of $k)" = 1 ] || fail "frame $k was rendered $(parses_of $k) times"; done
    rm -r frames/.claims/0002 frames/.claims/0004 frames/tiny0002.png frames/tiny0004.png
    "$rf" --povray "$POVRAY" --out frames --frames 4 --slurm --wait tiny.pov +W40 +H30 >third.out 2>&1 ||
      { cat third.out; fail "the resumed submission failed"; }
    grep -q 'queued frame(s) 2,4 as job array' third.out || { cat third.out; fail "the resumed submission did not queue frames 2 and 4 only"; }
    [ "$(parses_of 2)$(parses_of 4)$(parses_of 1)$(parses_of 3)" = 3221 ] || fail "the resumed submission rendered other frames"
    ;;
  parse_error)
    # A scene that does not parse: one local parse says so, and nothing is queued.
    printf '#version 3.7;\n#include "no_such_model.inc"\n' >broken.pov
    before=$(jobs_known)
    rc=0; "$rf" --povray "$POVRAY" --out frames --frames 8 --slurm --wait broken.pov +W40 +H30 >run.out 2>&1 || rc=$?
    cat run.out
    [ $rc = 2 ] || fail "exit $rc for a scene that does not parse, expected 2"
    grep -q 'the scene does not parse (frame 1): .*Cannot open include file no_such_model.inc' run.out || fail "POV-Ray's error is not shown"
    grep -q 'nothing queued' run.out || fail "no 'nothing queued'"
    [ "$(jobs_known)" = "$before" ] || fail "jobs were queued"
    [ ! -e frames ] || fail "the output folder was created"
    # Options sbatch refuses: its message, exit 2, nothing queued, nothing left.
    rc=0; "$rf" --povray "$POVRAY" --out frames --frames 8 --slurm --slurm-args "--partition=no_such_partition" \
      tiny.pov +W40 +H30 >refused.out 2>&1 || rc=$?
    cat refused.out
    [ $rc = 2 ] || fail "exit $rc for options sbatch refuses, expected 2"
    grep -q 'invalid partition specified: no_such_partition' refused.out && grep -q 'sbatch refused the job array; nothing queued' refused.out ||
      fail "sbatch's refusal is not shown"
    [ "$(jobs_known)" = "$before" ] && [ ! -e frames ] || fail "a refused submission left jobs or files"
    ;;
  keys)
    # A key-volume series through Slurm gives the files of a local series (the same command in
    # two folders); a resumed series queues only the missing key.
    series=("$MODELS/smoke4d.hf" -o keys/smoke.df3 --res 20 --bbox -8,-8,-8,8,8,8 --frames 5 --format df3-float --quiet)
    mkdir -p here/keys cluster/keys
    ( cd here && "$TOOLS/voxelize-series" --hfvox "$HFVOX" "${series[@]}" ) || fail "the local series failed"
    ( cd cluster && "$TOOLS/voxelize-series" --hfvox "$HFVOX" --slurm --max-running 2 --wait "${series[@]}" ) >run.out 2>&1 ||
      { cat run.out; fail "the series through Slurm failed"; }
    cat run.out
    grep -q 'queued key(s) 0-4 as job array' run.out || fail "the keys were not queued as one array"
    diff -r -x .slurm here/keys cluster/keys || fail "the series through Slurm differs from the local series"
    rm cluster/keys/smoke_0003.df3
    ( cd cluster && "$TOOLS/voxelize-series" --hfvox "$HFVOX" --slurm --wait "${series[@]}" ) >again.out 2>&1 ||
      { cat again.out; fail "the resumed series failed"; }
    grep -q 'queued key(s) 3 as job array' again.out || { cat again.out; fail "the resumed series did not queue key 3 only"; }
    cmp here/keys/smoke_0003.df3 cluster/keys/smoke_0003.df3 || fail "key 3 differs after the resumed series"
    # A model hfvox refuses, or no series: a clear error, exit 2, nothing queued.
    before=$(jobs_known)
    printf 'my_model(x[4], a[1]) { my_model = ; }\n' >broken.hf
    rc=0; "$TOOLS/voxelize-series" --hfvox "$HFVOX" --slurm broken.hf -o bad.df3 --res 8 --bbox -1,-1,-1,1,1,1 --frames 3 \
      >bad.out 2>&1 || rc=$?
    [ $rc = 2 ] && grep -q 'broken.hf:1:.*error' bad.out && grep -q 'nothing queued' bad.out || { cat bad.out; fail "a broken model was not refused (exit $rc)"; }
    rc=0; "$TOOLS/voxelize-series" --hfvox "$HFVOX" --slurm "$MODELS/smoke4d.hf" -o bad.df3 --res 8 --bbox -1,-1,-1,1,1,1 \
      >bad.out 2>&1 || rc=$?
    [ $rc = 2 ] && grep -q -- '--slurm needs a series: give --frames F' bad.out || { cat bad.out; fail "a series without --frames was not refused"; }
    [ "$(jobs_known)" = "$before" ] && [ -z "$(ls bad* 2>/dev/null | grep -v bad.out)" ] || fail "a refused series queued jobs or left files"
    ;;
  requeue)
    # A node failure: the task of frame 2 dies without a word (SIGKILL, its claim left behind)
    # and Slurm re-queues it; its second run finds its own stale claim and takes it over.
    # (Frame 3, queued behind it, keeps the array and so the assembly waiting meanwhile.)
    touch slow
    "$rf" --povray "$POVRAY" --out frames --frames 3 --slurm --max-running 1 tiny.pov +W40 +H30 >run.out 2>&1 ||
      { cat run.out; fail "the submission failed"; }
    array=$(sed -n 's/.*as job array \([0-9]*\).*/\1/p' run.out)
    for _ in $(seq 300); do grep -qs " job ${array}_2 " frames/.claims/0002/owner && break; sleep 0.1; done
    owner=$(cat frames/.claims/0002/owner 2>/dev/null) || fail "frame 2 was never claimed"
    read -r _ _ pid _ <<<"$owner"
    kill -KILL "$pid"
    rm slow
    for _ in $(seq 100); do [ "$(squeue -h -j "${array}_2" -t all -o %T)" = FAILED ] && break; sleep 0.1; done
    scontrol requeue "${array}_2" || fail "scontrol requeue ${array}_2 failed"
    wait_jobs $(job_ids run.out)
    cat frames/.slurm/tiny-${array}_2.out
    grep -q "took over frame 2 from .*(Slurm task ${array}_2): Slurm re-queued its task ${array}_2 (restart 0, this is restart 1)" \
      frames/.slurm/tiny-${array}_2.out || fail "the re-queued task did not take its claim over"
    for k in 1 2 3; do [ -s frames/tiny000$k.png ] || fail "frame $k has no picture"; done
    grep -q '3 of 3 frames done' frames/.slurm/assemble-tiny-*.out || fail "the assembly does not report every frame done"
    [ -z "$(find frames -maxdepth 1 -name '.tmp.*')" ] || fail "the killed task's temporary is left: $(ls -A frames)"
    left=$(pgrep -f -- "--out $OUT/frames" || true)
    [ -z "$left" ] || { ps -o pid,args -p $left; fail "processes of the killed task are still running"; }
    ;;
  *) fail "unknown check $check" ;;
esac
echo PASS
