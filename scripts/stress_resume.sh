#!/usr/bin/env bash
# Kill-and-resume stress: for each command, TRIALS times: start it, SIGKILL it
# at a random moment within its uninterrupted run time, run the same command
# again to the end, and compare the output's bytes with an uninterrupted
# run's; also check that no half-written file ever sat under a final name,
# and that the finished rerun left exactly the files of an uninterrupted run
# and no hidden ones (.NAME.tmp.<pid>, .NAME.resume*, .NAME.lock).
#   scripts/stress_resume.sh [PROGRAM] [TRIALS] [WORKDIR]
# STRESS_ONLY=TEXT runs only the commands whose label contains TEXT.
# Prints one line per command: "<command>: N/TRIALS resumed to identical output".
set -uo pipefail
IG=$(realpath "${1:-build/infoground}"); TRIALS=${2:-20}; W=$(realpath -m "${3:-$(mktemp -d /tmp/ig_stress.XXXX)}")
# (absolute: every run below starts in a directory of its own)
ROOT=$(cd "$(dirname "$0")/.." && pwd)
export OMP_WAIT_POLICY=PASSIVE
NAME=trajectory.state.pd_joint_delta_pos
mkdir -p "$W"
run() { "$IG" --quiet --threads 1 "$@"; }

now() { date +%s.%N; }
# same REF RUN [FIELDS]: the two files are equal byte for byte; with FIELDS
# (comma-separated JSON paths such as summary.seconds), equal byte for byte
# once those fields are removed from both. Only wall-clock timings are ever
# named here: everything else in a file must be the same bytes.
same() {
  if [ -z "${3:-}" ]; then cmp -s "$1" "$2"; return; fi
  /usr/bin/python3 - "$@" <<'PY' 2>/dev/null
import json, re, sys
ref, run, fields = sys.argv[1], sys.argv[2], sys.argv[3].split(",")
# Each named field must exist, hold a number, and be the only field of its
# name in the file; its number is then masked in the raw text, and the
# masked texts must be the same bytes (so the layout is compared too).
def masked(path):
    text = open(path, "rb").read()
    j = json.loads(text)
    for f in fields:
        o = j
        for p in f.split("."): o = o[p]
        assert isinstance(o, (int, float)) and not isinstance(o, bool), f
        leaf = re.escape(f.split(".")[-1]).encode()
        text, n = re.subn(b'("' + leaf + b'"\\s*:\\s*)-?[0-9][0-9.eE+-]*', b"\\1#", text)
        assert n == 1, (f, n)
    return text
sys.exit(0 if masked(ref) == masked(run) else 1)
PY
}
# Every path under a directory, hidden ones included, one a line, sorted.
listing() { (cd "$1" && find . -mindepth 1 | LC_ALL=C sort); }
hidden() { (cd "$1" && find . -mindepth 1 -name '.*' | LC_ALL=C sort); }
# stress LABEL OUTPUTS CMD...: OUTPUTS is a space-separated list of files the
# command writes (relative to $W/run); the command's --out points into $W/run.
# An entry FILE@FIELD,FIELD... is compared with those JSON fields removed
# (wall-clock timings; see same()).
stress() {
  local label=$1 outputs=$2; shift 2
  case $label in *"${STRESS_ONLY:-}"*) ;; *) return 0 ;; esac
  local cmd=("$@") ok=0 t0 t1 dur o f fields
  rm -rf "$W/ref" "$W/run"; mkdir -p "$W/ref" "$W/run"
  t0=$(now)
  (cd "$W/ref" && run "${cmd[@]}" >/dev/null) || { echo "$label: reference run failed"; return 1; }
  t1=$(now); dur=$(echo "$t1 - $t0" | bc)
  for o in $outputs; do
    [ -e "$W/ref/${o%%@*}" ] || { echo "$label: the reference run wrote no ${o%%@*}"; return 1; }
  done
  [ -z "$(hidden "$W/ref")" ] || { echo "$label: the reference run left hidden files: $(hidden "$W/ref" | tr '\n' ' ')"; return 1; }
  # Two uninterrupted runs agree (otherwise no kill could be judged).
  rm -rf "$W/run"; mkdir -p "$W/run"
  (cd "$W/run" && run "${cmd[@]}" >/dev/null) || { echo "$label: second uninterrupted run failed"; return 1; }
  for o in $outputs; do
    f=${o%%@*}; fields=; [ "$f" != "$o" ] && fields=${o#*@}
    same "$W/ref/$f" "$W/run/$f" "$fields" || { echo "$label: two uninterrupted runs differ in $f"; return 1; }
  done
  local why=()
  for i in $(seq 1 "$TRIALS"); do
    rm -rf "$W/run"; mkdir -p "$W/run"
    (cd "$W/run" && exec "$IG" --quiet --threads 1 "${cmd[@]}" >/dev/null 2>&1) &
    local pid=$!
    sleep "$(echo "scale=3; $dur * $RANDOM / 32768" | bc)"
    kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
    # A reader never sees a half-written file: whatever sits under a final
    # name now must be complete (readable by the program).
    local good=1 bad=
    for o in $outputs; do
      f=${o%%@*}
      if [ -e "$W/run/$f" ]; then case $f in
        *.h5) case $f in $NAME*|*/$NAME*) run demos info "$W/run/$f" >/dev/null 2>&1 || { good=0; bad+=" half-written:$f"; } ;; esac ;;
        *.json) /usr/bin/python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$W/run/$f" 2>/dev/null || { good=0; bad+=" half-written:$f"; } ;;
      esac; fi
    done
    (cd "$W/run" && run "${cmd[@]}" >/dev/null 2>"$W/rerun.err") || { good=0; bad+=" rerun-failed:$(head -c 200 "$W/rerun.err")"; }
    for o in $outputs; do
      f=${o%%@*}; fields=; [ "$f" != "$o" ] && fields=${o#*@}
      same "$W/ref/$f" "$W/run/$f" "$fields" || { good=0; bad+=" differs:$f"; }
    done
    # The finished rerun leaves what an uninterrupted run leaves: the same
    # files, and nothing hidden (temporaries, resume state, locks).
    [ -z "$(hidden "$W/run")" ] || { good=0; bad+=" stray:$(hidden "$W/run" | tr '\n' ',')"; }
    [ "$(listing "$W/ref")" = "$(listing "$W/run")" ] || { good=0; bad+=" other-files"; }
    if [ "$good" -eq 1 ]; then ok=$((ok + 1)); else why+=("trial $i:$bad"); fi
  done
  echo "$label: $ok/$TRIALS resumed to identical output (uninterrupted run ${dur%.*}s)"
  for o in "${why[@]+"${why[@]}"}"; do echo "  $o"; done
}

# Inputs for score and ground: demos made once.
mkdir -p "$W/in"
run demos generate --task PickCube --num 30 --seed 0 --out "$W/in" >/dev/null || exit 1
cp "$ROOT/concepts/PickCube.json" "$W/in/concepts.json"
run score --vlm synthetic --preset medium --demos "$W/in/$NAME.h5" --concepts "$W/in/concepts.json" \
  --out "$W/in/scores.h5" >/dev/null || exit 1
# Inputs for policy train and eval: the ground-truth keys of those demos, and
# a tiny CoTPC model trained on them (the same command as the train stress).
run ground --method oracle --demos "$W/in/$NAME.h5" --concepts "$W/in/concepts.json" \
  --out "$W/in/keys.json" >/dev/null || exit 1
TRAIN=(policy train --demos "$W/in/$NAME.h5" --keys "$W/in/keys.json" --arch cotpc --schedule demo
  --steps 100 --batch 16 --warmup 10 --checkpoint-every 25 --embed 64 --layers 2 --heads 4 --context 30)
(cd "$W/in" && run "${TRAIN[@]}" --out model >/dev/null) || exit 1

stress "demos generate" "d/$NAME.h5 d/$NAME.json" demos generate --task PickCube --num 30 --seed 7 --out d
stress "score" "scores.h5" score --vlm synthetic --preset medium --demos "$W/in/$NAME.h5" \
  --concepts "$W/in/concepts.json" --out scores.h5
# CLIP (the tests' tiny model, frames replayed and rendered at its 32 px):
# finished trajectories are kept in .scores.h5.resume/ and continued from.
SHARED=${IG_SHARED_DIR:-$ROOT/../shared}
stress "score (CLIP)" "scores.h5" score --vlm clip --weights "$SHARED/fixtures/clip/tiny_vit.safetensors" \
  --batch 4 --demos "$W/in/$NAME.h5" --concepts "$W/in/concepts.json" --out scores.h5
stress "ground (KSL-Net)" "keys.json" ground --demos "$W/in/$NAME.h5" --concepts "$W/in/concepts.json" \
  --scores "$W/in/scores.h5" --epochs 60 --out keys.json
# A checkpoint's .json (and latest.json, a copy of the newest) records the
# training's wall-clock time in "seconds"; everything else, the .pt weights
# and optimizer state included, must be the same bytes.
CK=
for s in 000025 000050 000075 000100; do CK+=" m/checkpoint_$s.pt m/checkpoint_$s.json@seconds"; done
stress "policy train (CoTPC)" "$CK m/latest.json@seconds" "${TRAIN[@]}" --out m
# results.json's summary holds the rollouts' wall-clock times (all runs
# together) and the rate derived from them; the episodes and rates must be
# the same bytes. 80 unseen episodes in batches of 2 (40 batches, about 21 s
# of CPU), so the kills land in many batches; 160 steps stay inside the
# model's global position table (context 30, 141 rows).
stress "policy eval" \
  "results.json@summary.seconds,summary.network_seconds,summary.physics_seconds,summary.episodes_per_second" \
  policy eval --model "$W/in/model" --split unseen --episodes 80 --envs 2 --max-steps 160 --out results.json
