// fv_common.svh: helpers of the proof harnesses (formal/fv_*.sv only, never the core).
//   TVR_FV_RESET: rst_ni is low in the first cycle of every trace.
`define TVR_FV_RESET \
  logic fv_first_q = 1'b1; \
  always @(posedge clk_i) fv_first_q <= 1'b0; \
  always @(*) if (fv_first_q) assume (!rst_ni);
