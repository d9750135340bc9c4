#!/usr/bin/env bash
# wave.sh: a waveform of one small frame (`make wave`): runs tvr-sim with --trace on a small
# phantom (firsthit with Phong, 32x32, P = 4), writes OUT/tvr.fst and the GTKWave save file
# OUT/tvr.gtkw with the signals of each stage grouped, and prints the gtkwave command.
#   scripts/wave.sh [BUILD [OUT]]     (defaults: build, out)
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-build}"
out="${2:-out}"
sim="$build/tb/tvr-sim"
if [ ! -x "$sim" ]; then
  echo "wave: $sim is missing: build first (make build BUILD=$build)" >&2
  exit 1
fi
mkdir -p "$out"
fst="$out/tvr.fst"
gtkw="$out/tvr.gtkw"

echo "wave: tracing one frame into $fst"
"$sim" render --phantom shepp-logan:16 --viewport 32x32 --lanes 4 --mode firsthit --threshold 60 \
  --shading phong --azimuth 30 --elevation 20 --trace "$fst" --out "$out/wave.png"

P=4; A=24  # the build's Lanes and MemAddrW (tb/CMakeLists.txt)
t=top.tvr_top
group() {  # name, then signals
  local name="$1"; shift
  printf '@800200\n-%s\n' "$name"
  for s in "$@"; do
    case "$s" in
      *\]) printf '@22\n%s\n' "$t.$s" ;;   # vectors in hex
      *) printf '@28\n%s\n' "$t.$s" ;;
    esac
  done
  printf '@1000200\n-%s\n' "$name"
}
{
  echo "[*] tvr: one frame of tvr-sim (scripts/wave.sh)"
  echo "[dumpfile] \"$(cd "$out" && pwd)/tvr.fst\""
  echo "[savefile] \"$(cd "$out" && pwd)/tvr.gtkw\""
  echo "[timestart] 0"
  group "Clock and reset" clk_i rst_ni irq_o
  group "AXI4-Lite" s_axil_awvalid s_axil_awready "s_axil_awaddr[11:0]" s_axil_wvalid "s_axil_wdata[31:0]" \
    s_axil_bvalid "s_axil_bresp[1:0]" s_axil_arvalid "s_axil_araddr[11:0]" s_axil_rvalid "s_axil_rdata[31:0]"
  group "Sequencer" "state_q[2:0]" csr_start csr_scan "cfg_err[7:0]" bricks_valid busy frame frame_end \
    rc_scan_q scan_done render_start_q slice_start_q rc_done warp_done slice_done
  group "Memory banks" "mem_req_valid_o[$((P-1)):0]" "mem_req_ready_i[$((P-1)):0]" \
    "mem_req_addr_o[$((P*A-1)):0]" "mem_rsp_valid_i[$((P-1)):0]" "mem_rsp_data_i[$((P*8-1)):0]"
  group "Ray caster" bp_valid bp_ready "evt_samples[3:0]" evt_leap "evt_leap_steps[8:0]" evt_bundle \
    evt_early_term evt_stall_req evt_stall_rsp
  group "Shading" sh_valid sh_ready
  group "Warp" wp_valid wp_ready wp_sof wp_eol "wp_data[47:0]"
  group "Slice" sl_valid sl_ready sl_sof sl_eol
  group "Pixel stream" px_tvalid_o px_tready_i px_tuser_o px_tlast_o "px_tdata_o[47:0]"
} > "$gtkw"

echo "wave: wrote $fst ($(du -h "$fst" | cut -f1)) and $gtkw"
echo "wave: view it with:  gtkwave $gtkw"
