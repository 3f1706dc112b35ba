#!/usr/bin/env bash
# The main job on bundled defaults: simulate PickCube demonstrations with the
# scripted experts, score them with the synthetic VLM, ground the bundled
# concepts with InfoGround and with VLM-only, and print the grounding error
# of both against the simulator's ground truth.
# Usage: scripts/demo.sh PROGRAM OUT_DIR   (env: TASK, NUM, EPOCHS, PRESET)
set -euo pipefail
ig=${1:?program}
out=${2:?output directory}
task=${TASK:-PickCube}
num=${NUM:-200}
epochs=${EPOCHS:-100}
preset=${PRESET:-medium}
cd "$(dirname "$0")/.."
concepts=concepts/$task.json
mkdir -p "$out"

echo "== 1/4 demonstrations: $num $task episodes from the scripted experts"
if ! ls "$out"/demos/*.h5 >/dev/null 2>&1; then
  "$ig" demos generate --task "$task" --num "$num" --seed 0 --out "$out/demos" --workers 2
fi
demos=$(ls "$out"/demos/*.h5 | head -n 1)
"$ig" demos info "$demos"

echo "== 2/4 compatibility scores: synthetic VLM, preset $preset"
"$ig" score --vlm synthetic --preset "$preset" --seed 0 --demos "$demos" --concepts "$concepts" \
  --out "$out/scores.h5"

echo "== 3/4 grounding: InfoGround (KSL-Net + Maximal Information Boost) and VLM-only"
"$ig" ground --demos "$demos" --concepts "$concepts" --scores "$out/scores.h5" \
  --method infoground --epochs "$epochs" --seed 0 --out "$out/keys_infoground.json"
"$ig" ground --demos "$demos" --concepts "$concepts" --scores "$out/scores.h5" \
  --method vlm-only --out "$out/keys_vlm_only.json"

echo "== 4/4 grounding error against the simulator's ground truth"
for m in infoground vlm_only; do
  echo "-- $m"
  "$ig" ground-eval --keys "$out/keys_$m.json" --demos "$demos" --concepts "$concepts" \
    | tee "$out/eval_$m.txt"
  "$ig" ground-eval --keys "$out/keys_$m.json" --demos "$demos" --concepts "$concepts" --json \
    > "$out/eval_$m.json"
done
echo
echo "outputs in $out: demos/, scores.h5, keys_*.json, eval_*.txt|json"
