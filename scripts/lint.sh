#!/usr/bin/env bash
# lint.sh: static checks of the tvr core (`make lint`), from rtl/rtl.f and rtl/tvr.vlt.
#   1. verilator --lint-only -Wall: every module of rtl.f as its own top, and tvr_top with
#      Lanes = 1, 4, 8 (zero warnings; waivers only in rtl/tvr.vlt).
#   2. Yosys 0.23: read_verilog -sv of rtl.f and a generic `synth -top tvr_top` with small
#      parameters: no errors, no latches.
# Prints one line per check and a summary; exit 1 if any check failed.
#   scripts/lint.sh [--verilator | --yosys] [--log-dir DIR]
set -uo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
want_verilator=1
want_yosys=1
log_dir="${TMPDIR:-/tmp}/tvr-lint"
while [ $# -gt 0 ]; do
  case "$1" in
    --verilator) want_yosys=0 ;;
    --yosys) want_verilator=0 ;;
    --log-dir) log_dir="$2"; shift ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "lint.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done
mkdir -p "$log_dir"

# The ordered file list (comments and blank lines dropped), as absolute paths.
files=()
missing=()
while IFS= read -r line; do
  line="${line%%//*}"
  line="$(echo "$line" | tr -d '[:space:]')"
  [ -z "$line" ] && continue
  files+=("$root/rtl/$line")
  [ -f "$root/rtl/$line" ] || missing+=("$line")
done < "$root/rtl/rtl.f"

pass=0
fail=0
results=()
report() {  # name status detail
  if [ "$2" = PASS ]; then pass=$((pass + 1)); else fail=$((fail + 1)); fi
  results+=("$(printf '%-34s %s  %s' "$1" "$2" "$3")")
  printf '%-34s %s  %s\n' "$1" "$2" "$3"
}

if [ "${#missing[@]}" -gt 0 ]; then
  report "rtl.f" FAIL "missing files: ${missing[*]}"
  echo "lint: $fail failed (rtl.f is incomplete)"
  exit 1
fi

if [ "$want_verilator" = 1 ]; then
  vlint() {  # name top [params...]
    local name="$1" top="$2"; shift 2
    local log="$log_dir/verilator-$name.log"
    if verilator --lint-only -Wall "$@" "$root/rtl/tvr.vlt" "${files[@]}" --top-module "$top" > "$log" 2>&1; then
      report "verilator $name" PASS ""
    else
      report "verilator $name" FAIL "$(grep -c '%Warning\|%Error' "$log") messages, first: $(grep -m1 '%Warning\|%Error' "$log") (log $log)"
    fi
  }
  for f in "${files[@]}"; do
    base="$(basename "$f" .sv)"
    [ "$base" = tvr_pkg ] && continue
    mod="$(grep -m1 -oE '^module[[:space:]]+[A-Za-z_0-9]+' "$f" | awk '{print $2}')"
    [ -z "$mod" ] && { report "verilator $base" FAIL "no module in $f"; continue; }
    vlint "$mod" "$mod"
  done
  for p in 1 4 8; do vlint "tvr_top-P$p" tvr_top -GLanes=$p; done
fi

if [ "$want_yosys" = 1 ]; then
  log="$log_dir/yosys-tvr_top.log"
  script="read_verilog -sv ${files[*]}; hierarchy -top tvr_top -chparam Lanes 2 -chparam MaxBpW 16 -chparam MaxBpH 16 -chparam MaxOutstanding 4 -chparam MaxDimLog2 5; synth -top tvr_top; stat"
  if yosys -p "$script" > "$log" 2>&1; then
    latches="$(grep -cE '^Latch inferred|\$_DLATCH|\$dlatch' "$log")"
    cells="$(grep -A1 '=== design hierarchy ===' "$log" >/dev/null; awk '/Number of cells:/ {n=$4} END {print n}' "$log")"
    if [ "$latches" = 0 ]; then
      report "yosys synth tvr_top (P=2, 16x16, 32^3)" PASS "$cells cells, no latches"
    else
      report "yosys synth tvr_top (P=2, 16x16, 32^3)" FAIL "$latches latch lines (log $log)"
    fi
  else
    report "yosys synth tvr_top (P=2, 16x16, 32^3)" FAIL "$(grep -m1 -E 'ERROR|error' "$log") (log $log)"
  fi
fi

echo "----------------------------------------------------------------"
echo "lint: $pass passed, $fail failed (logs in $log_dir)"
[ "$fail" = 0 ]
