#!/usr/bin/env bash
# A sweep against one long render of the same content, as the README reports it:
# tools/bench_sweep/sweep.yaml (100 variations of a 3 s, 480x480 talking timeline) and a
# 300 s timeline with the same keyframes and lines one after another
# (tools/bench_sweep/long_timeline.py), both with their data files. RUNS rounds
# (default 3) alternate the two, so the drift of a shared machine falls on both; each
# round's sweep is compared byte for byte with the first round's.
#   tools/bench-sweep.sh [RUNS] [JOBS]     (JOBS: the sweep's --jobs, default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
jobs=${2:-2}
for n in "$runs" "$jobs"; do
  if ! [[ "$n" =~ ^[1-9][0-9]*$ ]]; then
    echo "bench-sweep.sh: RUNS and JOBS must be positive whole numbers, not '$n'" >&2
    exit 2
  fi
done
omokage=${OMOKAGE:-$(bash tools/build.sh)/omokage}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp tools/bench_sweep/sweep.yaml "$work/sweep.yaml"
"$omokage" render "$work/sweep.yaml" --manifest-only -o "$work/first/%03d.mp4"
python3 tools/bench_sweep/long_timeline.py "$work/sweep.yaml" "$work/first/manifest.jsonl" \
  > "$work/long.yaml"
frames=9000

seconds() {  # seconds COMMAND...: the command's wall time
  local start end
  start=$(date +%s.%N)
  "$@"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { print b - a }'
}

identical=yes
for run in $(seq "$runs"); do
  out="$work/run$run"
  s=$(seconds "$omokage" render "$work/sweep.yaml" --quiet --jobs "$jobs" -o "$out/%03d.mp4")
  l=$(seconds "$omokage" render "$work/long.yaml" --quiet -o "$work/long.mp4" \
        --data "$work/long.jsonl")
  if [ "$run" -gt 1 ]; then
    diff -rq "$work/run1" "$out" > /dev/null || identical=no
    rm -rf "$out"
  fi
  awk -v run="$run" -v s="$s" -v l="$l" -v f="$frames" 'BEGIN {
    printf "run %d: sweep %.1f s (%.1f fps), long %.1f s (%.1f fps), ratio %.3f\n",
           run, s, f / s, l, f / l, l / s }' | tee -a "$work/rounds.txt"
done
awk '{ print $NF }' "$work/rounds.txt" | sort -n |
  awk '{ r[NR] = $1 } END { m = NR % 2 ? r[(NR + 1) / 2] : (r[NR / 2] + r[NR / 2 + 1]) / 2
        printf "sweep throughput / long render throughput: median %.3f (%.3f..%.3f) over %d runs\n",
               m, r[1], r[NR], NR }'
echo "sweep reruns byte-identical: $identical (videos, data files, manifest)"
