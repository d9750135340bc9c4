// tvr_bram_volume: the volume in on-chip RAM, P banks of Depth 8-bit words, with the core's
//   banked memory-port handshake (rtl/README.md, "Top-level interface").
//   read : bank p takes a request every cycle (req_ready_o is constant 1) and answers it
//          exactly Latency cycles later (1: the RAM's registered read; 2: plus an output
//          register, for fmax). Responses are in request order, as the core requires.
//          An address at or above Depth reads 0.
//   SinglePort = 1 (one bank only): reads and writes share one address port, as in a
//          single-port RAM (iCE40 SPRAM, inferred by synth_ice40 -spram); a loader write takes
//          its cycle and the core's request waits (mem_req_ready_o = 0 while wr_valid_i).
//   write: one byte per cycle at a flat index F = word * P + bank (the layout the host and
//          tvr_axi_read_master use; bank = F mod P, word = F div P); a write and a read of the
//          same word in one cycle return the old byte.
//   Twin: the testbench's P-bank memory model (tb/) and the reference's AddrUnit layout.
module tvr_bram_volume #(
  parameter int unsigned Lanes    = 4,     // P banks: 1, 2, 4, 8
  parameter int unsigned MemAddrW = 24,    // the core's per-bank word address width
  parameter int unsigned Depth    = 4096,  // words per bank
  parameter int unsigned Latency  = 1,     // 1 or 2
  parameter bit          SinglePort = 1'b0  // one shared address port (needs Lanes = 1)
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  // core side
  input  logic [Lanes-1:0]          mem_req_valid_i,
  output logic [Lanes-1:0]          mem_req_ready_o,
  input  logic [Lanes*MemAddrW-1:0] mem_req_addr_i,
  output logic [Lanes-1:0]          mem_rsp_valid_o,
  output logic [Lanes*8-1:0]        mem_rsp_data_o,
  // loader side (tvr_uart_bridge)
  input  logic                      wr_valid_i,
  input  logic [31:0]               wr_index_i,   // flat index F
  input  logic [7:0]                wr_data_i
);
  localparam int unsigned BankW = (Lanes > 1) ? $clog2(Lanes) : 1;
  localparam int unsigned WordW = (Depth > 1) ? $clog2(Depth) : 1;

  logic [31:0] wr_word;
  logic [BankW-1:0] wr_bank;
  assign wr_word = (Lanes > 1) ? (wr_index_i >> $clog2(Lanes)) : wr_index_i;
  assign wr_bank = (Lanes > 1) ? BankW'(wr_index_i) : '0;

  assign mem_req_ready_o = SinglePort ? {Lanes{!wr_valid_i}} : '1;

  for (genvar p = 0; p < Lanes; p++) begin : g_bank
    logic [7:0] ram_q [Depth];
    logic [7:0] rd_q;
    logic       rd_valid_q, rd_in_q;
    logic [MemAddrW-1:0] rd_addr;
    logic       rd_in;     // the address is inside the bank; outside reads 0
    assign rd_addr = mem_req_addr_i[p*MemAddrW +: MemAddrW];
    assign rd_in   = 32'(rd_addr) < 32'(Depth);

    logic wr_en;
    assign wr_en = wr_valid_i && wr_bank == BankW'(p) && wr_word < 32'(Depth);

    if (SinglePort) begin : g_single
      // One port: a write cycle does not read (the core's request is held by ready = 0).
      logic [WordW-1:0] addr;
      assign addr = wr_valid_i ? WordW'(wr_word) : WordW'(rd_addr);
      always_ff @(posedge clk_i) begin
        if (wr_en) ram_q[addr] <= wr_data_i;
        else if (!wr_valid_i) rd_q <= ram_q[addr];
      end
    end else begin : g_dual
      always_ff @(posedge clk_i) begin
        if (wr_en) ram_q[WordW'(wr_word)] <= wr_data_i;
      end
      always_ff @(posedge clk_i) rd_q <= ram_q[WordW'(rd_addr)];
    end
    always_ff @(posedge clk_i) rd_in_q <= rd_in;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) rd_valid_q <= 1'b0;
      else         rd_valid_q <= mem_req_valid_i[p] && mem_req_ready_o[p];
    end

    if (Latency >= 2) begin : g_outreg
      logic [7:0] out_q;
      logic       out_valid_q;
      always_ff @(posedge clk_i) out_q <= rd_in_q ? rd_q : 8'd0;
      always_ff @(posedge clk_i or negedge rst_ni) begin
        if (!rst_ni) out_valid_q <= 1'b0;
        else         out_valid_q <= rd_valid_q;
      end
      assign mem_rsp_valid_o[p]       = out_valid_q;
      assign mem_rsp_data_o[p*8 +: 8] = out_q;
    end else begin : g_direct
      assign mem_rsp_valid_o[p]       = rd_valid_q;
      assign mem_rsp_data_o[p*8 +: 8] = rd_in_q ? rd_q : 8'd0;
    end
  end
endmodule
