// fv_skid: proof harness of tvr_skid (formal/skid.sby). The module's own properties
//   (rtl/tvr_assert.svh macros) plus, from its ports: reset in the first cycle, and beats in
//   minus beats out equals what it holds (out_valid_o + !in_ready_o), so none is lost or made up.
module fv_skid (
  input logic       clk_i,
  input logic       rst_ni,
  input logic       in_valid_i,
  input logic [3:0] in_data_i,
  input logic       out_ready_i
);
  logic       in_ready, out_valid;
  logic [3:0] out_data;
  tvr_skid #(.Width(4)) u_dut (
    .clk_i, .rst_ni, .in_valid_i, .in_ready_o(in_ready), .in_data_i,
    .out_valid_o(out_valid), .out_ready_i, .out_data_o(out_data)
  );

  `TVR_FV_RESET
  logic [3:0] held_q;  // beats accepted, not yet delivered
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) held_q <= '0;
    else held_q <= held_q + 4'(in_valid_i && in_ready) - 4'(out_valid && out_ready_i);
  end
  `TVR_ASSERT(HeldMatches, held_q == 4'(out_valid) + 4'(!in_ready))
  `TVR_COVER(TwoHeld, held_q == 4'd2)
endmodule
