// tvr_board_ulx3s: ULX3S (ECP5 LFE5U-85F) top. The 25 MHz oscillator feeds an EHXPLLL
//   (20 MHz core clock, below the measured fmax of the P = 4 build); the power button (active low) and PLL lock release the reset through
//   tvr_reset_sync; tvr_board_core (UART bridge, on-chip volume, unchanged tvr_top) runs on it.
//   UART over the FTDI (US1 port) at Baud. LEDs: 0 frame done (irq), 1 UART rx, 2 UART tx,
//   7 reset released. Pins: constraints/ulx3s.lpf. Twin: none (board plumbing).
module tvr_board_ulx3s #(
  parameter int unsigned Lanes    = 4,
  parameter int unsigned MaxBpW   = 128,
  parameter int unsigned MaxBpH   = 128,
  parameter int unsigned VolDepth = 16384,   // P * VolDepth voxels: 64^3 at P = 4
  parameter int unsigned MaxDimLog2 = 8,       // volume dims: up to 256 per axis, as tvr_top
  parameter bit          HasShade = 1'b1,      // tvr_top's shading (0: a build without it)
  parameter int unsigned Baud     = 1_000_000
) (
  input  logic       clk_25mhz,
  input  logic [6:0] btn,        // btn[0] is the power button, low when pressed: reset
  input  logic       ftdi_txd,   // from the FTDI
  output logic       ftdi_rxd,   // to the FTDI
  output logic [7:0] led,
  output logic       wifi_gpio0  // held high so the ESP32 does not reset the board
);
  localparam int unsigned ClkHz = 20_000_000;

  logic clk, pll_locked, rst_n;

  // 25 MHz / CLKI_DIV * CLKFB_DIV = 20 MHz; PFD 5 MHz; VCO = 20 MHz * CLKOP_DIV = 600 MHz.
  (* ICP_CURRENT="12" *) (* LPF_RESISTOR="8" *) (* MFG_ENABLE_FILTEROPAMP="1" *)
  (* MFG_GMCREF_SEL="2" *)
  EHXPLLL #(
    .PLLRST_ENA("DISABLED"), .INTFB_WAKE("DISABLED"), .STDBY_ENABLE("DISABLED"),
    .DPHASE_SOURCE("DISABLED"), .OUTDIVIDER_MUXA("DIVA"), .OUTDIVIDER_MUXB("DIVB"),
    .OUTDIVIDER_MUXC("DIVC"), .OUTDIVIDER_MUXD("DIVD"),
    .CLKI_DIV(5), .CLKOP_ENABLE("ENABLED"), .CLKOP_DIV(30), .CLKOP_CPHASE(14),
    .CLKOP_FPHASE(0), .FEEDBK_PATH("CLKOP"), .CLKFB_DIV(4)
  ) u_pll (
    .RST(1'b0), .STDBY(1'b0), .CLKI(clk_25mhz), .CLKOP(clk), .CLKFB(clk), .CLKINTFB(),
    .PHASESEL0(1'b0), .PHASESEL1(1'b0), .PHASEDIR(1'b1), .PHASESTEP(1'b1),
    .PHASELOADREG(1'b1), .PLLWAKESYNC(1'b0), .ENCLKOP(1'b0), .LOCK(pll_locked)
  );

  tvr_reset_sync u_reset_sync (.clk_i(clk), .rst_ni(btn[0] && pll_locked), .rst_no(rst_n));

  logic irq, rx_busy, tx_busy;
  tvr_board_core #(
    .Lanes(Lanes), .MemAddrW(16), .MaxBpW(MaxBpW), .MaxBpH(MaxBpH), .MaxOutstanding(4),
    .MaxDimLog2(MaxDimLog2), .HasShade(HasShade), .VolDepth(VolDepth), .VolLatency(2), .ClksPerBit(ClkHz / Baud)
  ) u_system (
    .clk_i(clk), .rst_ni(rst_n), .uart_rx_i(ftdi_txd), .uart_tx_o(ftdi_rxd),
    .irq_o(irq), .rx_busy_o(rx_busy), .tx_busy_o(tx_busy)
  );

  assign led = {rst_n, 4'd0, tx_busy, rx_busy, irq};
  assign wifi_gpio0 = 1'b1;

  logic unused_btn;
  assign unused_btn = ^btn[6:1];
endmodule
