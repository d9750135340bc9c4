#!/usr/bin/env bash
# fusesoc_check.sh: tvr.core under FuseSoC 2.4 / edalize 0.6 in a clean virtual environment
# (python -m venv, installed offline from the wheels scripts/setup-deps.sh keeps in
# ~/.cache/tvr/wheels). Checks:
#   1. the core's filesets name the files of rtl/rtl.f, rtl/board/board.f, tb/ and ref/src/;
#   2. `fusesoc run --target lint ::tvr` passes (verilator --lint-only -Wall tvr_top);
#   3. the same target fails on a copy of the core with an unused signal in tvr_top;
#   4. `fusesoc run --setup` of ulx3s, icebreaker and arty writes each flow's project with
#      the board's top and constraint file.
#   tests/fusesoc/fusesoc_check.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
mkdir -p "$2"; work=$(cd "$2" && pwd)
wheels="${TVR_WHEELS:-$HOME/.cache/tvr/wheels}"
ls "$wheels"/fusesoc-2.4-*.whl "$wheels"/edalize-0.6.0-*.whl > /dev/null 2>&1 ||
  { echo "fusesoc_check: no FuseSoC wheels in $wheels (scripts/setup-deps.sh downloads them)"; exit 1; }

rm -rf "$work"
mkdir -p "$work"
touch "$work/FUSESOC_IGNORE"   # `fusesoc --cores-root .` in the tree does not look in here
# The broken copy of the core lives outside the tree, so no core library search finds it.
mutant=$(mktemp -d)
trap 'rm -rf "$mutant"' EXIT
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"$py" -m venv "$work/venv"
"$work/venv/bin/pip" install -q --no-index --find-links "$wheels" fusesoc==2.4 edalize==0.6.0
fusesoc="$work/venv/bin/fusesoc"
echo "fusesoc_check: $("$fusesoc" --version | head -1) in a new venv ($work/venv)"

# 1. File lists.
"$work/venv/bin/python" - "$src" <<'PY'
import os, re, sys, yaml
src = sys.argv[1]
core = yaml.safe_load(open(os.path.join(src, "tvr.core")).read().split("\n", 1)[1])
def names(fs):
    out = []
    for f in core["filesets"][fs]["files"]:
        out.append(next(iter(f)) if isinstance(f, dict) else f)
    return out
def flist(path):
    d = os.path.dirname(path)
    out = []
    for line in open(os.path.join(src, path)):
        line = line.split("//")[0].strip()
        if line and not line.startswith("-"):
            out.append(os.path.join(d, line))
    return out
bad = []
rtl = [n for n in names("rtl") if n.endswith((".sv", ".svh"))]
if rtl != flist("rtl/rtl.f"): bad.append("fileset rtl differs from rtl/rtl.f (order counts)")
if names("board") != flist("rtl/board/board.f"): bad.append("fileset board differs from rtl/board/board.f")
cpp = {n for n in names("testbench") if n.endswith(".cpp")}
want = {os.path.relpath(os.path.join(r, f), src) for r, _, fs in os.walk(os.path.join(src, "ref/src")) for f in fs if f.endswith(".cpp")}
# tvr-sim: tb/tvr_sim.cpp and the tvr_sim library of tb/CMakeLists.txt without the P = 1 and P = 8 builds.
lib = re.search(r"add_library\(tvr_sim STATIC ([^)]*)\)", open(os.path.join(src, "tb/CMakeLists.txt")).read())
want |= {"tb/tvr_sim.cpp"} | {"tb/" + f for f in lib.group(1).split() if f not in ("sim_p1.cpp", "sim_p8.cpp")}
hdr = {n for n in names("testbench") if n.endswith(".h")}
want_h = {os.path.relpath(os.path.join(r, f), src) for d in ("tb", "ref/include", "ref/src")
          for r, _, fs in os.walk(os.path.join(src, d)) for f in fs if f.endswith(".h")}
if hdr != want_h: bad.append("fileset testbench headers: missing %s, extra %s" % (sorted(want_h - hdr), sorted(hdr - want_h)))
if cpp != want: bad.append("fileset testbench: missing %s, extra %s" % (sorted(want - cpp), sorted(cpp - want)))
for fs in core["filesets"].values():
    for f in fs["files"]:
        n = next(iter(f)) if isinstance(f, dict) else f
        if not os.path.isfile(os.path.join(src, n)): bad.append("no file " + n)
for b in bad: print("fusesoc_check: FAIL: tvr.core: " + b)
sys.exit(1 if bad else 0)
PY
echo "fusesoc_check: PASS: tvr.core names the files of rtl.f, board.f, tb/ and ref/src/"

# 2. The lint target.
if ! (cd "$work" && "$fusesoc" --cores-root "$src" run --build-root "$work/build" --target lint ::tvr > lint.log 2>&1); then
  echo "fusesoc_check: FAIL: fusesoc run --target lint ::tvr"; tail -20 "$work/lint.log"; exit 1
fi
grep -q -- '--lint-only' "$work/build/tvr_0.1.0/lint-verilator/Makefile" || { echo "fusesoc_check: FAIL: not a lint run"; exit 1; }
echo "fusesoc_check: PASS: fusesoc run --target lint ::tvr (verilator --lint-only -Wall tvr_top)"

# 3. It can fail: an unused signal in a copy of the core.
cp -r "$src/rtl" "$src/constraints" "$src/tvr.core" "$mutant/"
mkdir -p "$mutant/tb" "$mutant/ref"
cp -r "$src/tb/." "$mutant/tb/"; cp -r "$src/ref/src" "$src/ref/include" "$mutant/ref/"
sed -i 's/^endmodule/  logic fusesoc_check_q;\n  assign fusesoc_check_q = rst_ni;\nendmodule/' "$mutant/rtl/tvr_top.sv"
if (cd "$work" && "$fusesoc" --cores-root "$mutant" run --build-root "$work/build-mutant" --target lint ::tvr > mutant.log 2>&1); then
  echo "fusesoc_check: FAIL: the lint target passed a tvr_top with an unused signal"; exit 1
fi
grep -q 'UNUSED' "$work/mutant.log" || { echo "fusesoc_check: FAIL: no UNUSED warning for the mutant"; tail "$work/mutant.log"; exit 1; }
echo "fusesoc_check: PASS: the lint target fails on an unused signal (%Warning-UNUSED)"

# 4. Board targets: the flows' projects.
check_setup() {  # target tool top constraint
  local dir="$work/build/tvr_0.1.0/$1-$2"
  if ! (cd "$work" && "$fusesoc" --cores-root "$src" run --setup --build-root "$work/build" --target "$1" ::tvr > "setup-$1.log" 2>&1); then
    echo "fusesoc_check: FAIL: fusesoc run --setup --target $1"; tail "$work/setup-$1.log"; exit 1
  fi
  grep -rqs "$3" "$dir" --include='*.yml' || { echo "fusesoc_check: FAIL: $1: top $3 not in the project"; exit 1; }
  grep -rqs "$4" "$dir" --include='*.yml' || { echo "fusesoc_check: FAIL: $1: $4 not in the project"; exit 1; }
  [ -f "$dir/src/tvr_0.1.0/$4" ] || { echo "fusesoc_check: FAIL: $1: $4 not exported"; exit 1; }
  echo "fusesoc_check: PASS: fusesoc run --setup --target $1 ($2: $3, $4)"
}
check_setup ulx3s trellis tvr_board_ulx3s constraints/ulx3s.lpf
check_setup icebreaker icestorm tvr_board_icebreaker constraints/icebreaker.pcf
check_setup arty vivado tvr_board_arty constraints/arty-a7.xdc
echo "fusesoc_check: all passed"
