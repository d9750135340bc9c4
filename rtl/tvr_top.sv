// tvr_top: the tvr volume-rendering core. AXI4-Lite registers (tvr_csr), P banked volume
//   memory ports shared by the stages through tvr_mem_arbiter, and the pixel stream out.
//   Sequencing of one START:
//     configuration error      -> DONE + ERROR with the code, at once (no stage runs)
//     OP = slice               -> tvr_slice -> pixel stream
//     render, leap, no bricks  -> tvr_raycaster brick scan first, then the render below
//     render                   -> tvr_raycaster -> tvr_shade -> tvr_warp -> pixel stream
//   DONE when the last pixel of the frame has been accepted on the stream.
//   Abort: CTRL.ABORT, or the watchdog (WATCHDOG cycles without an answer from the memory while
//   reads are in flight or stalled), ends a frame or scan from any state:
//     StAbort  no new memory requests; a request the memory is stalling waits to be accepted
//     StDrain  the datapath (every stage, the stream's skid) held in reset while the reads in
//              flight come back and are dropped; then DONE + ERROR (9 abort, 10 watchdog)
//   The stream stops within 2 cycles of StDrain (a frame cut short, as by a reset); DONE comes
//   once the memory has answered what it was asked. A memory that answers nothing for another
//   WATCHDOG cycles in StAbort or StDrain (16M cycles when WATCHDOG is 0) is given up on: the
//   arbiter is reset (its requests are forgotten) and the frame ends. The configuration, the
//   LUTs and the brick map survive; the next START renders as after a reset. The brick map is
//   built from the volume writes (vol_wr_*) as they arrive; CTRL.SCAN alone rebuilds it by
//   reading the volume (BUSY, no DONE), for a memory written without showing the core. Memory clients by priority: shade, raycaster, slice.
//   HasShade / HasSlice = 0 leave tvr_shade (base-plane pixels go straight to the warp) or
//   tvr_slice out of the build; HasLeap = 0 leaves space leaping (brick map, brick scan) out
//   of tvr_raycaster, HasBilinear = 0 the bilinear filter out of tvr_warp, HasComposite = 0
//   the composite operator out of the compositor. A frame that needs a left-out part fails
//   with error 8 (FEATURES says which parts are built). HasEventCounters = 0 keeps only
//   CNT_CYCLES and CNT_PIXELS. Without slices tvr_warp drives the pixel stream directly; with
//   them a skid register after the OP mux does. Twin in ref/: tvr::render_frame (ref/include/tvr/renderer.h).
module tvr_top #(
  parameter int unsigned Lanes          = 4,    // P: 1, 2, 4, 8
  parameter int unsigned BrickLog2      = 3,
  parameter int unsigned MemAddrW       = 24,   // per-bank word address
  parameter int unsigned MaxBpW         = 512,
  parameter int unsigned MaxBpH         = 512,
  parameter int unsigned MaxOutstanding = 32,   // memory requests in flight per bank (shade, slice)
  parameter int unsigned RayOutstanding = 256,  // the ray caster's, in block RAM: hides latency <= RayOutstanding - 3
  parameter int unsigned MaxDimLog2     = 8,    // volume dims up to 2^MaxDimLog2 (brick map size)
  parameter bit          HasShade       = 1'b1, // normals, smoothing, Phong (tvr_shade)
  parameter bit          HasSlice       = 1'b1, // oblique slices (tvr_slice)
  parameter bit          HasLeap        = 1'b1, // space leaping (tvr_raycaster)
  parameter bit          HasBilinear    = 1'b1, // bilinear warp (tvr_warp)
  parameter bit          HasEventCounters = 1'b1, // the event counters (tvr_csr)
  parameter bit          HasComposite   = 1'b1  // the composite operator (tvr_compositor)
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  // AXI4-Lite slave
  input  logic [11:0] s_axil_awaddr,
  input  logic        s_axil_awvalid,
  output logic        s_axil_awready,
  input  logic [31:0] s_axil_wdata,
  input  logic [3:0]  s_axil_wstrb,
  input  logic        s_axil_wvalid,
  output logic        s_axil_wready,
  output logic [1:0]  s_axil_bresp,
  output logic        s_axil_bvalid,
  input  logic        s_axil_bready,
  input  logic [11:0] s_axil_araddr,
  input  logic        s_axil_arvalid,
  output logic        s_axil_arready,
  output logic [31:0] s_axil_rdata,
  output logic [1:0]  s_axil_rresp,
  output logic        s_axil_rvalid,
  input  logic        s_axil_rready,
  // volume memory, P banks
  output logic [Lanes-1:0]          mem_req_valid_o,
  input  logic [Lanes-1:0]          mem_req_ready_i,
  output logic [Lanes*MemAddrW-1:0] mem_req_addr_o,
  input  logic [Lanes-1:0]          mem_rsp_valid_i,
  input  logic [Lanes*8-1:0]        mem_rsp_data_i,
  // volume writes, observed (whoever fills the volume memory shows the core its writes, which
  // build the brick map; flat order word 0.. and banks 0.. inside a word: tvr_brick_build)
  input  logic                      vol_wr_valid_i,
  input  logic [MemAddrW-1:0]       vol_wr_addr_i,
  input  logic [Lanes-1:0]          vol_wr_be_i,
  input  logic [Lanes*8-1:0]        vol_wr_data_i,
  // pixel stream: tdata = {depth16, a, b, g, r}, tuser = first pixel, tlast = end of line
  output logic        px_tvalid_o,
  input  logic        px_tready_i,
  output logic [47:0] px_tdata_o,
  output logic        px_tuser_o,
  output logic        px_tlast_o,
  output logic        irq_o
);

  // Parameters the datapath cannot serve, refused at elaboration: P must be a power of two
  // (banks by x mod P), fit PARAMS[3:0], and not exceed the brick edge (the P voxels of one
  // beat along x, and of one volume word, lie in one brick).
  if ((Lanes & (Lanes - 1)) != 0 || Lanes == 0 || Lanes > 15) begin : g_bad_lanes
    $error("tvr_top: Lanes must be 1, 2, 4 or 8");
  end
  if (Lanes > (1 << BrickLog2)) begin : g_bad_brick
    $error("tvr_top: Lanes must not exceed the brick edge 2^BrickLog2");
  end
  if (MaxDimLog2 > 8 || MaxDimLog2 <= BrickLog2) begin : g_bad_dims
    $error("tvr_top: MaxDimLog2 must be above BrickLog2 and at most 8 (VOL_DIMS fields)");
  end

  localparam int unsigned Clients  = 3;
  localparam int unsigned ClShade  = 0;
  localparam int unsigned ClRay    = 1;
  localparam int unsigned ClSlice  = 2;
  localparam int unsigned ArbDepth = RayOutstanding + MaxOutstanding;  // ray caster + shade or slice

  // ---------------------------------------------------------------- registers
  tvr_pkg::cfg_t    cfg;
  tvr_pkg::lut_wr_t lut_wr;
  logic       csr_start, csr_scan, csr_abort, bricks_valid;
  logic [23:0] watchdog;
  logic [3:0] faults;  // pulses: response FIFO full, response without id, bundle count, watchdog
  logic [7:0] cfg_err;
  logic       busy, frame, frame_end, scan_done, bricks_built;
  logic [7:0] frame_err;
  logic [$clog2(Lanes+1)-1:0] evt_samples;
  logic       evt_leap, evt_early_term, evt_bundle, evt_stall_req, evt_stall_rsp;
  logic [8:0] evt_leap_steps;

  tvr_csr #(
    .Lanes    (Lanes),
    .BrickLog2(BrickLog2),
    .MaxBpW   (MaxBpW),
    .MaxBpH   (MaxBpH),
    .MaxDimLog2(MaxDimLog2),
    .HasShade (HasShade),
    .HasSlice (HasSlice),
    .HasLeap  (HasLeap),
    .HasBilinear(HasBilinear),
    .HasEventCounters(HasEventCounters),
    .HasComposite(HasComposite)
  ) u_csr (
    .clk_i,
    .rst_ni,
    .s_axil_awaddr, .s_axil_awvalid, .s_axil_awready,
    .s_axil_wdata, .s_axil_wstrb, .s_axil_wvalid, .s_axil_wready,
    .s_axil_bresp, .s_axil_bvalid, .s_axil_bready,
    .s_axil_araddr, .s_axil_arvalid, .s_axil_arready,
    .s_axil_rdata, .s_axil_rresp, .s_axil_rvalid, .s_axil_rready,
    .cfg_o           (cfg),
    .lut_wr_o        (lut_wr),
    .start_o         (csr_start),
    .scan_o          (csr_scan),
    .cfg_err_o       (cfg_err),
    .abort_o         (csr_abort),
    .watchdog_o      (watchdog),
    .fault_i         (faults),
    .bricks_valid_o  (bricks_valid),
    .busy_i          (busy),
    .frame_i         (frame),
    .frame_end_i     (frame_end),
    .frame_err_i     (frame_err),
    .scan_done_i     (bricks_built),
    .vol_wr_i        (vol_wr_valid_i),
    .evt_samples_i   (evt_samples),
    .evt_leap_i      (evt_leap),
    .evt_leap_steps_i(evt_leap_steps),
    .evt_early_term_i(evt_early_term),
    .evt_bundle_i    (evt_bundle),
    .evt_stall_req_i (evt_stall_req),
    .evt_stall_rsp_i (evt_stall_rsp),
    .evt_stall_out_i (px_tvalid_o && !px_tready_i),
    .evt_pixel_i     (px_tvalid_o && px_tready_i),
    .irq_o
  );

  // ---------------------------------------------------------------- sequencer
  typedef enum logic [2:0] {
    StIdle     = 3'd0,
    StFail     = 3'd1,  // one cycle: report the configuration error
    StScanOnly = 3'd2,  // CTRL.SCAN
    StScan     = 3'd3,  // brick scan before a leaping render
    StRender   = 3'd4,
    StSlice    = 3'd5,
    StAbort    = 3'd6,  // abort: no new requests, the stalled one accepted
    StDrain    = 3'd7   // abort: datapath in reset, reads in flight return
  } state_e;

  state_e     state_q, state_d;
  logic [7:0] err_q, err_d;
  logic       rc_scan_q, rc_scan_d, render_start_q, render_start_d, slice_start_q, slice_start_d;
  logic       rc_done_seen_q, out_done_seen_q;
  logic       rc_done, warp_done, slice_done, out_idle;
  logic       arb_holding, arb_idle, wd_trip, forget_d, forget_q, dp_reset_q;
  logic       running;  // a frame or scan that an abort can end
  assign running = state_q == StScanOnly || state_q == StScan || state_q == StRender ||
                   state_q == StSlice;

  always_comb begin
    state_d        = state_q;
    err_d          = err_q;
    rc_scan_d      = 1'b0;
    render_start_d = 1'b0;
    slice_start_d  = 1'b0;
    frame_end      = 1'b0;
    forget_d       = 1'b0;
    unique case (state_q)
      StIdle: begin
        if (csr_start) begin
          err_d = cfg_err;
          if (cfg_err != tvr_pkg::ErrNone) begin
            state_d = StFail;
          end else if (cfg.op_slice) begin
            slice_start_d = 1'b1;
            state_d       = StSlice;
          end else if (cfg.leap && !bricks_valid) begin
            rc_scan_d = 1'b1;
            state_d   = StScan;
          end else begin
            render_start_d = 1'b1;
            state_d        = StRender;
          end
        end else if (csr_scan) begin
          if (!HasLeap || cfg_err == tvr_pkg::ErrVolume) begin  // no brick map to build, or bad strides
            err_d   = HasLeap ? tvr_pkg::ErrVolume : tvr_pkg::ErrFeature;
            state_d = StFail;
          end else begin
            rc_scan_d = 1'b1;
            state_d   = StScanOnly;
          end
        end
      end
      StFail: begin
        frame_end = 1'b1;
        state_d   = StIdle;
      end
      StScanOnly: begin
        if (scan_done) state_d = StIdle;
      end
      StScan: begin
        if (scan_done) begin
          render_start_d = 1'b1;
          state_d        = StRender;
        end
      end
      StRender: begin
        if ((rc_done_seen_q || rc_done) && (out_done_seen_q || warp_done) && out_idle) begin
          frame_end = 1'b1;
          state_d   = StIdle;
        end
      end
      StSlice: begin
        if ((out_done_seen_q || slice_done) && out_idle) begin
          frame_end = 1'b1;
          state_d   = StIdle;
        end
      end
      StAbort: begin
        if (!arb_holding) begin
          state_d = StDrain;
        end else if (wd_trip) begin
          forget_d = 1'b1;
          state_d  = StDrain;
        end
      end
      StDrain: begin
        if (arb_idle) begin
          frame_end = 1'b1;
          state_d   = StIdle;
        end else if (wd_trip) begin
          forget_d = 1'b1;
        end
      end
      default: state_d = StIdle;
    endcase
    if (running && (csr_abort || wd_trip)) begin
      err_d          = wd_trip ? tvr_pkg::ErrWatchdog : tvr_pkg::ErrAbort;
      state_d        = StAbort;
      frame_end      = 1'b0;
      render_start_d = 1'b0;
      slice_start_d  = 1'b0;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q         <= StIdle;
      err_q           <= tvr_pkg::ErrNone;
      rc_scan_q       <= 1'b0;
      render_start_q  <= 1'b0;
      slice_start_q   <= 1'b0;
      rc_done_seen_q  <= 1'b0;
      out_done_seen_q <= 1'b0;
      forget_q        <= 1'b0;
      dp_reset_q      <= 1'b0;
    end else begin
      state_q        <= state_d;
      forget_q       <= forget_d;
      dp_reset_q     <= state_d == StDrain;
      err_q          <= err_d;
      rc_scan_q      <= rc_scan_d;
      render_start_q <= render_start_d;
      slice_start_q  <= slice_start_d;
      if (render_start_d || slice_start_d) begin
        rc_done_seen_q  <= 1'b0;
        out_done_seen_q <= 1'b0;
      end else begin
        if (rc_done) rc_done_seen_q <= 1'b1;
        if (warp_done || slice_done) out_done_seen_q <= 1'b1;
      end
    end
  end

  assign busy      = state_q != StIdle;
  assign frame     = state_q != StIdle && state_q != StScanOnly;
  assign frame_err = err_q;

  // The datapath's reset (the core's, or an abort's StDrain) and the arbiter's (the core's, or
  // a drain given up on); both from flip-flops, so they never glitch.
  logic dp_rst_n, arb_rst_n;
  assign dp_rst_n  = rst_ni && !dp_reset_q;
  assign arb_rst_n = rst_ni && !forget_q;

  // ---------------------------------------------------------------- watchdog
  // Cycles without an answer while reads are in flight or stalled (a memory that takes
  // requests but answers none counts too); in StAbort / StDrain with WATCHDOG 0 the limit is
  // 2^24 - 1.
  logic [23:0] wd_q, wd_limit;
  logic        mem_progress;
  assign mem_progress = |mem_rsp_valid_i;
  assign wd_limit     = (watchdog == 24'd0 && !running) ? 24'hFF_FFFF : watchdog;
  assign wd_trip      = busy && !arb_idle && !mem_progress && wd_limit != 24'd0 &&
                        wd_q == wd_limit - 24'd1;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) wd_q <= '0;
    else if (!busy || arb_idle || mem_progress || wd_trip) wd_q <= '0;
    else wd_q <= wd_q + 24'd1;
  end

  // ---------------------------------------------------------------- memory clients
  logic fault_rsp_ray, fault_rsp_shade, fault_rsp_slice, fault_id, fault_bundle;
  assign faults = {wd_trip, fault_bundle, fault_id, fault_rsp_ray || fault_rsp_shade || fault_rsp_slice};
  logic [Clients*Lanes-1:0]          cl_req_valid, cl_req_ready, cl_rsp_valid;
  logic [Clients*Lanes*MemAddrW-1:0] cl_req_addr;
  logic [Lanes*8-1:0]                cl_rsp_data;

  tvr_mem_arbiter #(
    .Clients(Clients),
    .Banks  (Lanes),
    .AddrW  (MemAddrW),
    .Depth  (ArbDepth)
  ) u_mem_arbiter (
    .clk_i,
    .rst_ni         (arb_rst_n),
    .cl_req_valid_i (cl_req_valid),
    .cl_req_ready_o (cl_req_ready),
    .cl_req_addr_i  (cl_req_addr),
    .cl_rsp_valid_o (cl_rsp_valid),
    .cl_rsp_data_o  (cl_rsp_data),
    .mem_req_valid_o,
    .mem_req_ready_i,
    .mem_req_addr_o,
    .mem_rsp_valid_i,
    .mem_rsp_data_i,
    .drain_i        (state_q == StAbort || state_q == StDrain),
    .holding_o      (arb_holding),
    .idle_o         (arb_idle),
    .fault_id_o     (fault_id)
  );

  // ---------------------------------------------------------------- ray caster
  logic               bp_valid, bp_ready;
  tvr_pkg::bp_pixel_t bp_pixel;

  tvr_raycaster #(
    .Lanes         (Lanes),
    .BrickLog2     (BrickLog2),
    .MemAddrW      (MemAddrW),
    .MaxOutstanding(RayOutstanding),
    .MaxDimLog2    (MaxDimLog2),
    .HasLeap       (HasLeap),
    .HasShade      (HasShade),
    .HasComposite  (HasComposite)
  ) u_raycaster (
    .clk_i,
    .rst_ni          (dp_rst_n),
    .cfg_i           (cfg),
    .lut_wr_i        (lut_wr),
    .scan_i          (rc_scan_q),
    .scan_done_o     (scan_done),
    .bricks_built_o  (bricks_built),
    .vol_wr_valid_i,
    .vol_wr_addr_i,
    .vol_wr_be_i,
    .vol_wr_data_i,
    .start_i         (render_start_q),
    .done_o          (rc_done),
    .mc_req_valid_o  (cl_req_valid[ClRay*Lanes +: Lanes]),
    .mc_req_ready_i  (cl_req_ready[ClRay*Lanes +: Lanes]),
    .mc_req_addr_o   (cl_req_addr[ClRay*Lanes*MemAddrW +: Lanes*MemAddrW]),
    .mc_rsp_valid_i  (cl_rsp_valid[ClRay*Lanes +: Lanes]),
    .mc_rsp_data_i   (cl_rsp_data),
    .bp_valid_o      (bp_valid),
    .bp_ready_i      (bp_ready),
    .bp_pixel_o      (bp_pixel),
    .evt_samples_o   (evt_samples),
    .evt_leap_o      (evt_leap),
    .evt_leap_steps_o(evt_leap_steps),
    .evt_early_term_o(evt_early_term),
    .evt_bundle_o    (evt_bundle),
    .evt_stall_req_o (evt_stall_req),
    .evt_stall_rsp_o (evt_stall_rsp),
    .fault_rsp_o     (fault_rsp_ray),
    .fault_bundle_o  (fault_bundle)
  );

  // ---------------------------------------------------------------- shading
  logic               sh_valid, sh_ready;
  tvr_pkg::bp_pixel_t sh_pixel;

  if (HasShade) begin : g_shade
    tvr_shade #(
      .Lanes         (Lanes),
      .MemAddrW      (MemAddrW),
      .MaxBpW        (MaxBpW),
      .MaxOutstanding(MaxOutstanding)
    ) u_shade (
      .clk_i,
      .rst_ni        (dp_rst_n),
      .cfg_i         (cfg),
      .lut_wr_i      (lut_wr),
      .start_i       (render_start_q),
      .in_valid_i    (bp_valid),
      .in_ready_o    (bp_ready),
      .in_pixel_i    (bp_pixel),
      .out_valid_o   (sh_valid),
      .out_ready_i   (sh_ready),
      .out_pixel_o   (sh_pixel),
      .mc_req_valid_o(cl_req_valid[ClShade*Lanes +: Lanes]),
      .mc_req_ready_i(cl_req_ready[ClShade*Lanes +: Lanes]),
      .mc_req_addr_o (cl_req_addr[ClShade*Lanes*MemAddrW +: Lanes*MemAddrW]),
      .mc_rsp_valid_i(cl_rsp_valid[ClShade*Lanes +: Lanes]),
      .mc_rsp_data_i (cl_rsp_data),
      .fault_rsp_o   (fault_rsp_shade)
    );
  end else begin : g_no_shade
    assign sh_valid = bp_valid;
    assign sh_pixel = bp_pixel;
    assign bp_ready = sh_ready;
    assign fault_rsp_shade = 1'b0;
    assign cl_req_valid[ClShade*Lanes +: Lanes]                   = '0;
    assign cl_req_addr[ClShade*Lanes*MemAddrW +: Lanes*MemAddrW] = '0;
    logic unused_shade;
    assign unused_shade = ^{cl_req_ready[ClShade*Lanes +: Lanes], cl_rsp_valid[ClShade*Lanes +: Lanes]};
  end

  // ---------------------------------------------------------------- warp
  logic        wp_valid, wp_ready, wp_sof, wp_eol;
  logic [47:0] wp_data;

  tvr_warp #(
    .MaxBpW(MaxBpW),
    .MaxBpH(MaxBpH),
    .HasBilinear(HasBilinear)
  ) u_warp (
    .clk_i,
    .rst_ni          (dp_rst_n),
    .cfg_i     (cfg),
    .start_i   (render_start_q),
    .in_valid_i(sh_valid),
    .in_ready_o(sh_ready),
    .in_pixel_i(sh_pixel),
    .px_valid_o(wp_valid),
    .px_ready_i(wp_ready),
    .px_data_o (wp_data),
    .px_sof_o  (wp_sof),
    .px_eol_o  (wp_eol),
    .done_o    (warp_done)
  );

  // ---------------------------------------------------------------- slice
  logic        sl_valid, sl_ready, sl_sof, sl_eol;
  logic [47:0] sl_data;

  if (HasSlice) begin : g_slice
    tvr_slice #(
      .Lanes         (Lanes),
      .MemAddrW      (MemAddrW),
      .MaxOutstanding(MaxOutstanding)
    ) u_slice (
      .clk_i,
      .rst_ni        (dp_rst_n),
      .cfg_i         (cfg),
      .start_i       (slice_start_q),
      .mc_req_valid_o(cl_req_valid[ClSlice*Lanes +: Lanes]),
      .mc_req_ready_i(cl_req_ready[ClSlice*Lanes +: Lanes]),
      .mc_req_addr_o (cl_req_addr[ClSlice*Lanes*MemAddrW +: Lanes*MemAddrW]),
      .mc_rsp_valid_i(cl_rsp_valid[ClSlice*Lanes +: Lanes]),
      .mc_rsp_data_i (cl_rsp_data),
      .px_valid_o    (sl_valid),
      .px_ready_i    (sl_ready),
      .px_data_o     (sl_data),
      .px_sof_o      (sl_sof),
      .px_eol_o      (sl_eol),
      .done_o        (slice_done),
      .fault_rsp_o   (fault_rsp_slice)
    );
  end else begin : g_no_slice
    assign sl_valid   = 1'b0;
    assign sl_data    = '0;
    assign sl_sof     = 1'b0;
    assign sl_eol     = 1'b0;
    assign slice_done = 1'b0;
    assign fault_rsp_slice = 1'b0;
    assign cl_req_valid[ClSlice*Lanes +: Lanes]                   = '0;
    assign cl_req_addr[ClSlice*Lanes*MemAddrW +: Lanes*MemAddrW] = '0;
    logic unused_slice;
    assign unused_slice = ^{slice_start_q, sl_ready, cl_req_ready[ClSlice*Lanes +: Lanes],
                            cl_rsp_valid[ClSlice*Lanes +: Lanes]};
  end

  // ---------------------------------------------------------------- pixel stream out
  logic        out_in_valid;
  logic [49:0] out_data;

  if (HasSlice) begin : g_out_skid
    // The stage of the current OP feeds a skid register in front of the port.
    logic        out_in_ready;
    logic [49:0] out_in_data;
    assign out_in_valid = cfg.op_slice ? sl_valid : wp_valid;
    assign out_in_data  = cfg.op_slice ? {sl_eol, sl_sof, sl_data} : {wp_eol, wp_sof, wp_data};
    assign wp_ready     = out_in_ready && !cfg.op_slice;
    assign sl_ready     = out_in_ready && cfg.op_slice;

    tvr_skid #(
      .Width(50)
    ) u_out_skid (
      .clk_i,
      .rst_ni        (dp_rst_n),
      .in_valid_i (out_in_valid),
      .in_ready_o (out_in_ready),
      .in_data_i  (out_in_data),
      .out_valid_o(px_tvalid_o),
      .out_ready_i(px_tready_i),
      .out_data_o (out_data)
    );
  end else begin : g_out_direct
    // Only the warp drives the stream; its last stage holds the pixel while the port waits.
    assign out_in_valid = 1'b0;
    assign px_tvalid_o  = wp_valid;
    assign out_data     = {wp_eol, wp_sof, wp_data};
    assign wp_ready     = px_tready_i;
    assign sl_ready     = 1'b0;
    logic unused_slice_out;
    assign unused_slice_out = ^{sl_valid, sl_data, sl_sof, sl_eol};
  end

  assign px_tdata_o = out_data[47:0];
  assign px_tuser_o = out_data[48];
  assign px_tlast_o = out_data[49];
  // The skid register is empty and the stage has nothing more: the last pixel was accepted.
  assign out_idle   = !px_tvalid_o && !out_in_valid;

endmodule
