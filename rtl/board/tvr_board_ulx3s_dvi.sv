// tvr_board_ulx3s_dvi: ULX3S (ECP5 LFE5U-85F) top of the DVI system: the PLL, the resets, the SDRAM's clock and
//   data pads around tvr_board_sdram_system (UART bridge, unchanged core, volume in SDRAM via
//   the brick cache, double frame buffer, DVI on the GPDI connector).
//   PLL (EHXPLLL): 25 MHz -> VCO 625 MHz -> 125 MHz TMDS shift (CLKOP, feedback), 25 MHz pixel
//   (CLKOS, 640x480 at 59.5 Hz), 20.833 MHz core / SDRAM / UART (CLKOS2; the core's measured
//   fmax is 27 MHz at P = 4). The SDRAM's clock pin is the core clock inverted (an ODDRX1F
//   sending 0 then 1): the chip samples commands half a cycle after they leave, and its read
//   data (tAC <= 6 ns after its edge) is taken at the core's next edge but one (CL 2).
//   The power button (active low) and PLL lock release the resets (tvr_reset_sync per domain).
//   UART over the FTDI (US1 port) at 20.833 MHz / ClksPerBit (7: 2.98 Mbaud, the FT231X's
//   3 Mbaud within 0.8 %). LEDs: 0 frame done (irq), 1 frame shown, 2 brick fetch, 3 SDRAM
//   ready, 4 error (a lost volume byte or a viewport too big), 7 reset released.
//   Pins: constraints/ulx3s_dvi.lpf (the UART-only top is tvr_board_ulx3s.sv). Twin: tb/tvr_sim_ulx3s.cpp simulates the system inside.
module tvr_board_ulx3s_dvi #(
  parameter int unsigned Lanes      = 4,
  parameter int unsigned MaxBpW     = 256,
  parameter int unsigned MaxBpH     = 256,
  parameter int unsigned MaxDimLog2 = 8,
  parameter int unsigned FbW        = 128,     // largest viewport on screen (block RAM)
  parameter int unsigned FbH        = 128,
  parameter int unsigned ClksPerBit = 7
) (
  input  logic        clk_25mhz,
  input  logic [6:0]  btn,         // btn[0] is the power button, low when pressed: reset
  input  logic        ftdi_txd,    // from the FTDI
  output logic        ftdi_rxd,    // to the FTDI
  output logic [7:0]  led,
  output logic        wifi_gpio0,  // held high so the ESP32 does not reset the board
  output logic        sdram_clk,
  output logic        sdram_cke,
  output logic        sdram_csn,
  output logic        sdram_wen,
  output logic        sdram_rasn,
  output logic        sdram_casn,
  output logic [12:0] sdram_a,
  output logic [1:0]  sdram_ba,
  output logic [1:0]  sdram_dqm,
  inout  wire  [15:0] sdram_d,
  output logic [3:0]  gpdi_dp      // {clock, red, green, blue}; LVCMOS33D makes gpdi_dn
);
  logic clk, clk_pixel, clk_shift, pll_locked, rst_n, rst_pixel_n;

  (* ICP_CURRENT="12" *) (* LPF_RESISTOR="8" *) (* MFG_ENABLE_FILTEROPAMP="1" *)
  (* MFG_GMCREF_SEL="2" *)
  EHXPLLL #(
    .PLLRST_ENA("DISABLED"), .INTFB_WAKE("DISABLED"), .STDBY_ENABLE("DISABLED"),
    .DPHASE_SOURCE("DISABLED"), .OUTDIVIDER_MUXA("DIVA"), .OUTDIVIDER_MUXB("DIVB"),
    .OUTDIVIDER_MUXC("DIVC"), .OUTDIVIDER_MUXD("DIVD"),
    .CLKI_DIV(1), .FEEDBK_PATH("CLKOP"), .CLKFB_DIV(5),
    .CLKOP_ENABLE("ENABLED"), .CLKOP_DIV(5), .CLKOP_CPHASE(2), .CLKOP_FPHASE(0),
    .CLKOS_ENABLE("ENABLED"), .CLKOS_DIV(25), .CLKOS_CPHASE(12), .CLKOS_FPHASE(0),
    .CLKOS2_ENABLE("ENABLED"), .CLKOS2_DIV(30), .CLKOS2_CPHASE(14), .CLKOS2_FPHASE(0)
  ) u_pll (
    .RST(1'b0), .STDBY(1'b0), .CLKI(clk_25mhz), .CLKOP(clk_shift), .CLKOS(clk_pixel),
    .CLKOS2(clk), .CLKFB(clk_shift), .CLKINTFB(),
    .PHASESEL0(1'b0), .PHASESEL1(1'b0), .PHASEDIR(1'b1), .PHASESTEP(1'b1),
    .PHASELOADREG(1'b1), .PLLWAKESYNC(1'b0), .ENCLKOP(1'b0), .LOCK(pll_locked)
  );

  tvr_reset_sync u_reset_core (.clk_i(clk), .rst_ni(btn[0] && pll_locked), .rst_no(rst_n));
  tvr_reset_sync u_reset_pixel (.clk_i(clk_pixel), .rst_ni(btn[0] && pll_locked), .rst_no(rst_pixel_n));

  // The SDRAM clock: the core clock inverted, from a DDR output.
  ODDRX1F u_sdram_clk (.D0(1'b0), .D1(1'b1), .SCLK(clk), .RST(1'b0), .Q(sdram_clk));

  logic [15:0] dq_o;
  logic        dq_oe;
  assign sdram_d = dq_oe ? dq_o : 16'hzzzz;

  logic irq, frame, fill, sdram_ready, error;
  logic [Lanes-1:0] mem_take;
  tvr_board_sdram_system #(
    .Lanes(Lanes), .MaxBpW(MaxBpW), .MaxBpH(MaxBpH), .MaxDimLog2(MaxDimLog2), .FbW(FbW),
    .FbH(FbH), .ClkPeriodPs(48000), .CasLatency(2), .ClksPerBit(ClksPerBit), .Ecp5(1'b1)
  ) u_system (
    .clk_i(clk), .rst_ni(rst_n), .clk_pixel_i(clk_pixel), .clk_shift_i(clk_shift),
    .rst_pixel_ni(rst_pixel_n), .uart_rx_i(ftdi_txd), .uart_tx_o(ftdi_rxd), .tmds_o(gpdi_dp),
    .sdram_cke_o(sdram_cke), .sdram_cs_n_o(sdram_csn), .sdram_ras_n_o(sdram_rasn),
    .sdram_cas_n_o(sdram_casn), .sdram_we_n_o(sdram_wen), .sdram_ba_o(sdram_ba),
    .sdram_a_o(sdram_a), .sdram_dqm_o(sdram_dqm), .sdram_dq_o(dq_o), .sdram_dq_oe_o(dq_oe),
    .sdram_dq_i(sdram_d), .irq_o(irq), .frame_o(frame), .fill_o(fill),
    .sdram_ready_o(sdram_ready), .error_o(error), .mem_take_o(mem_take)
  );

  // Short pulses made visible: each holds its LED for 2^20 cycles (50 ms).
  logic [19:0] frame_led_q, fill_led_q;
  always_ff @(posedge clk or negedge rst_n) begin
    if (!rst_n) begin
      frame_led_q <= '0;
      fill_led_q <= '0;
    end else begin
      frame_led_q <= frame ? '1 : (frame_led_q != 0 ? frame_led_q - 20'd1 : '0);
      fill_led_q  <= fill  ? '1 : (fill_led_q != 0 ? fill_led_q - 20'd1 : '0);
    end
  end

  assign led = {rst_n, 2'd0, error, sdram_ready, fill_led_q != 0, frame_led_q != 0, irq};
  assign wifi_gpio0 = 1'b1;

  logic unused_btn;
  assign unused_btn = ^{btn[6:1], mem_take};
endmodule
