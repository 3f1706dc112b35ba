#!/usr/bin/env bash
# The paper's policy tables on our simulated tasks (docs/policy.md, "Tables"):
# for each task, 500 demos -> synthetic-VLM scores -> key states from every
# source -> BC, DT and CoTPC per key source x seeds under a named schedule
# -> rollouts on the seen and unseen splits (TurnFaucet also zero-shot) ->
# `policy table`. Every step skips outputs that already exist, and training
# resumes, so the script can be stopped and run again.
# Usage: scripts/policy_tables.sh PROGRAM OUT_DIR
#   env: TASKS ("PickCube StackCube"), SEEDS ("0 1 2"), SCHEDULE (cpu), NUM (500),
#        SOURCES (keys for CoTPC), ARCHS ("bc dt"), PRESET (medium)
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
cd "$(dirname "$0")/.."
results=()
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
    [ -f "$d/keys_$src.json" ] || "$ig" ground --demos "$demos" --concepts "$concepts" --scores "$d/scores.h5" \
      --method "$src" --seed 0 --out "$d/keys_$src.json"
  done
  splits="seen unseen"
  [ "$task" = TurnFaucet ] && splits="seen unseen zero-shot"
  for seed in $seeds; do
    models=()
    for arch in $archs; do
      "$ig" policy train --demos "$demos" --arch "$arch" --schedule "$schedule" --seed "$seed" \
        --out "$d/policy/${arch}_s$seed"
      models+=("${arch}_s$seed")
    done
    for src in $sources; do
      "$ig" policy train --demos "$demos" --keys "$d/keys_$src.json" --arch cotpc --schedule "$schedule" \
        --seed "$seed" --out "$d/policy/cotpc_${src}_s$seed"
      models+=("cotpc_${src}_s$seed")
    done
    for m in "${models[@]}"; do
      for split in $splits; do
        r="$d/policy/$m/results_$split.json"
        [ -f "$r" ] || "$ig" policy eval --model "$d/policy/$m" --split "$split" --envs 25 --out "$r"
        results+=("$r")
      done
    done
  done
done
"$ig" policy table --results "${results[@]}" | tee "$out/tables.md"
