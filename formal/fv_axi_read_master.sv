// fv_axi_read_master: proof harness of tvr_axi_read_master (formal/axi_read_master.sby): 2
//   banks, 32-bit AXI data, bursts of 2 beats, 2 lines reserved at most, a queue of 4. The
//   module's own properties; the base address is any line-aligned constant; the AXI slave may
//   stall AR and send R beats in any cycle it owes some.
module fv_axi_read_master (
  input logic        clk_i,
  input logic        rst_ni,
  input logic        invalidate_i,
  input logic [1:0]  mem_req_valid_i,
  input logic [7:0]  mem_req_addr_i,
  input logic        m_axi_arready,
  input logic [31:0] m_axi_rdata,
  input logic [1:0]  m_axi_rresp,
  input logic        m_axi_rlast,
  input logic        m_axi_rvalid
);
  (* anyconst *) logic [15:0] base;
  logic [1:0]  mem_req_ready, mem_rsp_valid;
  logic [15:0] mem_rsp_data;
  logic [15:0] araddr;
  logic [7:0]  arlen;
  logic [2:0]  arsize, arprot;
  logic [1:0]  arburst;
  logic [3:0]  arcache;
  logic        arid, arvalid, rready, error;
  tvr_axi_read_master #(
    .Lanes(2), .MemAddrW(4), .AddrW(16), .DataW(32), .BurstLen(2), .MaxBursts(2), .QueueDepth(4)
  ) u_dut (
    .clk_i, .rst_ni, .base_addr_i({base[15:3], 3'b000}), .invalidate_i, .error_o(error),
    .mem_req_valid_i, .mem_req_ready_o(mem_req_ready), .mem_req_addr_i,
    .mem_rsp_valid_o(mem_rsp_valid), .mem_rsp_data_o(mem_rsp_data),
    .m_axi_arid(arid), .m_axi_araddr(araddr), .m_axi_arlen(arlen), .m_axi_arsize(arsize),
    .m_axi_arburst(arburst), .m_axi_arcache(arcache), .m_axi_arprot(arprot),
    .m_axi_arvalid(arvalid), .m_axi_arready,
    .m_axi_rid(1'b0), .m_axi_rdata, .m_axi_rresp, .m_axi_rlast, .m_axi_rvalid, .m_axi_rready(rready)
  );
  `TVR_FV_RESET
  `TVR_ASSERT(AlwaysReady, rready)
  `TVR_COVER(TwoResponses, mem_rsp_valid == 2'b10 && $past(mem_rsp_valid) == 2'b01)
endmodule
