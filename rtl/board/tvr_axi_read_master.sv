// tvr_axi_read_master: serves the core's P banked volume ports from an AXI4 memory.
//   Layout expected in the AXI memory (the same flat order tvr_uart_bridge loads and
//   scripts/tvr_host.py writes): bank p, word w of the core's skewed P-bank layout
//   (ref/README.md section 6) is the byte at base_addr_i + w * P + p. base_addr_i must be
//   aligned to a line (BurstLen * DataW/8 bytes).
//   Requests are taken one per cycle, round robin over the banks, into one queue in a global
//   order (so responses stay in order per bank). A request whose byte lies in the line last
//   fetched is served from it; otherwise the adapter issues one INCR burst of BurstLen beats
//   (ARID 0, full-width beats, line aligned, so it never crosses 4 KB) for that line. Up to
//   MaxBursts lines are reserved at once (in flight or buffered), so bursts overlap.
//   RREADY is always 1: a burst is only issued into buffer space it owns.
//   Responses: one byte per cycle, 2 cycles after the request's line is buffered; no back-
//   pressure (the core bounds its requests in flight; req_ready_o drops when the queue is full).
//   invalidate_i: forget the last line (after the memory contents change).
//   error_o: sticky, an RRESP other than OKAY or an RLAST in the wrong place.
//   Twin: none in ref/ (memory plumbing); checked by tests/rtl/test_axi_read_master.cpp.
module tvr_axi_read_master #(
  parameter int unsigned Lanes     = 4,   // P banks: 1, 2, 4, 8
  parameter int unsigned MemAddrW  = 24,  // per-bank word address width
  parameter int unsigned AddrW     = 32,  // AXI address width
  parameter int unsigned DataW     = 64,  // AXI data width: 32, 64, 128
  parameter int unsigned IdW       = 1,   // AXI ID width (ARID is always 0)
  parameter int unsigned BurstLen  = 4,   // beats per burst (one line): 1, 2, 4, 8, 16
  parameter int unsigned MaxBursts = 4,   // lines reserved at once (power of 2, >= 2)
  parameter int unsigned QueueDepth = 16  // requests queued (power of 2)
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic [AddrW-1:0]          base_addr_i,
  input  logic                      invalidate_i,
  output logic                      error_o,
  // core side
  input  logic [Lanes-1:0]          mem_req_valid_i,
  output logic [Lanes-1:0]          mem_req_ready_o,
  input  logic [Lanes*MemAddrW-1:0] mem_req_addr_i,
  output logic [Lanes-1:0]          mem_rsp_valid_o,
  output logic [Lanes*8-1:0]        mem_rsp_data_o,
  // AXI4 read address channel
  output logic [IdW-1:0]            m_axi_arid,
  output logic [AddrW-1:0]          m_axi_araddr,
  output logic [7:0]                m_axi_arlen,
  output logic [2:0]                m_axi_arsize,
  output logic [1:0]                m_axi_arburst,
  output logic [3:0]                m_axi_arcache,
  output logic [2:0]                m_axi_arprot,
  output logic                      m_axi_arvalid,
  input  logic                      m_axi_arready,
  // AXI4 read data channel
  input  logic [IdW-1:0]            m_axi_rid,
  input  logic [DataW-1:0]          m_axi_rdata,
  input  logic [1:0]                m_axi_rresp,
  input  logic                      m_axi_rlast,
  input  logic                      m_axi_rvalid,
  output logic                      m_axi_rready
);
  localparam int unsigned BankW    = (Lanes > 1) ? $clog2(Lanes) : 1;
  localparam int unsigned LanesLog = $clog2(Lanes);
  localparam int unsigned ByteLog  = $clog2(DataW / 8);
  localparam int unsigned BeatLog  = $clog2(BurstLen);
  localparam int unsigned LineLog  = ByteLog + BeatLog;
  localparam int unsigned BeatW    = (BurstLen > 1) ? BeatLog : 1;
  localparam int unsigned SlotW    = $clog2(MaxBursts);
  localparam int unsigned IdxW     = SlotW + BeatLog;  // line_mem index {slot, beat}
  localparam int unsigned CntW     = $clog2(MaxBursts + 1);
  localparam int unsigned QW       = $clog2(QueueDepth);
  localparam int unsigned EntryW   = 1 + BankW + BeatW + ByteLog;  // {new_line, bank, beat, byte}

  if (MaxBursts < 2 || (MaxBursts & (MaxBursts - 1)) != 0) begin : g_bad_max_bursts
    $error("tvr_axi_read_master: MaxBursts must be a power of 2, at least 2");
  end
  if (DataW != 32 && DataW != 64 && DataW != 128) begin : g_bad_data_w
    $error("tvr_axi_read_master: DataW must be 32, 64 or 128");
  end

  // ---------------------------------------------------------------- request side
  // sel_q: the bank offered ready this cycle; chosen one cycle ahead from the valids, so a
  // port's ready never depends combinationally on its own valid.
  logic [BankW-1:0] sel_q, sel_d;
  logic [MemAddrW-1:0] sel_word;
  logic [AddrW-1:0] byte_addr;
  logic [AddrW-LineLog-1:0] line_q;
  logic line_valid_q;
  logic need_line, can_take, take;
  logic ar_valid_q;
  logic [AddrW-1:0] ar_addr_q;
  logic [CntW-1:0] reserved_q, complete_q;
  logic [QW:0] q_count_q;
  logic q_full, q_empty;
  logic free_line;  // response side leaves a line: its slot and credit come back

  assign sel_word  = mem_req_addr_i[32'(sel_q)*MemAddrW +: MemAddrW];
  assign byte_addr = base_addr_i + ((AddrW'(sel_word) << LanesLog) | AddrW'(sel_q));
  assign need_line = !line_valid_q || byte_addr[AddrW-1:LineLog] != line_q;
  assign q_full    = q_count_q == (QW+1)'(QueueDepth);
  assign q_empty   = q_count_q == '0;
  assign can_take  = !q_full && (!need_line ||
                     ((!ar_valid_q || m_axi_arready) && reserved_q != CntW'(MaxBursts)));
  assign take      = can_take && mem_req_valid_i[sel_q];

  always_comb begin
    mem_req_ready_o = '0;
    mem_req_ready_o[sel_q] = can_take;
  end

  // Next bank: the first valid one after sel_q (sel_q itself last), when sel_q is served or idle.
  always_comb begin
    sel_d = sel_q;
    if (take || !mem_req_valid_i[sel_q]) begin
      for (int unsigned i = Lanes; i >= 1; i--) begin
        if (mem_req_valid_i[(32'(sel_q) + i) % Lanes]) sel_d = BankW'((32'(sel_q) + i) % Lanes);
      end
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sel_q        <= '0;
      line_valid_q <= 1'b0;
      line_q       <= '0;
      ar_valid_q   <= 1'b0;
      ar_addr_q    <= '0;
    end else begin
      sel_q <= (Lanes > 1) ? sel_d : '0;
      if (ar_valid_q && m_axi_arready) ar_valid_q <= 1'b0;
      if (take && need_line) begin
        line_q       <= byte_addr[AddrW-1:LineLog];
        line_valid_q <= 1'b1;
        ar_valid_q   <= 1'b1;
        ar_addr_q    <= {byte_addr[AddrW-1:LineLog], LineLog'(0)};
      end
      if (invalidate_i) line_valid_q <= 1'b0;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) reserved_q <= '0;
    else reserved_q <= reserved_q + CntW'(take && need_line) - CntW'(free_line);
  end

  assign m_axi_arid    = '0;
  assign m_axi_araddr  = ar_addr_q;
  assign m_axi_arlen   = 8'(BurstLen - 1);
  assign m_axi_arsize  = 3'(ByteLog);
  assign m_axi_arburst = 2'b01;   // INCR
  assign m_axi_arcache = 4'b0011; // normal, non-cacheable, bufferable
  assign m_axi_arprot  = 3'b000;
  assign m_axi_arvalid = ar_valid_q;

  // ---------------------------------------------------------------- request queue
  logic [EntryW-1:0] q_mem [QueueDepth];
  logic [QW-1:0] q_wr_q, q_rd_q;
  logic [EntryW-1:0] q_in, q_head;
  logic pop;
  logic [BeatW-1:0] in_beat;
  assign in_beat = (BurstLen > 1) ? BeatW'(byte_addr >> ByteLog) : '0;
  assign q_in    = {need_line, sel_q, in_beat, byte_addr[ByteLog-1:0]};
  assign q_head  = q_mem[q_rd_q];

  always_ff @(posedge clk_i) begin
    if (take) q_mem[q_wr_q] <= q_in;
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      q_wr_q    <= '0;
      q_rd_q    <= '0;
      q_count_q <= '0;
    end else begin
      if (take) q_wr_q <= q_wr_q + 1'b1;
      if (pop)  q_rd_q <= q_rd_q + 1'b1;
      q_count_q <= q_count_q + (QW+1)'(take) - (QW+1)'(pop);
    end
  end

  // ---------------------------------------------------------------- line buffer (R beats)
  logic [DataW-1:0] line_mem [MaxBursts * BurstLen];
  logic [SlotW-1:0] wr_slot_q, rd_slot_q;
  logic [BeatW-1:0] wr_beat_q;
  logic line_done, error_q;
  logic [IdxW-1:0] wr_index;
  assign m_axi_rready = 1'b1;
  assign line_done    = m_axi_rvalid && (BurstLen == 1 || wr_beat_q == BeatW'(BurstLen - 1));
  assign wr_index     = (IdxW'(wr_slot_q) << BeatLog) | IdxW'(wr_beat_q);

  always_ff @(posedge clk_i) begin
    if (m_axi_rvalid) line_mem[wr_index] <= m_axi_rdata;
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wr_slot_q <= '0;
      wr_beat_q <= '0;
      error_q   <= 1'b0;
    end else if (m_axi_rvalid) begin
      wr_beat_q <= line_done ? '0 : wr_beat_q + 1'b1;
      if (line_done) wr_slot_q <= wr_slot_q + 1'b1;
      if (m_axi_rresp != 2'b00 || m_axi_rlast != line_done) error_q <= 1'b1;
    end
  end
  assign error_o = error_q;

  // ---------------------------------------------------------------- response side
  // cur_valid_q: rd_slot_q holds the line the queue head refers to (unless the head starts a
  // new line, which is then the next slot).
  logic cur_valid_q;
  logic head_new;
  logic [BankW-1:0] head_bank;
  logic [BeatW-1:0] head_beat;
  logic [ByteLog-1:0] head_byte;
  logic [SlotW-1:0] use_slot;
  assign {head_new, head_bank, head_beat, head_byte} = q_head;
  assign pop = !q_empty && (!head_new || complete_q >= (cur_valid_q ? CntW'(2) : CntW'(1)));
  assign free_line = pop && head_new && cur_valid_q;
  assign use_slot  = free_line ? rd_slot_q + 1'b1 : rd_slot_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cur_valid_q <= 1'b0;
      rd_slot_q   <= '0;
      complete_q  <= '0;
    end else begin
      if (pop && head_new) cur_valid_q <= 1'b1;
      if (free_line) rd_slot_q <= rd_slot_q + 1'b1;
      complete_q <= complete_q + CntW'(line_done) - CntW'(free_line);
    end
  end

  // Stage 1: read the beat; stage 2 (the outputs): pick the byte.
  logic [DataW-1:0] beat_q;
  logic [ByteLog-1:0] byte_q;
  logic [BankW-1:0] bank_q;
  logic rsp_q;
  always_ff @(posedge clk_i) begin
    beat_q <= line_mem[(IdxW'(use_slot) << BeatLog) | IdxW'(head_beat)];
    byte_q <= head_byte;
    bank_q <= head_bank;
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) rsp_q <= 1'b0;
    else         rsp_q <= pop;
  end

  logic [7:0] rsp_byte;
  assign rsp_byte = beat_q[32'(byte_q)*8 +: 8];
  always_comb begin
    mem_rsp_valid_o = '0;
    mem_rsp_valid_o[bank_q] = rsp_q;
    mem_rsp_data_o = {Lanes{rsp_byte}};
  end

  logic unused_rid;
  assign unused_rid = ^m_axi_rid;

  // ---------------------------------------------------------------- properties
  // (rtl/tvr_assert.svh; proven by formal/axi_read_master.sby.) As an AXI4 master: AR holds
  // until taken, every burst is one line, aligned, INCR, full width; no more bursts than
  // lines reserved; the slave sends data only for bursts asked. On the core side: requests
  // are held until taken (the arbiter's MemHolds), one response per request.
  for (genvar p = 0; p < Lanes; p++) begin : g_core_props
    `TVR_ASSUME_HOLD(CoreHolds, mem_req_valid_i[p], mem_req_ready_o[p],
                     mem_req_addr_i[p*MemAddrW +: MemAddrW])
  end
  `TVR_ASSERT_HOLD(ArHolds, m_axi_arvalid, m_axi_arready,
                   {m_axi_araddr, m_axi_arlen, m_axi_arsize, m_axi_arburst, m_axi_arid})
  `TVR_ASSERT(ArOneAlignedLine, !m_axi_arvalid || (m_axi_araddr[LineLog-1:0] == '0 &&
                                m_axi_arlen == 8'(BurstLen - 1) && m_axi_arburst == 2'b01 &&
                                m_axi_arsize == 3'(ByteLog)))
  `TVR_ASSERT(ReservedBounded, 32'(reserved_q) <= MaxBursts && 32'(complete_q) <= MaxBursts)
  `TVR_ASSERT(QueueBounded, 32'(q_count_q) <= QueueDepth &&
                            32'(q_wr_q) == (32'(q_rd_q) + 32'(q_count_q)) % QueueDepth)
`ifdef TVR_CHECKS
  // Bursts asked and not yet complete; requests taken and not yet answered.
  logic [CntW:0] fv_bursts_q;
  logic [QW+1:0] fv_open_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fv_bursts_q <= '0;
      fv_open_q   <= '0;
    end else begin
      fv_bursts_q <= fv_bursts_q + (CntW+1)'(m_axi_arvalid && m_axi_arready) - (CntW+1)'(line_done);
      fv_open_q   <= fv_open_q + (QW+2)'(take) - (QW+2)'(|mem_rsp_valid_o);
    end
  end
  `TVR_ASSUME(DataOnlyForABurst, !m_axi_rvalid || fv_bursts_q != '0)
  // A reserved line is asked (AR pending), in flight, or buffered (the current one included).
  `TVR_ASSERT(ReservedLines, 32'(reserved_q) == 32'(ar_valid_q) + 32'(fv_bursts_q) + 32'(complete_q))
  `TVR_ASSERT(CurrentLineBuffered, !cur_valid_q || complete_q != '0)
  `TVR_ASSERT(OneResponsePerRequest, 32'(fv_open_q) == 32'(q_count_q) + 32'(rsp_q))
  `TVR_COVER(AllReserved, reserved_q == CntW'(MaxBursts) && fv_bursts_q != '0)
  `TVR_COVER(HitInLine, take && !need_line)
`endif
endmodule
