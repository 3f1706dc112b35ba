#!/usr/bin/env bash
# `make fuzz`: runs every libFuzzer harness of fuzz/ for SECONDS each on a
# seed corpus made from the fixtures, and writes a table of executions,
# coverage and findings to BUILD/fuzz-report.md.
#   scripts/fuzz.sh BUILD SECONDS [HARNESS...]
set -euo pipefail
BUILD=${1:?build dir}; SECONDS_EACH=${2:-180}; shift 2 || true
ROOT=$(cd "$(dirname "$0")/.." && pwd)
SHARED=${IG_SHARED_DIR:-$ROOT/../shared}
FX=$SHARED/fixtures
CORPUS=$BUILD/fuzz-corpus; FIND=$BUILD/fuzz-findings
mkdir -p "$CORPUS" "$FIND"
PY=/usr/bin/python3   # Debian's, with h5py

seed() {  # seed NAME FILE...: copy seeds into the harness corpus (once)
  local d=$CORPUS/$1; shift; mkdir -p "$d"
  for f in "$@"; do [ -e "$f" ] && cp -n "$f" "$d/" || true; done
}
split_pair() {  # an .h5 and its .json as one input (fuzz/fuzz_input_file.h)
  { cat "$1"; printf '\n--IGSPLIT--\n'; cat "$2"; } > "$3"
}

mkdir -p "$CORPUS/fuzz_demo_h5"
split_pair "$FX/real-demos/maniskill2_pickcube_v3_sim2real/trajectory.h5" \
  "$FX/real-demos/maniskill2_pickcube_v3_sim2real/trajectory.json" "$CORPUS/fuzz_demo_h5/ms2_pickcube"
split_pair "$FX/real-demos/edge_cases/ms3_unclosed_PickCube-v1_20241206_140135.h5" \
  "$FX/real-demos/edge_cases/ms3_unclosed_PickCube-v1_20241206_140135.json" "$CORPUS/fuzz_demo_h5/ms3_unclosed"
seed fuzz_demo_h5 "$FX/real-demos/edge_cases/ms3_empty_no_trajectories_800B.h5" "$FX/real-demos/edge_cases/ms3_truncated_96B.h5"

mkdir -p "$CORPUS/fuzz_scores" "$CORPUS/fuzz_safetensors" "$CORPUS/fuzz_keys" "$CORPUS/fuzz_hf_config"
$PY - "$CORPUS" <<'PY'
import sys, json, struct, h5py, numpy as np
c = sys.argv[1]
# A small scores file in the documented layout (docs/format-scores.md).
with h5py.File(c + "/fuzz_scores/small.h5", "w") as f:
    f["scores"] = np.random.RandomState(0).rand(2, 2, 2, 6).astype("f4")
    f["lengths"] = np.array([6, 5], dtype="i4")
    f["image_embeddings"] = np.random.RandomState(1).rand(2, 6, 4).astype("f4")
    f["text_embeddings"] = np.random.RandomState(2).rand(2, 2, 4).astype("f4")
    f.attrs["version"] = np.int32(1); f.attrs["vlm"] = "synthetic"; f.attrs["logit_scale"] = 100.0
    f.attrs["demos"] = "d.h5"; f.attrs["concepts"] = "c.json"; f.attrs["seed"] = np.int64(0); f.attrs["frame_stride"] = np.int32(1)
# A tiny safetensors file: header JSON then the raw tensors.
def st(path, tensors):
    header, blob = {"__metadata__": {"format": "pt"}}, b""
    for name, arr in tensors:
        raw = arr.tobytes()
        header[name] = {"dtype": {"float32": "F32", "float16": "F16", "int64": "I64"}[str(arr.dtype)],
                        "shape": list(arr.shape), "data_offsets": [len(blob), len(blob) + len(raw)]}
        blob += raw
    h = json.dumps(header).encode()
    open(path, "wb").write(struct.pack("<Q", len(h)) + h + blob)
st(c + "/fuzz_safetensors/tiny.safetensors", [("a", np.arange(6, dtype="f4").reshape(2, 3)),
                                               ("b", np.arange(4, dtype="f2")), ("c", np.arange(3, dtype="i8"))])
keys = {"version": 1, "method": "infoground", "parameters": {"seed": 0}, "task": "PickCube", "demos": "d.h5",
        "concepts": "c.json", "scores": "s.h5", "concept_names": ["a", "b"],
        "trajectories": [{"episode_id": 0, "length": 10, "keys": [{"index": 2, "probability": 0.5},
                                                                  {"index": 7, "probability": 0.9}]}]}
json.dump(keys, open(c + "/fuzz_keys/keys.json", "w"))
cfg = {"projection_dim": 512, "logit_scale_init_value": 2.6592,
       "text_config": {"hidden_size": 512, "num_attention_heads": 8, "num_hidden_layers": 12, "vocab_size": 49408,
                       "max_position_embeddings": 77},
       "vision_config": {"hidden_size": 768, "num_attention_heads": 12, "num_hidden_layers": 12, "patch_size": 32,
                         "image_size": 224}}
json.dump(cfg, open(c + "/fuzz_hf_config/config.json", "w"))
PY
seed fuzz_concept_spec "$ROOT"/concepts/*.json
seed fuzz_png "$FX"/clip/img*.png
# a TorchScript module (OpenAI-style, tiny ViT) and a torch.save archive (the CoTPC reference weights)
seed fuzz_torchscript "$FX/clip/tiny_vit.jit.pt" "$ROOT/tests/policy/fixtures/cotpc_reference.pt"
mkdir -p "$CORPUS/fuzz_llm_reply" "$CORPUS/fuzz_bpe"
printf '%s' 'Sure! ```json
{"1": "Robotic arm is above the cube.", 2: '"'"'Gripper has grasped the cube'"'"', "3": "Cube is lifted",}
```' > "$CORPUS/fuzz_llm_reply/fenced"
printf '%s' '1. The arm reaches the cube
2) The gripper closes // done' > "$CORPUS/fuzz_llm_reply/list"
printf '%s' '{"1": ["a", "b", "c"], "2": ["d", "e"' > "$CORPUS/fuzz_llm_reply/cut"
printf '%s' 'a photo of a robot arm grasping a red cube' > "$CORPUS/fuzz_bpe/ascii"
printf '%s' 'Ünïcödé — 日本語のテキスト 🤖 &amp; <b>html</b>  spaces' > "$CORPUS/fuzz_bpe/unicode"

HARNESSES=("$@")
[ ${#HARNESSES[@]} -gt 0 ] || HARNESSES=(fuzz_demo_h5 fuzz_scores fuzz_concept_spec fuzz_keys fuzz_llm_reply fuzz_png
                                         fuzz_bpe fuzz_hf_config fuzz_safetensors fuzz_torchscript)
REPORT=${FUZZ_REPORT:-$BUILD/fuzz-report.md}  # FUZZ_REPORT: two runs side by side, each with its own report
echo "| harness | seconds | executions | exec/s | coverage (edges) | features | corpus | findings |" > "$REPORT"
echo "|---|---|---|---|---|---|---|---|" >> "$REPORT"
status=0
for h in "${HARNESSES[@]}"; do
  exe=$BUILD/fuzz/$h
  [ -x "$exe" ] || { echo "fuzz: $exe not built" >&2; status=1; continue; }
  # each run's findings in a folder of their own, so that inputs kept from
  # an earlier run are not counted again
  run_find=$FIND/$h/run-$(date -u +%Y%m%dT%H%M%S)-$$
  mkdir -p "$run_find"
  log=$BUILD/fuzz-$h.log
  echo "fuzz: $h for ${SECONDS_EACH}s" >&2
  # -timeout: an input taking over 10 s is a hang finding; -rss_limit_mb: a
  # memory blow-up is one too. fast_unwind_on_malloc=0: libhdf5 has no frame
  # pointers, so without the slow unwinder its allocations have one-frame
  # stacks and scripts/lsan.supp's leak:H5F_open cannot match them.
  set +e
  ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0 LSAN_OPTIONS=suppressions=$ROOT/scripts/lsan.supp OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1 nice "$exe" -max_total_time="$SECONDS_EACH" \
    -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$run_find/" \
    "$CORPUS/$h" > "$log" 2>&1
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | grep -o '[0-9]*' || echo "?")
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | grep -o '[0-9]*' || echo "?")
  corp=$(echo "$last" | grep -o 'corp: [0-9]*' | grep -o '[0-9]*' || echo "?")
  finds=$(find "$run_find" -type f | wc -l)
  [ "$finds" -eq 0 ] || status=1
  echo "| $h | $SECONDS_EACH | $execs | $rate | $cov | $ft | $corp | $finds |" >> "$REPORT"
done
cat "$REPORT"
exit $status
