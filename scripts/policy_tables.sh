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
#        also evaluated on the seen split, for the learning curve)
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
episodes=()
[ -n "${EPISODES:-}" ] && episodes=(--episodes "$EPISODES")
cd "$(dirname "$0")/.."
results=()

# evaluate MODEL_DIR on every split; with a CURVE match also every checkpoint
evaluate() {
  local dir=$1 name=$2
  for split in $splits; do
    local r="$dir/results_$split.json"
    [ -f "$r" ] || "$ig" policy eval --model "$dir" --split "$split" --envs 25 "${episodes[@]}" --out "$r"
    results+=("$r")
  done
  for c in $curve; do
    [ "${name%_s*}" = "$c" ] || continue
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
      m="$d/policy/${arch}_s$seed"
      "$ig" policy train --demos "$demos" --arch "$arch" --schedule "$schedule" --seed "$seed" --out "$m"
      evaluate "$m" "${arch}_s$seed"
    done
    for src in $sources; do
      m="$d/policy/cotpc_${src}_s$seed"
      keys="$d/keys_$src.json"
      [ "$src" = all-states ] && keys=all-states
      "$ig" policy train --demos "$demos" --keys "$keys" --arch cotpc --schedule "$schedule" \
        --seed "$seed" --out "$m"
      evaluate "$m" "cotpc_${src}_s$seed"
    done
  done
done
"$ig" policy table --results "${results[@]}" | tee "$out/tables.md"
