// fv_uart_bridge: proof harness of tvr_uart_bridge (rtl/board; formal/uart_bridge.sby). The
//   module's own properties; the UART bytes, the AXI4-Lite slave's handshakes and the pixel
//   stream are free inputs (the slave answers only what it was asked: the module's assumptions).
module fv_uart_bridge (
  input logic        clk_i,
  input logic        rst_ni,
  input logic        rx_valid_i,
  input logic [7:0]  rx_data_i,
  input logic        rx_err_i,
  input logic        tx_ready_i,
  input logic        m_axil_awready,
  input logic        m_axil_wready,
  input logic [1:0]  m_axil_bresp,
  input logic        m_axil_bvalid,
  input logic        m_axil_arready,
  input logic [31:0] m_axil_rdata,
  input logic [1:0]  m_axil_rresp,
  input logic        m_axil_rvalid,
  input logic        px_tvalid_i,
  input logic [47:0] px_tdata_i,
  input logic        px_tuser_i,
  input logic        px_tlast_i
);
  logic        tx_valid, awvalid, wvalid, bready, arvalid, rready, vol_wr_valid, px_tready;
  logic [7:0]  tx_data, vol_wr_data;
  logic [11:0] awaddr, araddr;
  logic [31:0] wdata, vol_wr_index;
  logic [3:0]  wstrb;
  tvr_uart_bridge u_dut (
    .clk_i, .rst_ni, .rx_valid_i, .rx_data_i, .rx_err_i,
    .tx_valid_o(tx_valid), .tx_ready_i, .tx_data_o(tx_data),
    .m_axil_awaddr(awaddr), .m_axil_awvalid(awvalid), .m_axil_awready,
    .m_axil_wdata(wdata), .m_axil_wstrb(wstrb), .m_axil_wvalid(wvalid), .m_axil_wready,
    .m_axil_bresp, .m_axil_bvalid, .m_axil_bready(bready),
    .m_axil_araddr(araddr), .m_axil_arvalid(arvalid), .m_axil_arready,
    .m_axil_rdata, .m_axil_rresp, .m_axil_rvalid, .m_axil_rready(rready),
    .vol_wr_valid_o(vol_wr_valid), .vol_wr_index_o(vol_wr_index), .vol_wr_data_o(vol_wr_data),
    .px_tvalid_i, .px_tready_o(px_tready), .px_tdata_i, .px_tuser_i, .px_tlast_i
  );
  `TVR_FV_RESET
endmodule
