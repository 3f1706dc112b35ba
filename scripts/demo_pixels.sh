#!/usr/bin/env bash
# The from-pixels variant of `make demo` (docs/clip.md, "From pixels"): a
# small CLIP learnt from our own rendered frames and state captions stands
# in for a real VLM, so the grounding's errors come from pixels rather than
# from the synthetic VLM's designed noise.
#   render: training demos (seeds 50000..) replayed and rendered from the
#           workspace camera at the model's size (the demos store no frames);
#   train:  `clip train` on their frames and captions (or MODEL=FILE reuses a
#           trained model and skips it);
#   score:  `clip eval` (caption retrieval) and `score --vlm clip` on
#           held-out demos of other seeds (0..);
#   ground: InfoGround, KSL-Net without the boost, and the VLM argmax;
#   eval:   their error against the simulator's ground truth.
# Usage: scripts/demo_pixels.sh PROGRAM OUT_DIR
#   (env: TASK, TRAIN_NUM, NUM, EPOCHS, CLIP_EPOCHS, CLIP_EVERY, CLIP_BATCH, MODEL)
set -euo pipefail
ig=${1:?program}
out=${2:?output directory}
task=${TASK:-PickCube}
train_num=${TRAIN_NUM:-30}
num=${NUM:-50}
epochs=${EPOCHS:-100}
clip_epochs=${CLIP_EPOCHS:-8}
clip_every=${CLIP_EVERY:-1}
clip_batch=${CLIP_BATCH:-64}
model=${MODEL:-}
cd "$(dirname "$0")/.."
concepts=concepts/$task.json
mkdir -p "$out"

demos_of() {  # DIR SEED COUNT -> the demo file (generated once)
  if ! ls "$1"/*.h5 >/dev/null 2>&1; then
    "$ig" demos generate --task "$task" --num "$3" --seed "$2" --out "$1" --workers 2 >/dev/null
  fi
  ls "$1"/*.h5 | head -n 1
}

echo "== 1/5 demonstrations: $train_num $task episodes to train on (seed 50000), $num held out (seed 0)"
train=$(demos_of "$out/train" 50000 "$train_num")
held_out=$(demos_of "$out/held_out" 0 "$num")

if [ -z "$model" ]; then
  model=$out/clip.safetensors
  echo "== 2/5 a small CLIP trained on their frames (workspace camera, 64 px) and state captions"
  "$ig" clip train --demos "$train" --out "$model" --every "$clip_every" --epochs "$clip_epochs" --batch "$clip_batch" \
    --warmup 20 --lr 1e-3 --seed 0
else
  echo "== 2/5 reusing the trained CLIP $model"
fi

echo "== 3/5 caption retrieval on the held-out demos, then their compatibility scores from pixels"
"$ig" clip eval --weights "$model" --demos "$held_out" --every 5 | tee "$out/retrieval.md"
"$ig" score --vlm clip --weights "$model" --demos "$held_out" --concepts "$concepts" --out "$out/scores.h5"

echo "== 4/5 grounding: InfoGround, KSL-Net without the boost, VLM argmax"
for m in infoground ksl-vlm-only; do
  "$ig" ground --demos "$held_out" --concepts "$concepts" --scores "$out/scores.h5" \
    --method "$m" --epochs "$epochs" --seed 0 --out "$out/keys_$m.json"
done
"$ig" ground --demos "$held_out" --concepts "$concepts" --scores "$out/scores.h5" \
  --method vlm-only --out "$out/keys_vlm-only.json"

echo "== 5/5 grounding error against the simulator's ground truth"
for m in infoground ksl-vlm-only vlm-only; do
  echo "-- $m"
  "$ig" ground-eval --keys "$out/keys_$m.json" --demos "$held_out" --concepts "$concepts" | tee "$out/eval_$m.txt"
done
echo
echo "outputs in $out: train/, held_out/, clip.safetensors, retrieval.md, scores.h5, keys_*.json, eval_*.txt"
