// fv_fifo: proof harness of tvr_fifo (formal/fifo.sby), Depth 3 (not a power of two: the
//   pointers wrap early) and Width 4. The module's own properties (with its proof-only
//   order tracker), plus reset in the first cycle and the flags against count_o.
module fv_fifo (
  input logic       clk_i,
  input logic       rst_ni,
  input logic       in_valid_i,
  input logic [3:0] in_data_i,
  input logic       out_ready_i
);
  logic       in_ready, out_valid, full, empty;
  logic [3:0] out_data;
  logic [1:0] count;
  tvr_fifo #(.Depth(3), .Width(4)) u_dut (
    .clk_i, .rst_ni, .in_valid_i, .in_ready_o(in_ready), .in_data_i,
    .out_valid_o(out_valid), .out_ready_i, .out_data_o(out_data),
    .count_o(count), .full_o(full), .empty_o(empty)
  );

  `TVR_FV_RESET
  logic push, pop;
  assign push = in_valid_i && in_ready;
  assign pop  = out_valid && out_ready_i;
  `TVR_ASSERT(FlagsMatchCount, full == (count == 2'd3) && empty == (count == 2'd0) &&
                               in_ready == !full && out_valid == !empty)

endmodule
