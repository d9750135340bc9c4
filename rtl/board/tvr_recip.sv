// tvr_recip: recip_o = ceil(2^Shift / div_i) by restoring division, one quotient bit per cycle
//   (Shift + 1 cycles after start_i; busy_o meanwhile). div_i must be >= 1 and stay stable.
//   Twin: the check of every divisor in tests/rtl/test_board_ulx3s.cpp (vol_addr_map).
module tvr_recip #(
  parameter int unsigned Shift = 28,
  parameter int unsigned DivW  = 9
) (
  input  logic            clk_i,
  input  logic            rst_ni,
  input  logic            start_i,
  input  logic [DivW-1:0] div_i,
  output logic            busy_o,
  output logic [Shift:0]  recip_o
);
  localparam int unsigned CntW = $clog2(Shift + 2);
  logic [DivW:0]   rem_q;         // remainder, < div
  logic [Shift:0]  quot_q;
  logic [CntW-1:0] left_q;        // dividend bits still to bring down
  logic            busy_q;
  logic [DivW+1:0] trial;

  // Dividend 2^Shift: a 1 then Shift zeros, brought down from the top.
  assign trial = {rem_q, (left_q == CntW'(Shift + 1))};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rem_q <= '0; quot_q <= '0; left_q <= '0; busy_q <= 1'b0;
    end else if (start_i) begin
      rem_q <= '0; quot_q <= '0; left_q <= CntW'(Shift + 1); busy_q <= 1'b1;
    end else if (busy_q) begin
      if (left_q != '0) begin
        if (trial >= {1'b0, 1'b0, div_i}) begin
          rem_q  <= (DivW + 1)'(trial - {1'b0, 1'b0, div_i});
          quot_q <= {quot_q[Shift-1:0], 1'b1};
        end else begin
          rem_q  <= (DivW + 1)'(trial);
          quot_q <= {quot_q[Shift-1:0], 1'b0};
        end
        left_q <= left_q - CntW'(1);
      end else begin
        // ceil: one more when the remainder is not 0
        if (rem_q != '0) quot_q <= quot_q + (Shift + 1)'(1);
        busy_q <= 1'b0;
      end
    end
  end
  assign busy_o = busy_q;
  assign recip_o = quot_q;
endmodule
