// tvr_board_core: the board-independent system around the unchanged core: UART receiver and
//   transmitter, the UART host bridge (tvr_uart_bridge: register access, volume load, pixel
//   read-back), the volume in P banks of on-chip RAM (tvr_bram_volume) and tvr_top.
//   Every board top (tvr_board_*.sv) is a clock/reset block around this module.
//   Twin: scripts/tvr_host.py drives it; tests/rtl/test_uart_bridge.cpp checks a whole frame.
module tvr_board_core #(
  parameter int unsigned Lanes          = 4,     // P
  parameter int unsigned BrickLog2      = 3,
  parameter int unsigned MemAddrW       = 16,    // per-bank word address of the core
  parameter int unsigned MaxBpW         = 64,
  parameter int unsigned MaxBpH         = 64,
  parameter int unsigned MaxOutstanding = 4,
  parameter int unsigned MaxDimLog2     = 8,     // volume dims up to 2^MaxDimLog2
  parameter bit          HasShade       = 1'b1,  // tvr_top's shading (normals, Phong)
  parameter bit          HasSlice       = 1'b1,  // tvr_top's oblique slices
  parameter bit          HasLeap        = 1'b1,  // tvr_top's space leaping
  parameter bit          HasBilinear    = 1'b1,  // tvr_top's bilinear warp
  parameter bit          HasEventCounters = 1'b1, // tvr_top's event counters
  parameter bit          HasComposite   = 1'b1,  // tvr_top's composite operator
  parameter int unsigned VolDepth       = 4096,  // volume words per bank (P * VolDepth voxels)
  parameter int unsigned VolLatency     = 1,     // tvr_bram_volume read latency: 1 or 2
  parameter bit          VolSinglePort  = 1'b0,  // tvr_bram_volume as a single-port RAM (P = 1)
  parameter int unsigned ClksPerBit     = 50     // clock / baud
) (
  input  logic clk_i,
  input  logic rst_ni,      // synchronised, active low
  input  logic uart_rx_i,
  output logic uart_tx_o,
  output logic irq_o,       // STATUS.DONE
  output logic rx_busy_o,   // a byte is arriving (LED)
  output logic tx_busy_o    // a byte is leaving (LED)
);
  logic       rx_valid, rx_err, tx_valid, tx_ready;
  logic [7:0] rx_data, tx_data;

  tvr_uart_rx #(.ClksPerBit(ClksPerBit)) u_uart_rx (
    .clk_i, .rst_ni, .rx_i(uart_rx_i),
    .valid_o(rx_valid), .data_o(rx_data), .frame_err_o(rx_err)
  );
  tvr_uart_tx #(.ClksPerBit(ClksPerBit)) u_uart_tx (
    .clk_i, .rst_ni, .valid_i(tx_valid), .ready_o(tx_ready), .data_i(tx_data), .tx_o(uart_tx_o)
  );

  logic [11:0] awaddr, araddr;
  logic        awvalid, awready, wvalid, wready, bvalid, bready, arvalid, arready, rvalid, rready;
  logic [31:0] wdata, rdata;
  logic [3:0]  wstrb;
  logic [1:0]  bresp, rresp;
  logic        vol_wr_valid;
  logic [31:0] vol_wr_index;
  logic [7:0]  vol_wr_data;
  logic        px_tvalid, px_tready, px_tuser, px_tlast;
  logic [47:0] px_tdata;

  tvr_uart_bridge u_bridge (
    .clk_i, .rst_ni,
    .rx_valid_i(rx_valid), .rx_data_i(rx_data), .rx_err_i(rx_err),
    .tx_valid_o(tx_valid), .tx_ready_i(tx_ready), .tx_data_o(tx_data),
    .m_axil_awaddr(awaddr), .m_axil_awvalid(awvalid), .m_axil_awready(awready),
    .m_axil_wdata(wdata), .m_axil_wstrb(wstrb), .m_axil_wvalid(wvalid), .m_axil_wready(wready),
    .m_axil_bresp(bresp), .m_axil_bvalid(bvalid), .m_axil_bready(bready),
    .m_axil_araddr(araddr), .m_axil_arvalid(arvalid), .m_axil_arready(arready),
    .m_axil_rdata(rdata), .m_axil_rresp(rresp), .m_axil_rvalid(rvalid), .m_axil_rready(rready),
    .vol_wr_valid_o(vol_wr_valid), .vol_wr_index_o(vol_wr_index), .vol_wr_data_o(vol_wr_data),
    .px_tvalid_i(px_tvalid), .px_tready_o(px_tready), .px_tdata_i(px_tdata),
    .px_tuser_i(px_tuser), .px_tlast_i(px_tlast)
  );

  logic [Lanes-1:0]          mem_req_valid, mem_req_ready, mem_rsp_valid;
  logic [Lanes*MemAddrW-1:0] mem_req_addr;
  logic [Lanes*8-1:0]        mem_rsp_data;

  tvr_bram_volume #(
    .Lanes(Lanes), .MemAddrW(MemAddrW), .Depth(VolDepth), .Latency(VolLatency),
    .SinglePort(VolSinglePort)
  ) u_volume (
    .clk_i, .rst_ni,
    .mem_req_valid_i(mem_req_valid), .mem_req_ready_o(mem_req_ready),
    .mem_req_addr_i(mem_req_addr), .mem_rsp_valid_o(mem_rsp_valid), .mem_rsp_data_o(mem_rsp_data),
    .wr_valid_i(vol_wr_valid), .wr_index_i(vol_wr_index), .wr_data_i(vol_wr_data)
  );

  // The core sees every volume write (flat index F: bank F mod P, word F div P) and builds its
  // brick map from them.
  localparam int unsigned LanesLog2 = $clog2(Lanes);
  logic [MemAddrW-1:0] core_wr_addr;
  logic [Lanes-1:0]    core_wr_be;
  assign core_wr_addr = MemAddrW'(vol_wr_index >> LanesLog2);
  if (Lanes > 1) begin : g_wr_be
    assign core_wr_be = Lanes'(1) << vol_wr_index[LanesLog2-1:0];
  end else begin : g_wr_be1
    assign core_wr_be = 1'b1;
  end

  tvr_top #(
    .Lanes(Lanes), .BrickLog2(BrickLog2), .MemAddrW(MemAddrW), .MaxBpW(MaxBpW),
    .MaxBpH(MaxBpH), .MaxOutstanding(MaxOutstanding), .RayOutstanding(MaxOutstanding),
    .MaxDimLog2(MaxDimLog2),
    .HasShade(HasShade), .HasSlice(HasSlice), .HasLeap(HasLeap), .HasBilinear(HasBilinear),
    .HasEventCounters(HasEventCounters), .HasComposite(HasComposite)
  ) u_core (
    .clk_i, .rst_ni,
    .s_axil_awaddr(awaddr), .s_axil_awvalid(awvalid), .s_axil_awready(awready),
    .s_axil_wdata(wdata), .s_axil_wstrb(wstrb), .s_axil_wvalid(wvalid), .s_axil_wready(wready),
    .s_axil_bresp(bresp), .s_axil_bvalid(bvalid), .s_axil_bready(bready),
    .s_axil_araddr(araddr), .s_axil_arvalid(arvalid), .s_axil_arready(arready),
    .s_axil_rdata(rdata), .s_axil_rresp(rresp), .s_axil_rvalid(rvalid), .s_axil_rready(rready),
    .mem_req_valid_o(mem_req_valid), .mem_req_ready_i(mem_req_ready),
    .mem_req_addr_o(mem_req_addr), .mem_rsp_valid_i(mem_rsp_valid), .mem_rsp_data_i(mem_rsp_data),
    .vol_wr_valid_i(vol_wr_valid), .vol_wr_addr_i(core_wr_addr), .vol_wr_be_i(core_wr_be),
    .vol_wr_data_i({Lanes{vol_wr_data}}),
    .px_tvalid_o(px_tvalid), .px_tready_i(px_tready), .px_tdata_o(px_tdata),
    .px_tuser_o(px_tuser), .px_tlast_o(px_tlast),
    .irq_o
  );

  assign rx_busy_o = !uart_rx_i;
  assign tx_busy_o = !tx_ready;
endmodule
