// tvr_board_icebreaker: iCEBreaker (iCE40 UP5K) top. The 12 MHz oscillator feeds an
//   SB_PLL40_PAD (18 MHz core clock); the user button and PLL lock release the reset through
//   tvr_reset_sync; tvr_board_core (UART bridge, on-chip volume, unchanged tvr_top) runs on it.
//   The core is built without shading, slices, space leaping, the bilinear warp, compositing
//   and the event counters (HasShade / HasSlice / HasLeap / HasBilinear / HasComposite /
//   HasEventCounters = 0) to fit the UP5K's logic: first hit, average (X-ray), MIP and MinIP
//   with the nearest warp remain, and CNT_CYCLES / CNT_PIXELS; a frame that needs a left-out
//   part fails with error 8. The volume
//   (32^3 voxels, the largest the build's dims allow) is in one SPRAM (single-port: a volume
//   write holds the core's reads; the two never overlap in use).
//   UART on the FTDI's second channel at Baud; LEDs: red = frame done (irq), green = UART.
//   Pins: constraints/icebreaker.pcf. Twin: none (board plumbing).
module tvr_board_icebreaker #(
  parameter int unsigned Lanes    = 1,
  parameter int unsigned MaxBpW   = 32,
  parameter int unsigned MaxBpH   = 32,
  parameter int unsigned VolDepth = 32768,  // 32^3 voxels in one SB_SPRAM256KA (16 K x 16)
  parameter int unsigned MaxDimLog2 = 5,       // volume dims: 32^3 at most
  parameter bit          HasShade = 1'b0,
  parameter bit          HasSlice = 1'b0,
  parameter bit          HasLeap  = 1'b0,
  parameter bit          HasBilinear = 1'b0,
  parameter bit          HasEventCounters = 1'b0,
  parameter bit          HasComposite = 1'b0,
  parameter int unsigned Baud     = 1_000_000
) (
  input  logic CLK,      // 12 MHz
  input  logic BTN_N,    // user button, low when pressed: reset
  input  logic RX,       // from the FTDI
  output logic TX,       // to the FTDI
  output logic LEDR_N,
  output logic LEDG_N
);
  localparam int unsigned ClkHz = 18_000_000;

  logic clk, pll_locked, rst_n;

  // 12 MHz * (DIVF + 1) / (2^DIVQ * (DIVR + 1)) = 12 * 48 / 32 = 18 MHz (icepll -i 12 -o 18),
  // an exact multiple of the baud rate.
  SB_PLL40_PAD #(
    .FEEDBACK_PATH("SIMPLE"),
    .DIVR(4'b0000),
    .DIVF(7'b0101111),
    .DIVQ(3'b101),
    .FILTER_RANGE(3'b001)
  ) u_pll (
    .PACKAGEPIN(CLK),
    .PLLOUTCORE(),
    .PLLOUTGLOBAL(clk),
    .RESETB(1'b1),
    .BYPASS(1'b0),
    .LOCK(pll_locked)
  );

  tvr_reset_sync u_reset_sync (.clk_i(clk), .rst_ni(BTN_N && pll_locked), .rst_no(rst_n));

  logic irq, rx_busy, tx_busy;
  tvr_board_core #(
    .Lanes(Lanes), .MemAddrW(16), .MaxBpW(MaxBpW), .MaxBpH(MaxBpH), .MaxOutstanding(4),
    .MaxDimLog2(MaxDimLog2), .HasShade(HasShade), .HasSlice(HasSlice), .HasLeap(HasLeap),
    .HasBilinear(HasBilinear), .HasEventCounters(HasEventCounters), .HasComposite(HasComposite),
    .VolDepth(VolDepth), .VolLatency(1), .VolSinglePort(1'b1),
    .ClksPerBit(ClkHz / Baud)
  ) u_system (
    .clk_i(clk), .rst_ni(rst_n), .uart_rx_i(RX), .uart_tx_o(TX),
    .irq_o(irq), .rx_busy_o(rx_busy), .tx_busy_o(tx_busy)
  );

  assign LEDR_N = !irq;
  assign LEDG_N = !(rx_busy || tx_busy);
endmodule
