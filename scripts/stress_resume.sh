#!/usr/bin/env bash
# Kill-and-resume stress: for each command, TRIALS times: start it, SIGKILL it
# at a random moment within its uninterrupted run time, run the same command
# again to the end, and compare the output's bytes with an uninterrupted
# run's; also check that no half-written file ever sat under a final name.
#   scripts/stress_resume.sh [PROGRAM] [TRIALS] [WORKDIR]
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
# stress LABEL OUTPUTS CMD...: OUTPUTS is a space-separated list of files the
# command writes (relative to $W/run); the command's --out points into $W/run.
stress() {
  local label=$1 outputs=$2; shift 2
  local cmd=("$@") ok=0 t0 t1 dur
  rm -rf "$W/ref" "$W/run"; mkdir -p "$W/ref" "$W/run"
  t0=$(now)
  (cd "$W/ref" && run "${cmd[@]}" >/dev/null) || { echo "$label: reference run failed"; return 1; }
  t1=$(now); dur=$(echo "$t1 - $t0" | bc)
  for i in $(seq 1 "$TRIALS"); do
    rm -rf "$W/run"; mkdir -p "$W/run"
    (cd "$W/run" && exec "$IG" --quiet --threads 1 "${cmd[@]}" >/dev/null 2>&1) &
    local pid=$!
    sleep "$(echo "scale=3; $dur * $RANDOM / 32768" | bc)"
    kill -9 "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
    # A reader never sees a half-written file: whatever sits under a final
    # name now must be complete (readable by the program).
    local good=1
    for o in $outputs; do
      if [ -e "$W/run/$o" ]; then case $o in
        *.h5) case $o in $NAME*) run demos info "$W/run/$o" >/dev/null 2>&1 || good=0 ;; esac ;;
        *.json) /usr/bin/python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$W/run/$o" 2>/dev/null || good=0 ;;
      esac; fi
    done
    (cd "$W/run" && run "${cmd[@]}" >/dev/null 2>&1) || good=0
    for o in $outputs; do cmp -s "$W/ref/$o" "$W/run/$o" || good=0; done
    [ "$good" -eq 1 ] && ok=$((ok + 1))
  done
  echo "$label: $ok/$TRIALS resumed to identical output (uninterrupted run ${dur%.*}s)"
}

# Inputs for score and ground: demos made once.
mkdir -p "$W/in"
run demos generate --task PickCube --num 30 --seed 0 --out "$W/in" >/dev/null || exit 1
cp "$ROOT/concepts/PickCube.json" "$W/in/concepts.json"
run score --vlm synthetic --preset medium --demos "$W/in/$NAME.h5" --concepts "$W/in/concepts.json" \
  --out "$W/in/scores.h5" >/dev/null || exit 1

stress "demos generate" "d/$NAME.h5 d/$NAME.json" demos generate --task PickCube --num 30 --seed 7 --out d
stress "score" "scores.h5" score --vlm synthetic --preset medium --demos "$W/in/$NAME.h5" \
  --concepts "$W/in/concepts.json" --out scores.h5
stress "ground (KSL-Net)" "keys.json" ground --demos "$W/in/$NAME.h5" --concepts "$W/in/concepts.json" \
  --scores "$W/in/scores.h5" --epochs 60 --out keys.json
