# Job arrays and their progress, for tools/render-frames --slurm and tools/voxelize-series
# --slurm (sourced). One array task per item (a frame, a key volume): task id = item - offset.
# Each submission is recorded in JOBS_FILE as "ARRAY_ID OFFSET", so that a later run can leave
# out the items still queued or running in it.

# slurm_require TOOL: dies (exit 2) unless the Slurm client commands are installed.
slurm_require() {
  local c
  for c in sbatch squeue scontrol; do
    command -v "$c" >/dev/null || { echo "$1: $c not found: --slurm needs the Slurm client commands (Debian package slurm-client)" >&2; exit 2; }
  done
}

# ranges_of N...: sorted whole numbers as Slurm's array list, e.g. "1-3,5,7-9".
ranges_of() {
  local out="" start="" prev="" n
  for n in "$@"; do
    if [ -n "$prev" ] && [ "$n" -eq $((prev + 1)) ]; then prev=$n; continue; fi
    [ -n "$start" ] && out+="${out:+,}$start$([ "$prev" != "$start" ] && echo "-$prev")"
    start=$n prev=$n
  done
  [ -n "$start" ] && out+="${out:+,}$start$([ "$prev" != "$start" ] && echo "-$prev")"
  echo "$out"
}

# The largest array task id the cluster accepts (MaxArraySize - 1; Slurm's default 1000).
slurm_max_task_id() {
  local m
  m=$(scontrol show config 2>/dev/null | sed -n 's/^MaxArraySize *= *\([0-9]*\).*/\1/p')
  echo $((${m:-1001} - 1))
}

# slurm_array_offset MAX_ID FIRST LAST: the offset that puts items FIRST..LAST within the
# task ids 0..MAX_ID (0, so that task ids are the item numbers, when they fit); fails if the
# span is too wide for one array.
slurm_array_offset() {
  local max=$1 first=$2 last=$3
  if [ "$last" -le "$max" ]; then echo 0; return 0; fi
  [ $((last - first)) -le "$max" ] || return 1
  echo "$first"
}

# slurm_queued_items JOBS_FILE: the items pending or running in the recorded arrays.
slurm_queued_items() {
  local file=$1 job offset
  [ -f "$file" ] || return 0
  while read -r job offset; do
    squeue -h -r -j "$job" -o '%K' 2>/dev/null | grep -x '[0-9]*' | while read -r id; do echo $((id + offset)); done
  done <"$file" | sort -n -u
}

# install_script FILE: stdin becomes the executable FILE (written aside, then renamed).
install_script() {
  local tmp=$1.tmp.$$
  cat >"$tmp" && chmod +x "$tmp" && mv -f "$tmp" "$1" || { rm -f "$tmp"; return 1; }
}

# slurm_submit OUTPUT_VAR SBATCH_ARGS...: submits; the job id into OUTPUT_VAR, or fails with
# sbatch's own message on stderr.
slurm_submit() {
  local var=$1 out; shift
  if ! out=$(sbatch --parsable "$@" 2>&1); then
    echo "$out" | sed 's/^/    /' >&2
    return 1
  fi
  out=$(tail -n 1 <<<"$out")
  printf -v "$var" '%s' "${out%%;*}"
}

# slurm_active JOB...: the states of the jobs' tasks still pending or running, one per line.
slurm_active() {
  local ids
  ids=$(IFS=,; echo "$*")
  squeue -h -r -j "$ids" -o '%T' 2>/dev/null
}

# slurm_final_state JOB: the state of a job that ended (COMPLETED, FAILED, CANCELLED, ...), as
# long as the controller keeps its record (MinJobAge), else "unknown".
slurm_final_state() {
  local s
  s=$(squeue -h -j "$1" -t all -o '%T' 2>/dev/null | head -n 1)
  echo "${s:-unknown}"
}

# slurm_wait PROGRESS_FUNCTION FINAL_JOB JOB...: polls until no task of FINAL_JOB or JOB... is
# pending or running, printing PROGRESS_FUNCTION's line (given the tasks' states on stdin)
# whenever it changes. FINAL_JOB runs after the others (the assembly or report job): it is
# usually short, so while it is all that is left the queue is read every 0.1 s for up to 10 s
# (the end is noticed when it happens), else every 0.5 s (a light load on the controller).
slurm_wait() {
  # (Its locals have names of their own: the progress function sees the caller's variables.)
  local _progress=$1 _final=$2; shift
  local _line _shown="" _tasks _states _failures=0 _fast=0
  while true; do
    if ! _tasks=$(squeue -h -r -j "$(IFS=,; echo "$*")" -o '%i %T' 2>&1); then
      _failures=$((_failures + 1))
      [ $_failures -lt 60 ] || { echo "cannot reach the Slurm controller: $_tasks" >&2; return 1; }
      sleep 1; continue
    fi
    _failures=0
    _states=$(awk '{ print $2 }' <<<"$_tasks")
    _line=$("$_progress" <<<"$_states")
    [ "$_line" = "$_shown" ] || { echo "$_line"; _shown=$_line; }
    grep -qvE '^(COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED|)$' <<<"$_states" || return 0
    if [ $_fast -lt 100 ] && awk -v f="$_final" '$1 != f { exit 1 }' <<<"$_tasks"; then
      _fast=$((_fast + 1)); sleep 0.1
    else
      sleep 0.5
    fi
  done
}

# count_state STATE: how many lines of stdin say STATE.
count_state() { grep -c "^$1\$" || true; }
