# arty.tcl: non-project Vivado flow for the Arty A7-100T (XC7A100TCSG324-1): synthesis, place,
# route, timing and utilisation reports, bitstream. NOT RUN in this repository's CI or by its
# authors' machines (no Vivado there); the open flow is scripts/synth_xilinx.sh (estimate only).
#   vivado -mode batch -source scripts/vivado/arty.tcl -tclargs [LANES [MAXBP [OUTDIR]]]
# Run from the repository root. Output: OUTDIR (default build/vivado-arty): tvr_board_arty.bit,
# timing.rpt, utilization.rpt.
set lanes  [expr {[llength $argv] > 0 ? [lindex $argv 0] : 4}]
set maxbp  [expr {[llength $argv] > 1 ? [lindex $argv 1] : 128}]
set outdir [expr {[llength $argv] > 2 ? [lindex $argv 2] : "build/vivado-arty"}]
file mkdir $outdir

# Sources in compile order: rtl/rtl.f, rtl/board/board.f, then the board top.
proc read_flist {f} {
  set dir [file dirname $f]
  set fh [open $f r]
  foreach line [split [read $fh] "\n"] {
    regsub {//.*} $line {} line
    set line [string trim $line]
    if {$line ne ""} { read_verilog -sv [file join $dir $line] }
  }
  close $fh
}
read_flist rtl/rtl.f
read_flist rtl/board/board.f
read_verilog -sv rtl/board/tvr_board_arty.sv
read_xdc constraints/arty-a7.xdc

synth_design -top tvr_board_arty -part xc7a100tcsg324-1 \
  -generic Lanes=$lanes -generic MaxBpW=$maxbp -generic MaxBpH=$maxbp
opt_design
place_design
phys_opt_design
route_design
report_timing_summary -file $outdir/timing.rpt
report_utilization -file $outdir/utilization.rpt
write_bitstream -force $outdir/tvr_board_arty.bit
puts "arty.tcl: bitstream $outdir/tvr_board_arty.bit, reports in $outdir"
