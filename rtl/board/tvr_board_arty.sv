// tvr_board_arty: Arty A7-100T (XC7A100T) top. The 100 MHz oscillator feeds an MMCME2_BASE
//   (50 MHz core clock through a BUFG); the red reset button (active low) and MMCM lock release
//   the reset through tvr_reset_sync; tvr_board_core (UART bridge, on-chip volume, unchanged
//   tvr_top) runs on it. UART over the FTDI at Baud. LEDs: LD4 frame done (irq), LD5 UART rx,
//   LD6 UART tx, LD7 reset released. Pins: constraints/arty-a7.xdc. Twin: none.
module tvr_board_arty #(
  parameter int unsigned Lanes    = 4,
  parameter int unsigned MaxBpW   = 128,
  parameter int unsigned MaxBpH   = 128,
  parameter int unsigned VolDepth = 16384,   // P * VolDepth voxels: 64^3 at P = 4
  parameter int unsigned MaxDimLog2 = 8,       // volume dims: up to 256 per axis, as tvr_top
  parameter int unsigned Baud     = 1_000_000
) (
  input  logic       CLK100MHZ,
  input  logic       ck_rst,        // red button, low when pressed: reset
  input  logic       uart_txd_in,   // from the FTDI
  output logic       uart_rxd_out,  // to the FTDI
  output logic [3:0] led
);
  localparam int unsigned ClkHz = 50_000_000;

  logic clk_mmcm, clk_fb, clk, mmcm_locked, rst_n;

  // VCO = 100 MHz * 10 = 1000 MHz; CLKOUT0 = 1000 / 20 = 50 MHz.
  MMCME2_BASE #(
    .CLKIN1_PERIOD(10.0),
    .CLKFBOUT_MULT_F(10.0),
    .DIVCLK_DIVIDE(1),
    .CLKOUT0_DIVIDE_F(20.0)
  ) u_mmcm (
    .CLKIN1(CLK100MHZ), .CLKFBIN(clk_fb), .CLKFBOUT(clk_fb), .CLKFBOUTB(),
    .CLKOUT0(clk_mmcm), .CLKOUT0B(), .CLKOUT1(), .CLKOUT1B(), .CLKOUT2(), .CLKOUT2B(),
    .CLKOUT3(), .CLKOUT3B(), .CLKOUT4(), .CLKOUT5(), .CLKOUT6(),
    .LOCKED(mmcm_locked), .PWRDWN(1'b0), .RST(1'b0)
  );
  BUFG u_bufg (.I(clk_mmcm), .O(clk));

  tvr_reset_sync u_reset_sync (.clk_i(clk), .rst_ni(ck_rst && mmcm_locked), .rst_no(rst_n));

  logic irq, rx_busy, tx_busy;
  tvr_board_core #(
    .Lanes(Lanes), .MemAddrW(16), .MaxBpW(MaxBpW), .MaxBpH(MaxBpH), .MaxOutstanding(4),
    .MaxDimLog2(MaxDimLog2), .VolDepth(VolDepth), .VolLatency(2), .ClksPerBit(ClkHz / Baud)
  ) u_system (
    .clk_i(clk), .rst_ni(rst_n), .uart_rx_i(uart_txd_in), .uart_tx_o(uart_rxd_out),
    .irq_o(irq), .rx_busy_o(rx_busy), .tx_busy_o(tx_busy)
  );

  assign led = {rst_n, tx_busy, rx_busy, irq};
endmodule
