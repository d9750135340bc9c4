// fv_csr: proof harness of the AXI4-Lite slave in tvr_csr (formal/csr.sby). The module's own
//   properties (responses hold while stalled, no configuration or LUT change while BUSY) plus,
//   from its ports: the master keeps AW, W and AR while stalled (assumed); requests taken minus
//   responses given equal what the slave holds (one response per request, none made up); and
//   the configuration outputs do not change while BUSY.
module fv_csr (
  input logic        clk_i,
  input logic        rst_ni,
  input logic [11:0] s_axil_awaddr,
  input logic        s_axil_awvalid,
  input logic [31:0] s_axil_wdata,
  input logic [3:0]  s_axil_wstrb,
  input logic        s_axil_wvalid,
  input logic        s_axil_bready,
  input logic [11:0] s_axil_araddr,
  input logic        s_axil_arvalid,
  input logic        s_axil_rready,
  input logic        busy_i,
  input logic        frame_i,
  input logic        frame_end_i,
  input logic [7:0]  frame_err_i,
  input logic        scan_done_i,
  input logic        vol_wr_i,
  input logic [3:0]  fault_i
);
  logic        awready, wready, bvalid, arready, rvalid;
  logic [1:0]  bresp, rresp;
  logic [31:0] rdata;
  tvr_pkg::cfg_t    cfg;
  tvr_pkg::lut_wr_t lut_wr;
  logic        start, scan, abort, bricks_valid, irq;
  logic [7:0]  cfg_err;
  logic [23:0] watchdog;

  tvr_csr #(.Lanes(2), .HasEventCounters(1'b0)) u_dut (
    .clk_i, .rst_ni,
    .s_axil_awaddr, .s_axil_awvalid, .s_axil_awready(awready),
    .s_axil_wdata, .s_axil_wstrb, .s_axil_wvalid, .s_axil_wready(wready),
    .s_axil_bresp(bresp), .s_axil_bvalid(bvalid), .s_axil_bready,
    .s_axil_araddr, .s_axil_arvalid, .s_axil_arready(arready),
    .s_axil_rdata(rdata), .s_axil_rresp(rresp), .s_axil_rvalid(rvalid), .s_axil_rready,
    .cfg_o(cfg), .lut_wr_o(lut_wr), .start_o(start), .scan_o(scan), .cfg_err_o(cfg_err),
    .abort_o(abort), .watchdog_o(watchdog), .bricks_valid_o(bricks_valid),
    .busy_i, .frame_i, .frame_end_i, .frame_err_i, .scan_done_i, .vol_wr_i, .fault_i,
    .evt_samples_i('0), .evt_leap_i(1'b0), .evt_leap_steps_i('0), .evt_early_term_i(1'b0),
    .evt_bundle_i(1'b0), .evt_stall_req_i(1'b0), .evt_stall_rsp_i(1'b0), .evt_stall_out_i(1'b0),
    .evt_pixel_i(1'b0), .irq_o(irq)
  );

  `TVR_FV_RESET
  `TVR_ASSUME_HOLD(AwHold, s_axil_awvalid, awready, s_axil_awaddr)
  `TVR_ASSUME_HOLD(WHold, s_axil_wvalid, wready, {s_axil_wdata, s_axil_wstrb})
  `TVR_ASSUME_HOLD(ArHold, s_axil_arvalid, arready, s_axil_araddr)


  // Requests taken less responses given.
  logic [1:0]  aw_q, w_q, ar_q;
  logic [11:0] awaddr_q, araddr_q;
  logic        b_seen_q, r_seen_q;  // bvalid / rvalid in the previous cycle
  logic        busy_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      aw_q <= '0;
      w_q  <= '0;
      ar_q <= '0;
      b_seen_q <= 1'b0;
      r_seen_q <= 1'b0;
      busy_q   <= 1'b0;
    end else begin
      aw_q <= aw_q + 2'(s_axil_awvalid && awready) - 2'(bvalid && s_axil_bready);
      w_q  <= w_q + 2'(s_axil_wvalid && wready) - 2'(bvalid && s_axil_bready);
      ar_q <= ar_q + 2'(s_axil_arvalid && arready) - 2'(rvalid && s_axil_rready);
      b_seen_q <= bvalid;
      r_seen_q <= rvalid;
      busy_q   <= busy_i;
    end
  end
  always_ff @(posedge clk_i) begin
    if (s_axil_awvalid && awready) awaddr_q <= s_axil_awaddr;
    if (s_axil_arvalid && arready) araddr_q <= s_axil_araddr;
  end
  `TVR_ASSERT(OneWriteResponse, aw_q == 2'(!awready) + 2'(bvalid) && w_q == 2'(!wready) + 2'(bvalid))
  `TVR_ASSERT(OneReadResponse, ar_q == 2'(rvalid))

  // Nothing a frame uses changes while BUSY.
  `TVR_ASSERT_NEXT(CfgFrozenWhileBusy, busy_i, cfg == $past(cfg) && watchdog == $past(watchdog))

  logic b_new, r_new;  // a response's first cycle
  assign b_new = bvalid && !b_seen_q;
  assign r_new = rvalid && !r_seen_q;
  `TVR_COVER(WriteRefusedBusy, b_new && bresp == 2'b10 && busy_q && awaddr_q == 12'h048)
  `TVR_COVER(WriteUnmapped, b_new && bresp == 2'b10 && awaddr_q == 12'h09C)
  `TVR_COVER(ReadUnmapped, r_new && rresp == 2'b10 && araddr_q == 12'h200)
  `TVR_COVER(ConfigWritten, cfg.bp_w == 16'd3 && !busy_i)
  `TVR_COVER(BothHeld, !awready && !wready && bvalid)

  logic unused;
  assign unused = ^{cfg, lut_wr, start, scan, abort, bricks_valid, irq, cfg_err, rdata, watchdog};
endmodule
