// tvr_fifo: synchronous FIFO of Depth entries of Width bits, valid/ready on both sides.
//   in_ready_o = !full_o (registered state only); out_data_o is the head entry, valid when
//   !empty_o. A push and a pop in the same cycle are both taken (also when full: the pop frees
//   the slot only for the next cycle). Latency 1 cycle from push to out_valid_o.
//   No ref twin: a handshake cell.
module tvr_fifo #(
  parameter int unsigned Depth = 4,   // entries, >= 1
  parameter int unsigned Width = 8    // bits per entry
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             in_valid_i,
  output logic             in_ready_o,
  input  logic [Width-1:0] in_data_i,
  output logic             out_valid_o,
  input  logic             out_ready_i,
  output logic [Width-1:0] out_data_o,
  output logic [$clog2(Depth+1)-1:0] count_o,
  output logic             full_o,
  output logic             empty_o
);
  localparam int unsigned PtrW = (Depth > 1) ? $clog2(Depth) : 1;
  localparam int unsigned CntW = $clog2(Depth + 1);
  localparam logic [PtrW-1:0] LastPtr = PtrW'(Depth - 1);
  localparam logic [CntW-1:0] DepthCnt = CntW'(Depth);

  logic [Width-1:0] mem_q [Depth];
  logic [PtrW-1:0]  wr_ptr_q, rd_ptr_q;
  logic [CntW-1:0]  count_q;
  logic push, pop;

  assign full_o      = (count_q == DepthCnt);
  assign empty_o     = (count_q == '0);
  assign in_ready_o  = !full_o;
  assign out_valid_o = !empty_o;
  assign out_data_o  = mem_q[rd_ptr_q];
  assign count_o     = count_q;
  assign push = in_valid_i && !full_o;
  assign pop  = out_ready_i && !empty_o;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wr_ptr_q <= '0;
      rd_ptr_q <= '0;
      count_q  <= '0;
    end else begin
      if (push) wr_ptr_q <= (wr_ptr_q == LastPtr) ? '0 : wr_ptr_q + 1'b1;
      if (pop)  rd_ptr_q <= (rd_ptr_q == LastPtr) ? '0 : rd_ptr_q + 1'b1;
      if (push && !pop)      count_q <= count_q + 1'b1;
      else if (pop && !push) count_q <= count_q - 1'b1;
    end
  end

  always_ff @(posedge clk_i) begin
    if (push) mem_q[wr_ptr_q] <= in_data_i;
  end

  // Properties (rtl/tvr_assert.svh; proven by formal/fifo.sby).
  `TVR_ASSERT(CountInRange, 32'(count_q) <= Depth)
  `TVR_ASSERT(PtrInRange, 32'(wr_ptr_q) < Depth && 32'(rd_ptr_q) < Depth)
  // The pointers are count entries apart.
  `TVR_ASSERT(PtrsMatchCount, 32'(wr_ptr_q) == (32'(rd_ptr_q) + 32'(count_q)) % Depth)
  `TVR_ASSERT_HOLD(OutHold, out_valid_o, out_ready_i, out_data_o)
  `TVR_ASSERT_NEXT(CountStep, 1'b1, 32'(count_q) == 32'($past(count_q)) + 32'($past(push)) - 32'($past(pop)))
  `TVR_COVER(Fills, full_o)
`ifdef FORMAL
  // Proof only: beats leave in the order they came, with their data. The beat numbered
  // fv_seq (modulo 2 Depth; any number the solver picks) is followed from push to pop.
  localparam int unsigned SeqW = CntW + 1;
  logic [SeqW-1:0] fv_in_seq_q, fv_out_seq_q, fv_dist;
  (* anyconst *) logic [SeqW-1:0] fv_seq;
  logic [Width-1:0] fv_data_q;
  logic             fv_inside;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fv_in_seq_q  <= '0;
      fv_out_seq_q <= '0;
    end else begin
      fv_in_seq_q  <= fv_in_seq_q + SeqW'(push);
      fv_out_seq_q <= fv_out_seq_q + SeqW'(pop);
    end
  end
  always_ff @(posedge clk_i) begin
    if (push && fv_in_seq_q == fv_seq) fv_data_q <= in_data_i;
  end
  assign fv_dist   = fv_seq - fv_out_seq_q;
  assign fv_inside = fv_dist < SeqW'(count_q);
  `TVR_ASSERT(SeqMatchesCount, fv_in_seq_q - fv_out_seq_q == SeqW'(count_q))
  `TVR_ASSERT(TrackedStored,
              !fv_inside || mem_q[(32'(rd_ptr_q) + 32'(fv_dist)) % Depth] == fv_data_q)
  `TVR_ASSERT(TrackedLeavesIntact, !(pop && fv_out_seq_q == fv_seq) || out_data_o == fv_data_q)
  `TVR_COVER(TrackedLeaves, pop && fv_out_seq_q == fv_seq && fv_seq == SeqW'(Depth + 1))
`endif
  `TVR_COVER(FullPushPop, full_o && in_valid_i && out_ready_i)
endmodule
