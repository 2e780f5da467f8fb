#!/usr/bin/env bash
# tools/render-frames on a tiny scene whose parse appends its frame number to parsed_NNNN.txt, so
# the test sees every render that happened, whoever ran it.
#   render_frames.sh two_workers|rerun|keeps_failing|dead_worker|interrupted|bad_arguments
source "$(dirname "$0")/lib.sh"
check=$1
rf=$TOOLS/render-frames
# Frame 3 fails on its first parse only when fail_once exists (it leaves fail_once.seen);
# frame 2 fails every time while always_fail exists.
cat > tiny.pov <<POV
#version 3.7;
#fopen Parsed concat("$OUT/parsed_", str(frame_number, -4, 0), ".txt") append
#write (Parsed, frame_number, "\n")
#fclose Parsed
#if (frame_number = 3 & file_exists("$OUT/fail_once") & !file_exists("$OUT/fail_once.seen"))
  #fopen Marker "$OUT/fail_once.seen" write #fclose Marker
  #error "frame 3 fails this once"
#end
#if (frame_number = 2 & file_exists("$OUT/always_fail"))
  #error "frame 2 always fails"
#end
camera { location <0, 0, -4> look_at 0 }
light_source { <-3, 3, -3> rgb 1 }
sphere { <2 * clock - 1, 0, 0>, 0.5 pigment { rgb <1, 0.5, 0.2> } }
POV
# One file per frame: two POV-Ray processes appending to one file can lose each other's lines.
parses_of() { local f; f=$(printf 'parsed_%04d.txt' "$1"); if [ -f "$f" ]; then grep -c . "$f"; else echo 0; fi; }
all_parses() { cat parsed_*.txt 2>/dev/null | grep -c . || true; }
# frames_once N REPORTS...: every frame 1..N has its picture, one worker reports it rendered,
# and it was parsed once plus once per failed attempt reported (a render can fail for reasons
# of its own, e.g. POV-Ray's thread start-up timing out on a loaded machine; it is re-run).
frames_once() {
  local n=$1 k; shift
  for ((k = 1; k <= n; k++)); do
    [ -s "$(printf 'frames/tiny%04d.png' $k)" ] || fail "frame $k has no picture"
    [ "$(cat "$@" | grep -c "^render-frames: frame $k rendered by")" = 1 ] || fail "frame $k is not reported rendered once"
    local failures
    failures=$(cat "$@" | grep -c "^render-frames: frame $k failed (attempt" || true)
    [ "$(parses_of "$k")" = $((1 + failures)) ] ||
      fail "frame $k was parsed $(parses_of "$k") times with $failures failed attempts"
  done
}
case $check in
  two_workers)
    n=12
    "$rf" --povray "$POVRAY" --out frames --frames $n tiny.pov +W40 +H30 >w1.out 2>w1.err &
    p1=$!
    "$rf" --povray "$POVRAY" --out frames --frames $n tiny.pov +W40 +H30 >w2.out 2>w2.err &
    p2=$!
    wait $p1 || { cat w1.err; fail "worker 1 failed"; }
    wait $p2 || { cat w2.err; fail "worker 2 failed"; }
    frames_once $n w1.out w2.out w1.err w2.err
    [ "$(ls frames/tiny*.png | wc -l)" = $n ] || fail "extra pictures: $(ls frames)"
    [ "$(cat w1.out w2.out | grep -c '^render-frames: frame [0-9]* rendered by')" = $n ] || fail "the workers' reports do not add up to $n frames"
    parsed=$(all_parses)
    # Each frame is its own clock: frames 1 and 12 differ (the sphere moved).
    if "$IMGCMP" frames/tiny0001.png frames/tiny0012.png >/dev/null; then fail "frames 1 and 12 are equal"; fi
    # A second run finds everything done and renders nothing again.
    "$rf" --povray "$POVRAY" --out frames --frames $n tiny.pov +W40 +H30 >again.out 2>&1 || fail "the second run failed"
    [ "$(all_parses)" = "$parsed" ] || fail "the second run rendered frames again"
    echo "workers: $(grep -c '^render-frames: frame [0-9]* rendered by' w1.out) + $(grep -c '^render-frames: frame [0-9]* rendered by' w2.out) frames" ;;
  rerun)
    n=5
    touch fail_once
    "$rf" --povray "$POVRAY" --out frames --frames $n --retries 2 tiny.pov +W40 +H30 >run.out 2>run.err ||
      { cat run.err; fail "render-frames failed although frame 3 succeeds on its re-run"; }
    [ -e fail_once.seen ] || fail "frame 3 did not fail (the test's marker was not seen)"
    grep -q 'frame 3 failed (attempt 1 of 3)' run.err || { cat run.err; fail "the failure of frame 3 was not reported"; }
    grep -q 'Parse halted by #error' run.err || fail "the report does not show POV-Ray's error"
    tr -s '\n ' '  ' <frames/.logs/tiny0003.attempt1.log | grep -q 'frame 3 fails this once' ||
      fail "the log of the first attempt does not hold the scene's error"
    grep -q 'frame 3 rendered by .*(attempt [23])' run.out || fail "frame 3's re-run is not reported"
    frames_once $n run.out run.err
    [ -z "$(ls -A frames | grep -v '^tiny000[1-5].png$' | grep -v '^\.claims$' | grep -v '^\.logs$')" ] ||
      fail "left-overs in the output folder: $(ls -A frames)"
    ;;
  keeps_failing)
    n=4
    touch always_fail
    if "$rf" --povray "$POVRAY" --out frames --frames $n --retries 1 tiny.pov +W40 +H30 >run.out 2>run.err; then
      fail "render-frames exited 0 although frame 2 failed"
    fi
    grep -q 'frame 2 failed (attempt 2 of 2)' run.err || { cat run.err; fail "the last failure of frame 2 was not reported"; }
    grep -q 'not rendered, failed: 2' run.err || { cat run.err; fail "the summary does not name frame 2"; }
    [ ! -e frames/tiny0002.png ] || fail "a picture of the failed frame 2 was left"
    for k in 1 3 4; do [ -s "frames/tiny000$k.png" ] || fail "frame $k was not rendered after frame 2 failed"; done
    # A plain re-run does not pass over the failed frame in silence ...
    if "$rf" --povray "$POVRAY" --out frames --frames $n tiny.pov +W40 +H30 >again.out 2>again.err; then
      fail "a re-run exited 0 with frame 2 still failed"
    fi
    grep -q 'frame 2 failed in worker' again.err || { cat again.err; fail "the re-run does not report frame 2"; }
    # ... and --retry-failed renders it once the scene is fixed, and nothing else again.
    rm always_fail
    before=$(all_parses)
    "$rf" --povray "$POVRAY" --out frames --frames $n --retry-failed tiny.pov +W40 +H30 >fixed.out 2>fixed.err ||
      { cat fixed.err; fail "--retry-failed did not render frame 2"; }
    [ -s frames/tiny0002.png ] || fail "frame 2 has no picture after --retry-failed"
    [ "$(($(all_parses) - before))" = 1 ] || fail "--retry-failed rendered more than frame 2"
    ;;
  dead_worker)
    # A claim left by a worker of this machine that died (here: a pid that does not exist) is
    # reported and fails the run instead of leaving a hole in the animation.
    n=3
    mkdir -p frames/.claims/0002
    sleep 0 & dead=$!; wait $dead
    echo "$(hostname) pid $dead" >frames/.claims/0002/owner
    if "$rf" --povray "$POVRAY" --out frames --frames $n tiny.pov +W40 +H30 >run.out 2>run.err; then
      fail "render-frames exited 0 with frame 2 never rendered"
    fi
    grep -q "frame 2 was claimed by $(hostname) pid $dead, which is gone" run.err || { cat run.err; fail "the dead claim is not reported"; }
    [ -s frames/tiny0001.png ] && [ -s frames/tiny0003.png ] || fail "frames 1 and 3 were not rendered"
    rm -r frames/.claims/0002
    "$rf" --povray "$POVRAY" --out frames --frames $n tiny.pov +W40 +H30 >again.out 2>&1 || fail "the freed frame 2 was not rendered"
    [ -s frames/tiny0002.png ] || fail "frame 2 has no picture after its claim was removed"
    ;;
  interrupted)
    # kill (SIGTERM; Ctrl-C's SIGINT is handled the same) during a render stops it, frees the
    # frame for the others and leaves no temporary.
    cat > slow.pov <<'POV'
#version 3.7;
camera { location <0, 0, -4> look_at 0 }
light_source { <-3, 3, -3> rgb 1 }
#declare I = 0;
#while (I < 30000000) #declare I = I + 1; #end
sphere { 0, 1 pigment { rgb 1 } }
POV
    "$rf" --povray "$POVRAY" --out frames --frames 2 slow.pov +W40 +H30 >run.out 2>run.err &
    worker=$!
    for _ in $(seq 100); do [ -d frames/.claims/0001 ] && break; sleep 0.1; done
    [ -d frames/.claims/0001 ] || fail "frame 1 was never claimed"
    sleep 0.5
    kill -TERM $worker
    rc=0; wait $worker || rc=$?
    [ $rc = 143 ] || fail "an interrupted render-frames exited $rc, not 143"
    grep -q 'interrupted; the frame in progress was released' run.err || { cat run.err; fail "no message"; }
    [ ! -e frames/.claims/0001 ] || fail "the interrupted frame 1 is still claimed"
    [ -z "$(find frames -maxdepth 1 -name '.tmp.*')" ] || fail "temporaries left: $(ls -A frames)"
    ;;
  bad_arguments)
    expect_error() {  # expect_error "MESSAGE" ARGS...: exit 2, the message on stderr, nothing written
      local message=$1; shift
      local rc=0
      "$rf" --povray "$POVRAY" "$@" >bad.out 2>bad.err || rc=$?
      [ $rc = 2 ] || fail "render-frames $*: exit $rc, expected 2"
      grep -qF -- "$message" bad.err || { cat bad.err; fail "render-frames $*: no '$message'"; }
    }
    expect_error "no scene file missing.pov" --out bad --frames 3 missing.pov
    expect_error "--frames x: not a positive whole number" --out bad --frames x tiny.pov
    expect_error "--range 2-9: not within 1-3" --out bad --frames 3 --range 2-9 tiny.pov
    expect_error "--range 3: expected S-E" --out bad --frames 3 --range 3 tiny.pov
    expect_error "the frame count is unknown" --out bad tiny.pov
    expect_error "unknown option --bogus" --bogus tiny.pov
    [ ! -e bad ] || fail "a bad command line left the output folder bad"
    ;;
  *) fail "unknown check $check" ;;
esac
echo PASS
