#!/usr/bin/env bash
# Runs every benchmark program (bench/*.cpp -> BUILD/bench_*) and writes one
# report, bench/results/latest.md, headed by date, machine and command.
# Usage: scripts/bench.sh BUILD_DIR [bench_name ...]
# Extra arguments for one program: BENCH_ARGS_<name>="..." (e.g.
# BENCH_ARGS_bench_ground="--full"); they are recorded in the report.
set -euo pipefail
# libgomp reads this when it loads; busy-waiting costs LibTorch 1.3-2.8x here.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}
build=${1:-build}
shift || true
cd "$(dirname "$0")/.."
mkdir -p bench/results
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in bench/*.cpp; do names+=("$(basename "$f" .cpp)"); done
fi
out=bench/results/latest.md
tmp=$(mktemp bench/results/.latest.XXXXXX)
trap 'rm -f "$tmp"' EXIT
{
  echo "# infoground benchmarks"
  echo
  echo "- date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "- machine: $(nproc) cores, $(free -g | awk '/Mem:/{print $2}') GiB, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
  echo "- commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "- command: make bench (scripts/bench.sh $build ${names[*]})"
  echo
} > "$tmp"
status=0
for n in "${names[@]}"; do
  exe="$build/$n"
  if [ ! -x "$exe" ]; then echo "bench: $exe not built" >&2; status=1; continue; fi
  echo "bench: running $n" >&2
  start=$(date +%s)
  argvar="BENCH_ARGS_$n"
  args=${!argvar:-}
  { echo "## $n $args"; echo; } >> "$tmp"
  # shellcheck disable=SC2086
  if ! "$exe" $args >> "$tmp"; then echo "bench: $n failed" >&2; echo "(failed)" >> "$tmp"; status=1; fi
  echo "" >> "$tmp"
  echo "_${n}: $(( $(date +%s) - start )) s_" >> "$tmp"
  echo "" >> "$tmp"
done
chmod 644 "$tmp"  # mktemp makes it private
mv "$tmp" "$out"
trap - EXIT
echo "bench: wrote $out" >&2
cat "$out"
exit $status
