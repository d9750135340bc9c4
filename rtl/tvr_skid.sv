// tvr_skid: skid (spill) register: one pipeline stage on a valid/ready channel that breaks the
//   combinational path of both valid/data and ready. Full throughput (one beat per cycle),
//   latency 1 cycle; holds up to two beats. in_ready_o is a flop.
//   No ref twin: a handshake cell.
module tvr_skid #(
  parameter int unsigned Width = 8
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             in_valid_i,
  output logic             in_ready_o,
  input  logic [Width-1:0] in_data_i,
  output logic             out_valid_o,
  input  logic             out_ready_i,
  output logic [Width-1:0] out_data_o
);
  logic             out_valid_q, spill_valid_q;
  logic [Width-1:0] out_data_q, spill_data_q;

  assign in_ready_o  = !spill_valid_q;
  assign out_valid_o = out_valid_q;
  assign out_data_o  = out_data_q;

  // The output register loads when it is empty or drained; the spill register catches the
  // beat accepted in the cycle the output stalled.
  logic out_load;
  assign out_load = !out_valid_q || out_ready_i;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      out_valid_q   <= 1'b0;
      spill_valid_q <= 1'b0;
    end else if (out_load) begin
      out_valid_q   <= spill_valid_q || in_valid_i;
      spill_valid_q <= 1'b0;
    end else if (in_valid_i && !spill_valid_q) begin
      spill_valid_q <= 1'b1;
    end
  end

  always_ff @(posedge clk_i) begin
    if (out_load) out_data_q <= spill_valid_q ? spill_data_q : in_data_i;
    else if (in_valid_i && !spill_valid_q) spill_data_q <= in_data_i;
  end

  // Properties (rtl/tvr_assert.svh; proven by formal/skid.sby).
  `TVR_ASSERT_HOLD(OutHold, out_valid_o, out_ready_i, out_data_o)
  `TVR_ASSERT(SpillBehindOut, !spill_valid_q || out_valid_q)
  // A beat accepted while the output stalls is caught, never lost.
  `TVR_ASSERT_NEXT(InCaught, in_valid_i && in_ready_o && !out_load,
                   spill_valid_q && spill_data_q == $past(in_data_i))
  // Data moves in order: input to output, or input to spill to output.
  `TVR_ASSERT_NEXT(InToOut, in_valid_i && in_ready_o && out_load,
                   out_valid_q && out_data_q == $past(in_data_i))
  `TVR_ASSERT_NEXT(SpillToOut, spill_valid_q && out_load,
                   out_valid_q && out_data_q == $past(spill_data_q))
  `TVR_COVER(Full, spill_valid_q)
  `TVR_COVER(FullDrains, $past(spill_valid_q) && out_ready_i && in_valid_i)
endmodule
