// tvr_fifo_ram: synchronous FIFO of Depth entries of Width bits in block RAM (one write port,
//   one registered read port), with the ports and timing of tvr_fifo: in_ready_o = !full_o
//   (registered state only), out_data_o the head entry while !empty_o, 1 cycle from a push to
//   out_valid_o when the FIFO was empty, one push and one pop per cycle.
//   The head and the next entry live in a 2-entry output queue of registers (out_data_o comes
//   from a register). A push goes straight there while the RAM holds nothing older and there is
//   room; otherwise it is written to the RAM, which is read (one entry per cycle, its data a
//   cycle later) as soon as the output queue has room for it. So the output queue is never
//   empty while the FIFO holds entries (empty_o = count 0), and nothing is read
//   combinationally. clear_i empties it at the next edge (a push or pop in that cycle is not
//   taken).
//   For the deep queues that cover memory latency (tvr_addr_unit, tvr_mem_arbiter).
//   No ref twin: a handshake cell.
module tvr_fifo_ram #(
  parameter int unsigned Depth = 256,  // entries, >= 2
  parameter int unsigned Width = 8     // bits per entry
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             clear_i,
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
  localparam int unsigned PtrW = $clog2(Depth);
  localparam int unsigned CntW = $clog2(Depth + 1);
  localparam logic [PtrW-1:0] LastPtr = PtrW'(Depth - 1);
  localparam logic [CntW-1:0] DepthCnt = CntW'(Depth);

  logic [Width-1:0] mem_q [Depth];
  logic [Width-1:0] rd_data_q, head_q, next_q;
  logic [PtrW-1:0]  wr_ptr_q, rd_ptr_q;
  logic [CntW-1:0]  count_q, ram_count_q;   // all entries; entries in the RAM not yet read
  logic [1:0]       out_count_q;            // entries in the output queue
  logic             rd_pending_q;           // a RAM read was issued: its data is rd_data_q
  logic push, pop, bypass, ram_write, issue;
  logic [1:0]       out_after_pop, out_next;

  assign full_o      = (count_q == DepthCnt);
  assign empty_o     = (out_count_q == 2'd0);
  assign in_ready_o  = !full_o;
  assign out_valid_o = !empty_o;
  assign out_data_o  = head_q;
  assign count_o     = count_q;

  assign push          = in_valid_i && !full_o;
  assign pop           = out_ready_i && !empty_o;
  assign out_after_pop = out_count_q - 2'(pop);
  // Order: output queue, then the pending read, then the RAM, then the push. The push joins
  // the output queue directly when the RAM holds nothing and there is room behind the pending
  // read's data; both may arrive in one cycle.
  assign bypass        = push && ram_count_q == '0 && 32'(out_after_pop) + 32'(rd_pending_q) < 2;
  assign ram_write     = push && !bypass;
  assign out_next      = out_after_pop + 2'(rd_pending_q) + 2'(bypass);
  // Read the oldest RAM entry (written in an earlier cycle) if its data, due next cycle, will
  // find room without a pop.
  assign issue         = ram_count_q != '0 && out_next != 2'd2;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wr_ptr_q     <= '0;
      rd_ptr_q     <= '0;
      count_q      <= '0;
      ram_count_q  <= '0;
      out_count_q  <= '0;
      rd_pending_q <= 1'b0;
    end else if (clear_i) begin
      wr_ptr_q     <= '0;
      rd_ptr_q     <= '0;
      count_q      <= '0;
      ram_count_q  <= '0;
      out_count_q  <= '0;
      rd_pending_q <= 1'b0;
    end else begin
      if (ram_write) wr_ptr_q <= (wr_ptr_q == LastPtr) ? '0 : wr_ptr_q + 1'b1;
      if (issue)     rd_ptr_q <= (rd_ptr_q == LastPtr) ? '0 : rd_ptr_q + 1'b1;
      if (push && !pop)      count_q <= count_q + 1'b1;
      else if (pop && !push) count_q <= count_q - 1'b1;
      if (ram_write && !issue)      ram_count_q <= ram_count_q + 1'b1;
      else if (issue && !ram_write) ram_count_q <= ram_count_q - 1'b1;
      out_count_q  <= out_next;
      rd_pending_q <= issue;
    end
  end

  always_ff @(posedge clk_i) begin
    if (ram_write) mem_q[wr_ptr_q] <= in_data_i;
    if (issue)     rd_data_q <= mem_q[rd_ptr_q];
  end

  // Output queue: a pop moves the next entry up; the pending read's data, then the bypassed
  // push, take the free slots in order.
  always_ff @(posedge clk_i) begin
    if (pop) head_q <= next_q;
    if (rd_pending_q) begin
      if (out_after_pop == 2'd0) head_q <= rd_data_q;
      else                       next_q <= rd_data_q;
    end
    if (bypass) begin
      if (out_after_pop == 2'd0 && !rd_pending_q) head_q <= in_data_i;
      else                                        next_q <= in_data_i;
    end
  end
endmodule
