#!/usr/bin/env bash
# make coverage: every RTL test (ctest labels rtl, image, slow; not lint, not the gate-level
# netlists) on models verilated with --coverage-line --coverage-toggle, in a build of its own
# (BUILD, default build-cov, -DTVR_COVERAGE=ON). Each test process writes its counts to
# BUILD/coverage/cov-<pid>.dat (tb/coverage.h); verilator_coverage merges them into
# merged.dat, writes merged.info and genhtml an HTML report; scripts/coverage_report.py prints
# line and toggle coverage per rtl/ file and the total line, from the data file itself
# (Verilator 5.006's --write-info takes a line's minimum over its points).
#   scripts/coverage.sh [--build DIR] [--fast]     (--fast: without the [slow] tests)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-cov
fast=0
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --fast) fast=1; shift ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "coverage: unknown option '$1'" >&2; exit 2 ;;
  esac
done
jobs=$(nproc)
echo "coverage: building the RTL tests with --coverage-line --coverage-toggle in $build"
mkdir -p "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DTVR_COVERAGE=ON > "$build/configure.log" 2>&1 ||
  { tail -30 "$build/configure.log"; exit 1; }
targets=(tvr_top_tests tvr_image_tests tvr-soak)
for t in tvr_raycast_tests tvr_backend_tests tvr_board_tests tvr_icebreaker_tests tvr_lite_tests; do
  grep -q "^$t:" <(cmake --build "$build" --target help | sed 's/^\.\.\. //;s/ .*//;s/$/:/') && targets+=("$t")
done
cmake --build "$build" -j "$jobs" --target "${targets[@]}" > "$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }

cov=$build/coverage
rm -rf "$cov" && mkdir -p "$cov"
select=(-L 'rtl|image|slow' -LE 'lint|gate')
[ "$fast" = 1 ] && select=(-L 'rtl|image' -LE 'lint|gate|slow')
echo "coverage: running the RTL tests (ctest ${select[*]})"
set +e
( cd "$build" && TVR_COVERAGE_DIR=$cov ctest "${select[@]}" -j "$jobs" --output-on-failure ) > "$cov/ctest.log" 2>&1
rc=$?
set -e
tail -3 "$cov/ctest.log"
[ "$rc" = 0 ] || echo "coverage: some tests failed (see $cov/ctest.log); the figures count what ran"
verilator_coverage --write "$cov/merged.dat" "$cov"/cov-*.dat > /dev/null
verilator_coverage --write-info "$cov/merged.info" "$cov/merged.dat" > /dev/null
genhtml -q -o "$cov/html" "$cov/merged.info" > "$cov/genhtml.log" 2>&1 || echo "coverage: genhtml failed ($cov/genhtml.log)"
python3 "$root/scripts/coverage_report.py" "$cov/merged.dat" --root "$root" | tee "$cov/summary.txt"
echo "coverage: data $cov/merged.dat, lcov $cov/merged.info, HTML $cov/html/index.html"
exit $rc
