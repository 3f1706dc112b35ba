#!/usr/bin/env bash
# The grounding table on the scores of several VLMs side by side (issue 13,
# docs/clip.md, "Grounding on a CLIP that sees our frames"): for each task's
# held-out demos, each VLM's scores, every method x seed grounded and measured
# against the simulator's ground truth, then one table of MAE (frames) with
# the mean and spread over seeds. Every step skips outputs that exist, so the
# script can be stopped and run again.
# Usage: scripts/ground_table.sh PROGRAM OUT_DIR DEMOS_DIR
#   DEMOS_DIR/<Task>/*.h5: the held-out demos of each task
#   env: TASKS ("PickCube StackCube PegInsertionSide TurnFaucet"), SEEDS ("0 1 2"),
#        VLMS (label=spec, spec: clip:WEIGHTS or synthetic:PRESET;
#              default "synthetic-medium=synthetic:medium"),
#        METHODS ("vlm-only ksl-vlm-only infoground clip-threshold awe uvd"), EPOCHS (200)
set -euo pipefail
ig=${1:?program}
out=${2:?output directory}
demos_dir=${3:?held-out demos directory}
tasks=${TASKS:-PickCube StackCube PegInsertionSide TurnFaucet}
seeds=${SEEDS:-0 1 2}
vlms=${VLMS:-synthetic-medium=synthetic:medium}
methods=${METHODS:-vlm-only ksl-vlm-only infoground clip-threshold awe uvd}
epochs=${EPOCHS:-200}
cd "$(dirname "$0")/.."
mkdir -p "$out"
evals=()
for task in $tasks; do
  demos=$(ls "$demos_dir/$task"/*.h5 | head -n 1)
  concepts=concepts/$task.json
  d="$out/$task"
  mkdir -p "$d"
  [ -f "$d/keys_oracle.json" ] || "$ig" -q ground --demos "$demos" --concepts "$concepts" --method oracle \
    --out "$d/keys_oracle.json"
  for v in $vlms; do
    label=${v%%=*}; spec=${v#*=}
    scores="$d/scores_$label.h5"
    if [ ! -f "$scores" ]; then
      case "$spec" in
        clip:*) "$ig" score --vlm clip --weights "${spec#clip:}" --demos "$demos" --concepts "$concepts" --out "$scores" ;;
        synthetic:*) "$ig" score --vlm synthetic --preset "${spec#synthetic:}" --seed 0 --demos "$demos" \
          --concepts "$concepts" --out "$scores" ;;
        *) echo "ground_table.sh: VLMS: '$v' is not label=clip:WEIGHTS or label=synthetic:PRESET" >&2; exit 1 ;;
      esac
    fi
    for m in $methods; do
      for s in $seeds; do
        keys="$d/keys_${label}_${m}_s$s.json"
        ev="$d/eval_${label}_${m}_s$s.json"
        if [ ! -f "$ev" ]; then
          [ -f "$keys" ] || "$ig" -q ground --demos "$demos" --concepts "$concepts" --scores "$scores" --method "$m" \
            --seed "$s" --epochs "$epochs" --out "$keys" >/dev/null
          "$ig" ground-eval --keys "$keys" --demos "$demos" --concepts "$concepts" --json > "$ev.tmp"
          mv "$ev.tmp" "$ev"
        fi
        evals+=("$task:$label:$m:$s=$ev")
        # methods that ignore the seed (the argmax, the thresholds, awe, uvd) run once
        case "$m" in infoground|ksl-vlm-only) ;; *) break ;; esac
      done
    done
  done
done
/usr/bin/python3 scripts/analysis/ground_table.py "${evals[@]}" | tee "$out/table.md"
