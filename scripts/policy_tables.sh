#!/usr/bin/env bash
# The paper's policy tables on our simulated tasks (docs/policy.md, "Tables"):
# for each task, NUM demos -> synthetic-VLM scores -> key states from every
# source -> BC, DT and CoTPC per key source x seeds under a named schedule
# -> rollouts on the seen and unseen splits (TurnFaucet also zero-shot) ->
# `policy table`. Every step skips outputs that already exist and training
# resumes, so the script can be stopped and run again; each model is
# evaluated right after it is trained, so a stopped run leaves usable rows.
# Usage: scripts/policy_tables.sh PROGRAM OUT_DIR
#   env: TASKS ("PickCube StackCube"), SEEDS ("0 1 2"), SCHEDULE (cpu), NUM (500),
#        SOURCES (keys for CoTPC; all-states: every state a key state, about
#        2-3x a transformer's cost), ARCHS ("bc dt"), PRESET (medium),
#        EPISODES (per split; default the split's size in the paper's protocol),
#        CURVE (models, e.g. "dt cotpc_infoground": every checkpoint of these is
#        also evaluated on the seen split, for the learning curve),
#        TRAIN_ARGS (more `policy train` flags for every model, e.g.
#        "--key-loss-weight 0"; needs NAME_SUFFIX), NAME_SUFFIX (after each
#        model directory's name, e.g. _klw0: such runs get directories and,
#        through the overrides their results record, table rows of their own),
#        JOBS (1: models trained at once, each with nproc/JOBS threads and its
#        output in OUT/TASK/policy/NAME.log; on 2 cores two such trainings made
#        1.15x the samples/s of one at the default --threads 2, docs/policy.md)
set -euo pipefail
ig=${1:?program}
out=${2:?output directory}
tasks=${TASKS:-PickCube StackCube}
seeds=${SEEDS:-0 1 2}
schedule=${SCHEDULE:-cpu}
num=${NUM:-500}
preset=${PRESET:-medium}
sources=${SOURCES:-last-state manual-rules vlm-only ksl-vlm-only infoground oracle}
archs=${ARCHS:-bc dt}
curve=${CURVE:-}
jobs_max=${JOBS:-1}
read -r -a train_args <<< "${TRAIN_ARGS:-}"
suffix=${NAME_SUFFIX:-}
if [ "${#train_args[@]}" -gt 0 ] && [ -z "$suffix" ]; then
  echo "policy_tables: TRAIN_ARGS needs NAME_SUFFIX (models trained otherwise must not share the default runs' directories)" >&2
  exit 1
fi
episodes=()
[ -n "${EPISODES:-}" ] && episodes=(--episodes "$EPISODES")
thread_args=()
if [ "$jobs_max" -gt 1 ]; then
  threads=$(($(nproc) / jobs_max))
  thread_args=(--threads $((threads > 0 ? threads : 1)))  # LibTorch's and OpenBLAS's (nn/compute_threads.h)
fi
cd "$(dirname "$0")/.."
results=()

# evaluate MODEL_DIR on every split; with a CURVE match also every checkpoint
evaluate() {
  local dir=$1 name=${1##*/}
  for split in $splits; do
    local r="$dir/results_$split.json"
    [ -f "$r" ] || "$ig" policy eval --model "$dir" --split "$split" --envs 25 "${episodes[@]}" --out "$r"
  done
  for c in $curve; do
    [ "${name%_s*}" = "$c$suffix" ] || continue
    # the newest checkpoint is results_seen.json already
    for ck in $(ls "$dir"/checkpoint_*.json | sort | head -n -1); do
      local step
      step=$(basename "$ck" .json); step=$((10#${step#checkpoint_}))
      local r="$dir/curve_seen_$step.json"
      [ -f "$r" ] || "$ig" policy eval --model "$dir" --split seen --checkpoint "$step" --envs 25 \
        "${episodes[@]}" --out "$r"
    done
  done
}

# train MODEL_DIR (the arguments after it go to `policy train`), then evaluate it
train_and_evaluate() {
  local dir=$1
  shift
  "$ig" policy train "$@" "${train_args[@]}" "${thread_args[@]}" --out "$dir"
  evaluate "$dir"
}

# with JOBS > 1: run train_and_evaluate in the background, at most JOBS at once;
# the first failure waits for the others and stops the script. (Polled, not
# `wait -n`: bash 5.2's wait -n misses a job that ended before the call.)
declare -A job_names=()
wait_for_one() {
  local pid status
  while :; do
    for pid in "${!job_names[@]}"; do
      kill -0 "$pid" 2>/dev/null && continue
      status=0
      wait "$pid" || status=$?
      if [ "$status" -ne 0 ]; then
        echo "policy_tables: ${job_names[$pid]} failed (exit $status); its log: ${job_names[$pid]}.log" >&2
        wait || true
        exit 1
      fi
      echo "policy_tables: finished ${job_names[$pid]}"
      unset "job_names[$pid]"
      return
    done
    sleep 5
  done
}
launch() {
  local dir=$1
  for split in $splits; do results+=("$dir/results_$split.json"); done
  if [ "$jobs_max" -le 1 ]; then
    train_and_evaluate "$@"
    return
  fi
  while [ "${#job_names[@]}" -ge "$jobs_max" ]; do wait_for_one; done
  mkdir -p "$(dirname "$dir")"
  train_and_evaluate "$@" > "$dir.log" 2>&1 &
  job_names[$!]=$dir
  echo "policy_tables: started $dir (log: $dir.log)"
}

for task in $tasks; do
  d="$out/$task"
  mkdir -p "$d"
  if ! ls "$d"/demos/*.h5 >/dev/null 2>&1; then
    "$ig" demos generate --task "$task" --num "$num" --seed 0 --out "$d/demos" --workers 2
  fi
  demos=$(ls "$d"/demos/*.h5 | head -n 1)
  concepts=concepts/$task.json
  [ -f "$d/scores.h5" ] || "$ig" score --vlm synthetic --preset "$preset" --seed 0 --demos "$demos" \
    --concepts "$concepts" --out "$d/scores.h5"
  for src in $sources; do
    [ "$src" = all-states ] && continue  # not a file: every state is a key state (policy train --keys all-states)
    [ -f "$d/keys_$src.json" ] || "$ig" ground --demos "$demos" --concepts "$concepts" --scores "$d/scores.h5" \
      --method "$src" --seed 0 --out "$d/keys_$src.json"
  done
  splits="seen unseen"
  [ "$task" = TurnFaucet ] && splits="seen unseen zero-shot"
  for seed in $seeds; do
    for arch in $archs; do
      launch "$d/policy/${arch}${suffix}_s$seed" \
        --demos "$demos" --arch "$arch" --schedule "$schedule" --seed "$seed"
    done
    for src in $sources; do
      keys="$d/keys_$src.json"
      [ "$src" = all-states ] && keys=all-states
      launch "$d/policy/cotpc_${src}${suffix}_s$seed" \
        --demos "$demos" --keys "$keys" --arch cotpc --schedule "$schedule" --seed "$seed"
    done
  done
done
while [ "${#job_names[@]}" -gt 0 ]; do wait_for_one; done
# only keys and scores asked for (ARCHS=" " SOURCES=" "): no table to print
[ "${#results[@]}" -gt 0 ] || exit 0
"$ig" policy table --results "${results[@]}" | tee "$out/tables.md"
