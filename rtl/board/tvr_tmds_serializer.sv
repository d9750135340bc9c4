// tvr_tmds_serializer: four TMDS lanes (three 10-bit channels and the clock) at 10 bits per
//   pixel clock, two bits per cycle of a 5x shift clock through a DDR output.
//   in : words_i = {red, green, blue} symbols, one per clk_pixel_i cycle (bit 0 sent first)
//   out: tmds_o[3:0] = {clock, red, green, blue}: the lanes' pins (ECP5: LVCMOS33D pads make
//        the negative pins)
//   clk_shift_i is 5 x clk_pixel_i from the same PLL, phase aligned. The pixel domain toggles
//   a flop each cycle; the shift domain loads the words 2 shift cycles after it sees the toggle
//   through a 2-flop synchroniser, so any phase between the clocks works and the words have
//   been stable for 2 shift cycles when they are taken. The clock lane sends 0000011111 (five
//   ones first).
//   Ecp5 = 1: ODDRX1F primitives (D0 goes out first, while SCLK is high). Ecp5 = 0: the same
//   register pipeline with a behavioural DDR mux (tmds_o = clk_shift_i ? d0 : d1), for
//   simulation: sample the pins at each shift-clock edge.
//   Twin: the pin decoder tvr_tb::TmdsDecoder in tb/tmds.h.
module tvr_tmds_serializer #(
  parameter bit Ecp5 = 1'b0
) (
  input  logic        clk_pixel_i,
  input  logic        clk_shift_i,
  input  logic        rst_ni,        // asynchronous, released in both domains by the caller
  input  logic [29:0] words_i,
  output logic [3:0]  tmds_o
);
  localparam logic [9:0] ClockWord = 10'b0000011111;

  // Pixel domain: the words and a toggle, registered.
  logic [29:0] words_q;
  logic        toggle_q;
  always_ff @(posedge clk_pixel_i or negedge rst_ni) begin
    if (!rst_ni) toggle_q <= 1'b0;
    else         toggle_q <= !toggle_q;
  end
  always_ff @(posedge clk_pixel_i) words_q <= words_i;

  // Shift domain: toggle synchroniser, load strobe, shift registers (2 bits per cycle).
  logic [2:0]  sync_q;
  logic        load;
  logic [39:0] shift_q;   // {clock, red, green, blue}, 10 bits each
  logic [3:0]  d0_q, d1_q;
  always_ff @(posedge clk_shift_i or negedge rst_ni) begin
    if (!rst_ni) sync_q <= '0;
    else         sync_q <= {sync_q[1:0], toggle_q};
  end
  assign load = sync_q[2] ^ sync_q[1];

  always_ff @(posedge clk_shift_i) begin
    if (load) shift_q <= {ClockWord, words_q};
    else      shift_q <= {2'b00, shift_q[39:32], 2'b00, shift_q[29:22],
                          2'b00, shift_q[19:12], 2'b00, shift_q[9:2]};
    for (int l = 0; l < 4; l++) begin
      d0_q[l] <= shift_q[10 * l];
      d1_q[l] <= shift_q[10 * l + 1];
    end
  end

  if (Ecp5) begin : g_ecp5
    for (genvar l = 0; l < 4; l++) begin : g_lane
      ODDRX1F u_ddr (.SCLK(clk_shift_i), .RST(1'b0), .D0(d0_q[l]), .D1(d1_q[l]), .Q(tmds_o[l]));
    end
  end else begin : g_model
    assign tmds_o = clk_shift_i ? d0_q : d1_q;
  end
endmodule
