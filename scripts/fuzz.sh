#!/usr/bin/env bash
# make fuzz: builds the libFuzzer targets of fuzz/ (clang 14, ASan + UBSan) into BUILD, seeds
# each from valid files (fuzz/make_seeds.py), runs each for SECONDS (nice -n 10) and prints one
# table row per target: executions, rate, coverage (edges), features, corpus size, findings.
# The corpora persist in BUILD/corpus/<target> between runs; findings (crash-*, leak-*,
# timeout-*, oom-* inputs) go to BUILD/findings/<target>/ and make the script exit 1.
#   scripts/fuzz.sh [--seconds N] [--build DIR] [TARGET ...]      (default 120 s, build-fuzz)
# Replay a finding: BUILD/fuzz_<target> BUILD/findings/<target>/crash-...
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=120
build=$root/build-fuzz
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    -*) echo "fuzz: unknown option '$1'" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=(raw nrrd nhdr mha mhd den tf cli)

echo "fuzz: building the targets in $build (clang++-14, -fsanitize=fuzzer,address,undefined)"
mkdir -p "$build"
cmake -S "$root/fuzz" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$(nproc)" --target $(printf 'fuzz_%s ' "${targets[@]}") > "$build/build.log" 2>&1 ||
  { tail -40 "$build/build.log"; exit 1; }
rm -rf "$build/seeds"
python3 "$root/fuzz/make_seeds.py" "$build/seeds"

status=0
rows=()
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t findings=$build/findings/$t log=$build/fuzz_$t.log
  mkdir -p "$corpus" "$findings"
  echo "fuzz: fuzz_$t for $seconds s (log $log)"
  # The process's own folder is its scratch space (fuzz/fuzz_common.h); -fork would lose the stats.
  set +e
  ( cd "$build" && nice -n 10 "./fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
      -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" "$build/seeds/$t" ) > "$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | grep -o '[0-9]*' || echo 0)
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | grep -o '[0-9]*' || echo 0)
  corp=$(find "$corpus" -type f | wc -l)
  found=$(find "$findings" -type f | wc -l)
  if [ "$rc" != 0 ] || [ "$found" != 0 ]; then
    status=1
    echo "fuzz: fuzz_$t FOUND a problem (exit $rc): $(ls "$findings" | head -3 | tr '\n' ' ')"
    grep -E 'ERROR|runtime error|SUMMARY' "$log" | head -5 || true
  fi
  rows+=("$(printf '%-10s %8s %12s %9s %7s %8s %7s %8s' "fuzz_$t" "$seconds" "$execs" "$rate" "$cov" "$ft" "$corp" "$found")")
done
echo
printf '%-10s %8s %12s %9s %7s %8s %7s %8s\n' target seconds executions exec/s edges features corpus findings
printf '%s\n' "${rows[@]}"
[ "$status" = 0 ] && echo "fuzz: no findings" || echo "fuzz: FINDINGS in $build/findings/"
exit $status
