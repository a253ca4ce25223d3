#!/usr/bin/env bash
# Fuzzes every reader of user files: builds the libFuzzer harnesses of tests/fuzz with
# clang (AddressSanitizer + UndefinedBehaviorSanitizer) into build-fuzz/, then runs each
# for SECONDS (default 60), or for N executions with --runs N, on a scratch copy of its
# seed corpus, as many at a time as there are cores. Prints each harness's executions;
# exits 1 when one found an input that crashes, hangs or throws anything but an
# InputError (kept in build-fuzz/findings/).
#   tools/fuzz.sh [SECONDS | --runs N] [HARNESS...]
#   harnesses: timeline actor pts mesh timing wav audio
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=60
runs=
if [ "${1:-}" = "--runs" ]; then
  runs=${2:-}
  if ! [[ "$runs" =~ ^[1-9][0-9]*$ ]]; then
    echo "fuzz.sh: --runs wants a positive whole number, not '$runs'" >&2
    exit 2
  fi
  shift 2
elif [ $# -gt 0 ]; then
  seconds=$1
  if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
    echo "fuzz.sh: SECONDS must be a positive whole number, not '$seconds'" >&2
    exit 2
  fi
  shift
fi
# Either a time or a number of executions bounds each run.
limit=(-max_total_time="$seconds")
[ -n "$runs" ] && limit=(-runs="$runs")
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(timeline actor pts mesh timing wav audio)
for h in "${harnesses[@]}"; do
  if [ ! -d "tests/fuzz/corpus/$h" ]; then
    echo "fuzz.sh: no harness '$h'; choose from: timeline actor pts mesh timing wav audio" >&2
    exit 2
  fi
done

bash tools/install-deps.sh
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DOMOKAGE_FUZZ=ON >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${harnesses[@]/#/fuzz_}" >&2

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
findings=build-fuzz/findings
mkdir -p "$findings"

fuzz_one() {
  local h=$1 corpus="$scratch/$1" log="$scratch/$1.log"
  mkdir -p "$corpus" "$scratch/tmp-$h"
  # New inputs go to the scratch corpus (the first folder); the seeds are only read.
  if TMPDIR="$scratch/tmp-$h" \
    ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS=suppressions="$PWD/tests/fuzz/lsan.supp" \
    "build-fuzz/tests/fuzz/fuzz_$h" "$corpus" "tests/fuzz/corpus/$h" \
    "${limit[@]}" -timeout=20 -rss_limit_mb=3072 -max_len=16384 \
    -artifact_prefix="$findings/$h-" -print_final_stats=1 >"$log" 2>&1; then
    local done_runs took
    done_runs=$(awk '/stat::number_of_executed_units/ {print $2}' "$log")
    took=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$log" | awk '{print $5}')
    echo "fuzz $h: ${done_runs:-?} executions in ${took:-?} s, no finding"
  else
    echo "fuzz $h: FINDING (input kept in $findings/); the end of its log:"
    grep -v "^omokage: warning" "$log" | tail -40
    return 1
  fi
}

status=0
pids=()
names=()
for h in "${harnesses[@]}"; do
  fuzz_one "$h" &
  pids+=($!)
  names+=("$h")
  if [ ${#pids[@]} -ge "$(nproc)" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
exit $status
