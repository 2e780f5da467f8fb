# voxelize-series --slurm (sourced by tools/voxelize-series, which has read the options): one
# array task per key volume, `hfvox voxelize ARGS --keys K`, run from the folder the command was
# given in, so that relative names and the command line each file records are those of a local
# series; then a report job after the array (afterany), `voxelize-series --report ARGS`.

# Checks the model and the options here and writes OUT.inc (`--keys none`); sets
# series_changed=1 when OUT.inc described another series before.
check_and_write_include() {
  local before="" after
  [ -f "$inc" ] && before=$(head -n 1 "$inc")
  "$hfvox" voxelize "${args[@]}" --keys none || die "nothing queued (hfvox refused the series)"
  after=$(head -n 1 "$inc" 2>/dev/null)
  series_changed=0
  [ "$before" = "$after" ] || series_changed=1
}

# The keys to queue: missing, not queued already; all of them for a changed series (whose old
# keys are removed: they belong to another series than OUT.inc now describes).
plan_keys() {
  local k before old=0
  queue=() queued_before=()
  if [ "$series_changed" = 1 ]; then
    for ((k = 0; k < frames; k++)); do [ -f "$(key_file "$k")" ] && rm -f "$(key_file "$k")" && old=$((old + 1)); done
    [ $old = 0 ] || say "$inc describes another series than its $old key file(s) did: they were removed"
    : >"$slurm_dir/$stem.jobs"
  fi
  before=" $(slurm_queued_items "$slurm_dir/$stem.jobs" | tr '\n' ' ') "
  for ((k = 0; k < frames; k++)); do
    [ -f "$(key_file "$k")" ] && continue
    if [[ $before == *" $k "* ]]; then queued_before+=("$k"); else queue+=("$k"); fi
  done
}

# write_key_script FILE OFFSET: key = task id + OFFSET; hfvox's output goes to the key's log.
write_key_script() {
  local file=$1 offset=$2
  {
    echo '#!/usr/bin/env bash'
    echo "# Written by tools/voxelize-series --slurm: one task per key, key = SLURM_ARRAY_TASK_ID + $offset."
    printf 'cd %q || exit 1\n' "$PWD"
    echo "key=\$((SLURM_ARRAY_TASK_ID + $offset))"
    printf 'log=$(printf %q "$key")\n' "$slurm_dir/${stem}_%04d.log"
    echo 'echo "== task ${SLURM_ARRAY_JOB_ID}_$SLURM_ARRAY_TASK_ID (restart ${SLURM_RESTART_COUNT:-0}) on $(hostname), $(date)" >>"$log"'
    printf 'exec %q voxelize' "$hfvox"
    printf ' %q' "${args[@]}"
    echo ' --keys "$key" >>"$log" 2>&1'
  } | install_script "$file"
}

write_report_script() {
  {
    echo '#!/usr/bin/env bash'
    echo '# Written by tools/voxelize-series --slurm: which keys were written.'
    printf 'cd %q || exit 1\n' "$PWD"
    printf 'exec %q --report --hfvox %q' "$here/voxelize-series" "$hfvox"
    printf ' %q' "${args[@]}"
    echo
  } | install_script "$1"
}

submit_series() {
  slurm_require voxelize-series
  read -ra sbatch_args <<<"$slurm_args"
  check_and_write_include
  mkdir -p "$slurm_dir" || die "cannot create $slurm_dir"
  plan_keys
  [ ${#queued_before[@]} -eq 0 ] || say "keys $(ranges_of "${queued_before[@]}") are queued already (an earlier submission)"
  if [ ${#queue[@]} -eq 0 ]; then
    say "nothing to queue: $((frames - ${#queued_before[@]})) of $frames keys written"
    return 0
  fi
  local max_id offset ids=() k spec stamp array_job report_job
  stamp=$(date +%Y%m%d-%H%M%S)-$$
  max_id=$(slurm_max_task_id)
  offset=$(slurm_array_offset "$max_id" "${queue[0]}" "${queue[-1]}") ||
    die "keys ${queue[0]}-${queue[-1]} span more than the cluster's $((max_id + 1)) array task ids (MaxArraySize)"
  for k in "${queue[@]}"; do ids+=($((k - offset))); done
  spec=$(ranges_of "${ids[@]}")${max_running:+%$max_running}
  write_key_script "$slurm_dir/$stem-keys-$stamp.sh" "$offset" || die "cannot write the task script"
  slurm_submit array_job --array="$spec" --requeue --open-mode=append --job-name="voxelize-$stem" \
    --output="$slurm_dir/$stem-%A_%a.out" "${sbatch_args[@]}" "$slurm_dir/$stem-keys-$stamp.sh" ||
    { rm -f "$slurm_dir/$stem-keys-$stamp.sh"; rmdir "$slurm_dir" 2>/dev/null; die "sbatch refused the job array; nothing queued"; }
  echo "$array_job $offset" >>"$slurm_dir/$stem.jobs"
  write_report_script "$slurm_dir/$stem-report-$stamp.sh" || die "cannot write the report script"
  if ! slurm_submit report_job --dependency=afterany:"$array_job" --kill-on-invalid-dep=yes \
      --job-name="report-$stem" --output="$slurm_dir/$stem-report-%j.out" "${sbatch_args[@]}" \
      "$slurm_dir/$stem-report-$stamp.sh"; then
    scancel "$array_job" 2>/dev/null
    rm -f "$slurm_dir/$stem-keys-$stamp.sh" "$slurm_dir/$stem-report-$stamp.sh"
    die "sbatch refused the report job; the array $array_job was cancelled, nothing stays queued"
  fi
  say "queued key(s) $(ranges_of "${queue[@]}") as job array $array_job${max_running:+ (at most $max_running at once)}"
  say "report job $report_job after $array_job; logs in $slurm_dir"
  echo "voxelize-series: jobs $array_job $report_job"
  [ "$wait_jobs" = 1 ] || return 0
  slurm_wait keys_progress "$report_job" "$array_job" || return 1
  cat "$slurm_dir/$stem-report-$report_job.out" 2>/dev/null
  [ "$(slurm_final_state "$report_job")" = COMPLETED ]
}

keys_progress() {
  local states k written=0
  states=$(cat)
  for ((k = 0; k < frames; k++)); do [ -f "$(key_file "$k")" ] && written=$((written + 1)); done
  echo "voxelize-series: $written/$frames keys written;" \
    "jobs: $(count_state RUNNING <<<"$states") running, $(count_state PENDING <<<"$states") pending"
}
