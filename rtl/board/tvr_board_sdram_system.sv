// tvr_board_sdram_system: the ULX3S system without its PLL and pads: the UART bridge, the
//   unchanged core (tvr_top), the volume in SDRAM read through the brick cache, a double
//   frame buffer and the DVI transmitter. tvr_board_ulx3s_dvi.sv puts the clocks and pins around
//   it; tb/tvr_sim_ulx3s.cpp simulates it whole (the SDRAM model on its pins, tb/tmds.h on
//   its TMDS lanes).
//   Clocks: clk_i (core, SDRAM controller, cache, UART; ClkPeriodPs), clk_pixel_i (25 MHz)
//   and clk_shift_i (5 x, phase aligned with clk_pixel_i); a reset per domain (synchronised).
//   Volume: the memory image of `tvr board-image` (bricks of 8^3 voxels contiguous, x fastest
//   inside, numbered as tvr_vol_geometry says) loaded by the bridge's 'V' command at SDRAM
//   byte addresses (index = byte address), one masked burst per byte (tvr_sdram_byte_writer);
//   every write forgets the cache. The core's brick map comes from CTRL.SCAN after the load
//   (the core reads the whole volume once through the cache).
//   Core requests: tvr_vol_addr_map (word -> brick, word in line), tvr_brick_cache (32
//   lines), tvr_sdram_arbiter (client 0: brick fills, client 1: the loader), tvr_sdram_ctrl.
//   Pixels: tvr_frame_buffer (the core's stream, never read back over the UART: the bridge's
//   'P' command is not served here, the host polls STATUS).
//   Twin: board_image() in ref/src/host/board_image.cpp writes the layout this reads.
module tvr_board_sdram_system #(
  parameter int unsigned Lanes       = 4,
  parameter int unsigned MaxBpW      = 256,
  parameter int unsigned MaxBpH      = 256,
  parameter int unsigned MaxDimLog2  = 8,
  parameter int unsigned FbW         = 256,    // largest viewport shown
  parameter int unsigned FbH         = 256,
  parameter int unsigned CacheIndexW = 5,      // 2^CacheIndexW bricks in the cache
  parameter int unsigned ClkPeriodPs = 48000,  // clk_i, for the SDRAM timings
  parameter int unsigned CasLatency  = 2,
  parameter int unsigned ClksPerBit  = 21,     // clk_i / baud
  parameter bit          Ecp5        = 1'b0,   // ODDRX1F TMDS outputs (else a model)
  localparam int unsigned LaneW      = $clog2(Lanes),
  localparam int unsigned MemAddrW   = 3 * MaxDimLog2 - LaneW
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        clk_pixel_i,
  input  logic        clk_shift_i,
  input  logic        rst_pixel_ni,
  input  logic        uart_rx_i,
  output logic        uart_tx_o,
  output logic [3:0]  tmds_o,          // {clock, red, green, blue}
  output logic        sdram_cke_o,
  output logic        sdram_cs_n_o,
  output logic        sdram_ras_n_o,
  output logic        sdram_cas_n_o,
  output logic        sdram_we_n_o,
  output logic [1:0]  sdram_ba_o,
  output logic [12:0] sdram_a_o,
  output logic [1:0]  sdram_dqm_o,
  output logic [15:0] sdram_dq_o,
  output logic        sdram_dq_oe_o,
  input  logic [15:0] sdram_dq_i,
  output logic        irq_o,           // STATUS.DONE
  output logic        frame_o,         // one clk_i cycle per frame handed to the display
  output logic        fill_o,          // one clk_i cycle per brick fetched from SDRAM
  output logic        sdram_ready_o,   // the SDRAM init is over
  output logic        error_o,         // sticky: a lost volume byte or a viewport too big
  output logic [Lanes-1:0] mem_take_o  // the core's volume requests taken this cycle (counted by the simulation)
);
  localparam int unsigned BrickW = 3 * MaxDimLog2 - 9;
  localparam int unsigned WordW  = 9 - LaneW;

  // ---- UART and bridge ----
  logic       rx_valid, rx_err, tx_valid, tx_ready;
  logic [7:0] rx_data, tx_data;
  tvr_uart_rx #(.ClksPerBit(ClksPerBit)) u_uart_rx (
    .clk_i, .rst_ni, .rx_i(uart_rx_i), .valid_o(rx_valid), .data_o(rx_data), .frame_err_o(rx_err)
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
  logic        bridge_px_tready, fb_swap;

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
    .px_tvalid_i(1'b0), .px_tready_o(bridge_px_tready), .px_tdata_i(48'd0), .px_tuser_i(1'b0), .px_tlast_i(1'b0)
  );

  // ---- geometry from the core's registers ----
  logic [MaxDimLog2:0] sy, ny, nbx, nby;
  logic [4*MaxDimLog2-2*LaneW:0] m_sy;
  logic [3*MaxDimLog2:0] m_ny;
  logic [10:0] out_w, out_h;
  logic        geom_ready;
  tvr_vol_geometry #(.Lanes(Lanes), .MaxDimLog2(MaxDimLog2)) u_geometry (
    .clk_i, .rst_ni, .aw_take_i(awvalid && awready), .awaddr_i(awaddr),
    .w_take_i(wvalid && wready), .wdata_i(wdata), .sy_o(sy), .ny_o(ny), .m_sy_o(m_sy),
    .m_ny_o(m_ny), .nbx_o(nbx), .nby_o(nby), .out_w_o(out_w), .out_h_o(out_h),
    .ready_o(geom_ready)
  );

  // ---- the core ----
  logic [Lanes-1:0]          mem_req_valid, mem_req_ready, mem_rsp_valid;
  logic [Lanes*MemAddrW-1:0] mem_req_addr;
  logic [Lanes*8-1:0]        mem_rsp_data;

  tvr_top #(
    .Lanes(Lanes), .MemAddrW(MemAddrW), .MaxBpW(MaxBpW), .MaxBpH(MaxBpH),
    .MaxDimLog2(MaxDimLog2)
  ) u_core (
    .clk_i, .rst_ni,
    .s_axil_awaddr(awaddr), .s_axil_awvalid(awvalid), .s_axil_awready(awready),
    .s_axil_wdata(wdata), .s_axil_wstrb(wstrb), .s_axil_wvalid(wvalid), .s_axil_wready(wready),
    .s_axil_bresp(bresp), .s_axil_bvalid(bvalid), .s_axil_bready(bready),
    .s_axil_araddr(araddr), .s_axil_arvalid(arvalid), .s_axil_arready(arready),
    .s_axil_rdata(rdata), .s_axil_rresp(rresp), .s_axil_rvalid(rvalid), .s_axil_rready(rready),
    .mem_req_valid_o(mem_req_valid), .mem_req_ready_i(mem_req_ready),
    .mem_req_addr_o(mem_req_addr), .mem_rsp_valid_i(mem_rsp_valid), .mem_rsp_data_i(mem_rsp_data),
    .vol_wr_valid_i(1'b0), .vol_wr_addr_i('0), .vol_wr_be_i('0), .vol_wr_data_i('0),
    .px_tvalid_o(px_tvalid), .px_tready_i(px_tready), .px_tdata_o(px_tdata),
    .px_tuser_o(px_tuser), .px_tlast_o(px_tlast),
    .irq_o
  );

  // ---- volume requests: word -> brick, then the cache ----
  logic [Lanes-1:0]        c_valid, c_ready;
  logic [Lanes*BrickW-1:0] c_brick;
  logic [Lanes*WordW-1:0]  c_word;
  tvr_vol_addr_map #(.Lanes(Lanes), .MaxDimLog2(MaxDimLog2), .MemAddrW(MemAddrW)) u_addr_map (
    .clk_i, .rst_ni, .sy_i(sy), .ny_i(ny), .m_sy_i(m_sy), .m_ny_i(m_ny), .nbx_i(nbx),
    .nby_i(nby), .req_valid_i(mem_req_valid), .req_ready_o(mem_req_ready),
    .req_addr_i(mem_req_addr), .out_valid_o(c_valid), .out_ready_i(c_ready),
    .out_brick_o(c_brick), .out_word_o(c_word)
  );

  // Client 0: brick fills (reads); client 1: the volume loader (writes).
  logic [1:0]  cl_valid, cl_ready, cl_wdata_ready, cl_rdata_valid;
  logic [20:0] fill_addr, load_addr;
  logic [5:0]  fill_len;
  logic [15:0] load_wdata, rdata_sd;
  logic [1:0]  load_wmask;
  logic        load_overflow, load_busy;

  tvr_brick_cache #(.Lanes(Lanes), .IndexW(CacheIndexW), .BrickW(BrickW)) u_cache (
    .clk_i, .rst_ni, .invalidate_i(vol_wr_valid), .fill_base_i(21'd0),
    .req_valid_i(c_valid), .req_ready_o(c_ready), .req_brick_i(c_brick), .req_word_i(c_word),
    .rsp_valid_o(mem_rsp_valid), .rsp_data_o(mem_rsp_data),
    .sd_req_valid_o(cl_valid[0]), .sd_req_ready_i(cl_ready[0]), .sd_req_addr_o(fill_addr),
    .sd_req_len_o(fill_len), .sd_rdata_valid_i(cl_rdata_valid[0]), .sd_rdata_i(rdata_sd),
    .fill_o
  );

  tvr_sdram_byte_writer u_loader (
    .clk_i, .rst_ni, .wr_valid_i(vol_wr_valid), .wr_addr_i(vol_wr_index[24:0]),
    .wr_data_i(vol_wr_data), .overflow_o(load_overflow), .busy_o(load_busy),
    .sd_req_valid_o(cl_valid[1]), .sd_req_ready_i(cl_ready[1]), .sd_req_addr_o(load_addr),
    .sd_wdata_o(load_wdata), .sd_wmask_o(load_wmask), .sd_wdata_ready_i(cl_wdata_ready[1])
  );

  logic        sd_valid, sd_ready, sd_write, sd_wdata_ready, sd_rdata_valid;
  logic [20:0] sd_addr;
  logic [5:0]  sd_len;
  logic [15:0] sd_wdata, sd_rdata;
  logic [1:0]  sd_wmask;
  tvr_sdram_arbiter #(.Clients(2)) u_arbiter (
    .clk_i, .rst_ni, .req_valid_i(cl_valid), .req_ready_o(cl_ready), .req_write_i(2'b10),
    .req_addr_i({load_addr, fill_addr}), .req_len_i({6'd0, fill_len}),
    .wdata_i({load_wdata, 16'd0}), .wmask_i({load_wmask, 2'b00}),
    .wdata_ready_o(cl_wdata_ready), .rdata_valid_o(cl_rdata_valid), .rdata_o(rdata_sd),
    .sd_req_valid_o(sd_valid), .sd_req_ready_i(sd_ready), .sd_req_write_o(sd_write),
    .sd_req_addr_o(sd_addr), .sd_req_len_o(sd_len), .sd_wdata_o(sd_wdata),
    .sd_wmask_o(sd_wmask), .sd_wdata_ready_i(sd_wdata_ready), .sd_rdata_valid_i(sd_rdata_valid),
    .sd_rdata_i(sd_rdata)
  );

  tvr_sdram_ctrl #(.ClkPeriodPs(ClkPeriodPs), .CasLatency(CasLatency)) u_sdram (
    .clk_i, .rst_ni, .init_done_o(sdram_ready_o), .req_valid_i(sd_valid),
    .req_ready_o(sd_ready), .req_write_i(sd_write), .req_addr_i(sd_addr), .req_len_i(sd_len),
    .wdata_i(sd_wdata), .wmask_i(sd_wmask), .wdata_ready_o(sd_wdata_ready),
    .rdata_valid_o(sd_rdata_valid), .rdata_o(sd_rdata), .sdram_cke_o, .sdram_cs_n_o,
    .sdram_ras_n_o, .sdram_cas_n_o, .sdram_we_n_o, .sdram_ba_o, .sdram_a_o, .sdram_dqm_o,
    .sdram_dq_o, .sdram_dq_oe_o, .sdram_dq_i
  );

  // ---- frame buffer and DVI ----
  logic [9:0]  px_x, px_y;
  logic        px_de, dvi_frame, fb_too_big;
  logic [23:0] px_rgb;
  tvr_frame_buffer #(.MaxW(FbW), .MaxH(FbH)) u_fb (
    .clk_core_i(clk_i), .rst_core_ni(rst_ni), .out_w_i(out_w), .out_h_i(out_h),
    .px_tvalid_i(px_tvalid), .px_tready_o(px_tready), .px_tdata_i(px_tdata),
    .px_tuser_i(px_tuser), .frames_o(frame_o), .too_big_o(fb_too_big),
    .clk_pixel_i, .rst_pixel_ni, .px_x_i(px_x), .px_y_i(px_y), .px_de_i(px_de),
    .px_rgb_o(px_rgb), .swap_o(fb_swap)
  );
  tvr_dvi_out #(.PixelLatency(2), .Ecp5(Ecp5)) u_dvi (
    .clk_pixel_i, .clk_shift_i, .rst_ni(rst_pixel_ni), .px_x_o(px_x), .px_y_o(px_y),
    .px_de_o(px_de), .frame_o(dvi_frame), .px_rgb_i(px_rgb), .tmds_o
  );

  assign error_o = load_overflow || fb_too_big;
  assign mem_take_o = mem_req_valid & mem_req_ready;

  logic unused;
  assign unused = ^{px_tlast, vol_wr_index[31:25], geom_ready, load_busy, dvi_frame,
                   bridge_px_tready, fb_swap, cl_wdata_ready[0], cl_rdata_valid[1]};
endmodule
