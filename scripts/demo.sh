#!/usr/bin/env bash
# The main job on bundled defaults: simulate PickCube demonstrations with the
# scripted experts, score them with the synthetic VLM, ground the bundled
# concepts with InfoGround and with VLM-only, print the grounding error of
# both against the simulator's ground truth, then train a short CoTPC policy
# on the InfoGround keys and a DT policy, evaluate both on the seen and
# unseen splits and print their success table.
# Usage: scripts/demo.sh PROGRAM OUT_DIR
#   (env: TASK, NUM, EPOCHS, PRESET, POLICY_SCHEDULE, EVAL_EPISODES)
set -euo pipefail
ig=${1:?program}
out=${2:?output directory}
task=${TASK:-PickCube}
num=${NUM:-200}
epochs=${EPOCHS:-100}
preset=${PRESET:-medium}
schedule=${POLICY_SCHEDULE:-demo}
episodes=${EVAL_EPISODES:-25}
cd "$(dirname "$0")/.."
concepts=concepts/$task.json
mkdir -p "$out"

echo "== 1/6 demonstrations: $num $task episodes from the scripted experts"
if ! ls "$out"/demos/*.h5 >/dev/null 2>&1; then
  "$ig" demos generate --task "$task" --num "$num" --seed 0 --out "$out/demos" --workers 2
fi
demos=$(ls "$out"/demos/*.h5 | head -n 1)
"$ig" demos info "$demos"

echo "== 2/6 compatibility scores: synthetic VLM, preset $preset"
"$ig" score --vlm synthetic --preset "$preset" --seed 0 --demos "$demos" --concepts "$concepts" \
  --out "$out/scores.h5"

echo "== 3/6 grounding: InfoGround (KSL-Net + Maximal Information Boost) and VLM-only"
"$ig" ground --demos "$demos" --concepts "$concepts" --scores "$out/scores.h5" \
  --method infoground --epochs "$epochs" --seed 0 --out "$out/keys_infoground.json"
"$ig" ground --demos "$demos" --concepts "$concepts" --scores "$out/scores.h5" \
  --method vlm-only --out "$out/keys_vlm_only.json"

echo "== 4/6 grounding error against the simulator's ground truth"
for m in infoground vlm_only; do
  echo "-- $m"
  "$ig" ground-eval --keys "$out/keys_$m.json" --demos "$demos" --concepts "$concepts" \
    | tee "$out/eval_$m.txt"
  "$ig" ground-eval --keys "$out/keys_$m.json" --demos "$demos" --concepts "$concepts" --json \
    > "$out/eval_$m.json"
done

echo "== 5/6 policies: CoTPC on the InfoGround keys and DT, schedule '$schedule' (a short CPU run, docs/policy.md)"
"$ig" policy train --demos "$demos" --keys "$out/keys_infoground.json" --arch cotpc --schedule "$schedule" \
  --seed 0 --out "$out/policy/cotpc_infoground"
"$ig" policy train --demos "$demos" --arch dt --schedule "$schedule" --seed 0 --out "$out/policy/dt"

echo "== 6/6 rollouts: $episodes episodes per split, 25 environments at a time"
results=()
for m in cotpc_infoground dt; do
  for split in seen unseen; do
    "$ig" policy eval --model "$out/policy/$m" --split "$split" --episodes "$episodes" --envs 25 \
      --out "$out/policy/$m/results_$split.json"
    results+=("$out/policy/$m/results_$split.json")
  done
done
"$ig" policy table --results "${results[@]}" | tee "$out/policy/table.md"
echo
echo "outputs in $out: demos/, scores.h5, keys_*.json, eval_*.txt|json, policy/*/ (checkpoints, results_*.json), policy/table.md"

# ---- report: one self-contained HTML page of this run (infoground report,
# docs/report.md): grounding-error tables, f^c curves, key frames, and the
# policies' success tables and learning curves when policy results exist.
echo
echo "== report: one HTML page of this run"
report_demos=$(ls "$out"/demos/*.h5 | head -n 1)
report_policy=()
for f in "$out"/policy/*/results_*.json; do
  [ -e "$f" ] && report_policy+=(--policy-results "$f")
done
"$ig" report --demos "$report_demos" --concepts "concepts/$task.json" --scores "$out/scores.h5" \
  --keys "$out/keys_infoground.json" "$out/keys_vlm_only.json" "${report_policy[@]}" --out "$out/report.html"
echo "report: $out/report.html (open it in a browser; it needs no network)"
