#!/usr/bin/env bash
# The main job on bundled defaults: simulate PickCube demonstrations with the
# scripted experts, score them with the synthetic VLM, ground the bundled
# concepts with InfoGround and with VLM-only, print the grounding error of
# both against the simulator's ground truth, then train a short CoTPC policy
# on the InfoGround keys and a DT policy, evaluate both on the seen and
# unseen splits, print their success table, and write the report of the run
# (one HTML page, docs/report.md) and print its path.
# Usage: scripts/demo.sh PROGRAM OUT_DIR
#   (env: TASK, NUM, EPOCHS, PRESET, POLICY_SCHEDULE, EVAL_EPISODES)
set -euo pipefail
ig=${1:?program}
out=${2:?output directory}
task=${TASK:-PickCube}
num=${NUM:-200}
# KSL-Net at its default 200 epochs: the annealed smoothing narrows over 0.8 of them, and at 100
# this cell gave 1.72 frames against 1.36 at 200 (2026-12-16; ~15 s more)
epochs=${EPOCHS:-200}
preset=${PRESET:-medium}
schedule=${POLICY_SCHEDULE:-demo}
episodes=${EVAL_EPISODES:-25}
cd "$(dirname "$0")/.."
concepts=concepts/$task.json
mkdir -p "$out"

echo "== 1/7 demonstrations: $num $task episodes from the scripted experts"
if ! ls "$out"/demos/*.h5 >/dev/null 2>&1; then
  "$ig" demos generate --task "$task" --num "$num" --seed 0 --out "$out/demos" --workers 2
fi
demos=$(ls "$out"/demos/*.h5 | head -n 1)
"$ig" demos info "$demos"

echo "== 2/7 compatibility scores: synthetic VLM, preset $preset"
"$ig" score --vlm synthetic --preset "$preset" --seed 0 --demos "$demos" --concepts "$concepts" \
  --out "$out/scores.h5"

echo "== 3/7 grounding: InfoGround (KSL-Net + Maximal Information Boost) and VLM-only"
"$ig" ground --demos "$demos" --concepts "$concepts" --scores "$out/scores.h5" \
  --method infoground --epochs "$epochs" --seed 0 --out "$out/keys_infoground.json"
"$ig" ground --demos "$demos" --concepts "$concepts" --scores "$out/scores.h5" \
  --method vlm-only --out "$out/keys_vlm_only.json"

echo "== 4/7 grounding error against the simulator's ground truth"
for m in infoground vlm_only; do
  echo "-- $m"
  "$ig" ground-eval --keys "$out/keys_$m.json" --demos "$demos" --concepts "$concepts" \
    | tee "$out/eval_$m.txt"
  "$ig" ground-eval --keys "$out/keys_$m.json" --demos "$demos" --concepts "$concepts" --json \
    > "$out/eval_$m.json"
done

echo "== 5/7 policies: CoTPC on the InfoGround keys and DT, schedule '$schedule' (a short CPU run, docs/policy.md)"
"$ig" policy train --demos "$demos" --keys "$out/keys_infoground.json" --arch cotpc --schedule "$schedule" \
  --seed 0 --out "$out/policy/cotpc_infoground"
"$ig" policy train --demos "$demos" --arch dt --schedule "$schedule" --seed 0 --out "$out/policy/dt"

echo "== 6/7 rollouts: $episodes episodes per split, 25 environments at a time"
results=()
for m in cotpc_infoground dt; do
  for split in seen unseen; do
    "$ig" policy eval --model "$out/policy/$m" --split "$split" --episodes "$episodes" --envs 25 \
      --out "$out/policy/$m/results_$split.json"
    results+=("$out/policy/$m/results_$split.json")
  done
done
"$ig" policy table --results "${results[@]}" | tee "$out/policy/table.md"

# The report reads the same files: the grounding-error tables and charts of
# both keys files, and the success tables and learning curves of the
# policies (frames re-rendered by replay: the demos store none).
echo "== 7/7 report: one self-contained HTML page of this run"
"$ig" report --demos "$demos" --concepts "$concepts" --scores "$out/scores.h5" \
  --keys "$out/keys_infoground.json" "$out/keys_vlm_only.json" --policy-results "${results[@]}" \
  --out "$out/report.html"
echo
echo "outputs in $out: demos/, scores.h5, keys_*.json, eval_*.txt|json, policy/*/ (checkpoints, results_*.json), policy/table.md, report.html"
echo "report: $out/report.html (open it in a browser; it needs no network)"
