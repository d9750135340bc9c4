# synth_common.sh: shared pieces of the synthesis flows (sourced by scripts/synth_*.sh).
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SYN_OUT="${SYN_OUT:-$ROOT/build/synth}"
REPORT="$ROOT/scripts/synth_report.py"
# The core's file list; another list may be given (SYN_RTL_F) to try a flow on a stand-in.
SYN_RTL_F="${SYN_RTL_F:-$ROOT/rtl/rtl.f}"

# The RTL of the core (rtl/rtl.f) and of the board (rtl/board/board.f), absolute paths,
# in compile order; .f entries are relative to their file, // starts a comment, lines starting
# with - are Verilator options (skipped).
synth_sources() {
  local f d
  for f in "$SYN_RTL_F" "$ROOT/rtl/board/board.f"; do
    d="$(dirname "$f")"
    sed -e 's|//.*||' -e 's/[[:space:]]*$//' "$f" | grep -v -e '^$' -e '^-' | sed "s|^|$d/|"
  done
}

# A path relative to the working directory, for the yowasp tools: they run under WASI, where
# /tmp is their own, so absolute paths inside the system's temporary folder do not reach the
# files; relative ones do, wherever the tree is.
wasi_rel() { realpath -m --relative-to="$PWD" "$1"; }

# Fails with a message when the core is not complete yet.
synth_check_core() {
  local f missing=0
  for f in $(synth_sources); do
    if [ ! -f "$f" ]; then echo "synth: missing $f" >&2; missing=1; fi
  done
  return $missing
}

# kv FILE KEY VALUE: set KEY in a result.txt.
kv() { echo "$2=$3" >> "$1"; }
