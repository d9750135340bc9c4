// tvr_reset_sync: asserts the reset at once (asynchronously) and releases it on the clock,
//   Stages cycles after the raw reset is released (e.g. button high and PLL locked).
//   Twin: none (board plumbing).
module tvr_reset_sync #(
  parameter int unsigned Stages = 3
) (
  input  logic clk_i,
  input  logic rst_ni,   // raw, asynchronous, active low
  output logic rst_no    // synchronised release, active low
);
  logic [Stages-1:0] sync_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) sync_q <= '0;
    else         sync_q <= {sync_q[Stages-2:0], 1'b1};
  end
  assign rst_no = sync_q[Stages-1];
endmodule
