// tvr_raycaster: the ray-casting datapath, from a frame configuration to base-plane pixels:
//   tvr_template_gen -> tvr_ray_dispatch -> tvr_leap_traverser -> tvr_addr_unit (P memory
//   banks) -> tvr_compositor, plus tvr_brick_scan, which shares the address unit and the
//   memory ports to build the brick map (scan_i), and tvr_brick_build, which builds the same map
//   from the volume writes as they arrive (vol_wr_*; bricks_built_o when a load in order has
//   rewritten every brick, or a scan ended with no volume write during it). start_i runs the template generator and the
//   prefix-count build (about Nk + 257 cycles), then the bundles; done_o follows the last
//   pixel. Scan and frame never overlap. HasLeap = 0 builds no brick scan and no brick map
//   (the traverser walks every step, as MODE.leap = 0): scan_i is answered by scan_done_o in the
//   next cycle, nothing is read. Mirrors the base-plane part of tvr::render_frame.
module tvr_raycaster #(
  parameter int unsigned Lanes          = 4,
  parameter bit          HasLeap        = 1'b1,  // 0: no space leaping, no brick scan
  parameter int unsigned BrickLog2      = 3,
  parameter int unsigned MemAddrW       = 24,
  parameter int unsigned MaxOutstanding = 16,
  parameter int unsigned MaxDimLog2     = 8,
  parameter bit          HasShade       = 1'b1,  // 0: no hit positions (tvr_shade is their only reader)
  parameter bit          HasComposite   = 1'b1   // 0: no composite operator in the compositor
) (
  input  logic clk_i,
  input  logic rst_ni,
  input  tvr_pkg::cfg_t    cfg_i,
  input  tvr_pkg::lut_wr_t lut_wr_i,
  input  logic scan_i,
  output logic scan_done_o,
  output logic bricks_built_o,   // pulse: the brick map is the volume's (a clean scan or load)
  // volume writes, observed (the memory is written outside the core)
  input  logic                vol_wr_valid_i,
  input  logic [MemAddrW-1:0] vol_wr_addr_i,
  input  logic [Lanes-1:0]    vol_wr_be_i,
  input  logic [Lanes*8-1:0]  vol_wr_data_i,
  input  logic start_i,
  output logic done_o,
  output logic [Lanes-1:0]          mc_req_valid_o,
  input  logic [Lanes-1:0]          mc_req_ready_i,
  output logic [Lanes*MemAddrW-1:0] mc_req_addr_o,
  input  logic [Lanes-1:0]          mc_rsp_valid_i,
  input  logic [Lanes*8-1:0]        mc_rsp_data_i,
  output logic                      bp_valid_o,
  input  logic                      bp_ready_i,
  output tvr_pkg::bp_pixel_t        bp_pixel_o,
  output logic [$clog2(Lanes+1)-1:0] evt_samples_o,
  output logic       evt_leap_o,
  output logic [8:0] evt_leap_steps_o,
  output logic       evt_early_term_o,
  output logic       evt_bundle_o,
  output logic       evt_stall_req_o,
  output logic       evt_stall_rsp_o,
  output logic       fault_rsp_o,     // a memory response found its FIFO full (tvr_addr_unit)
  output logic       fault_bundle_o   // the compositor ended a bundle the traverser never had
);
  localparam int unsigned BundleW = 19;
  localparam int unsigned BmAddrW = 3 * (MaxDimLog2 - BrickLog2);

  // ---------------------------------------------------------------- sequencing
  logic scan_mode, tg_pending_q, pc_pending_q, frame_q;
  logic tg_done, prep_done, dispatch_start, empty_bp, comp_done;
  assign empty_bp = (cfg_i.bp_w == '0) || (cfg_i.bp_h == '0);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      tg_pending_q <= 1'b0;
      pc_pending_q <= 1'b0;
      frame_q      <= 1'b0;
    end else begin
      if (start_i) begin
        tg_pending_q <= 1'b1;
        pc_pending_q <= 1'b1;
        frame_q      <= 1'b1;
      end else begin
        if (tg_done) tg_pending_q <= 1'b0;
        if (prep_done) pc_pending_q <= 1'b0;
        if (done_o) frame_q <= 1'b0;
      end
    end
  end
  // Both set-up jobs finished this cycle or before.
  assign dispatch_start = frame_q && (tg_pending_q || pc_pending_q) &&
                          (!tg_pending_q || tg_done) && (!pc_pending_q || prep_done);
  assign done_o = (dispatch_start && empty_bp) || comp_done;

  // ---------------------------------------------------------------- template generator
  logic       tpl_we, cross_a_we, cross_b_we;
  logic [7:0] tpl_addr;
  logic [9:0] tpl_a, tpl_b;
  logic [8:0] cross_a_addr, cross_b_addr, cross_data;

  tvr_template_gen u_template_gen (
    .clk_i, .rst_ni, .cfg_i,
    .start_i        (start_i),
    .done_o         (tg_done),
    .tpl_we_o       (tpl_we),
    .tpl_addr_o     (tpl_addr),
    .tpl_a_o        (tpl_a),
    .tpl_b_o        (tpl_b),
    .cross_a_we_o   (cross_a_we),
    .cross_a_addr_o (cross_a_addr),
    .cross_b_we_o   (cross_b_we),
    .cross_b_addr_o (cross_b_addr),
    .cross_data_o   (cross_data)
  );

  // ---------------------------------------------------------------- dispatch
  logic                     bd_valid, bd_ready, bd_last;
  logic signed [11:0]       bd_i_lo, bd_j;
  logic [Lanes-1:0]         bd_alive;

  tvr_ray_dispatch #(.Lanes(Lanes)) u_ray_dispatch (
    .clk_i, .rst_ni, .cfg_i,
    .start_i     (dispatch_start && !empty_bp),
    .out_valid_o (bd_valid),
    .out_ready_i (bd_ready),
    .out_i_lo_o  (bd_i_lo),
    .out_j_o     (bd_j),
    .out_alive_o (bd_alive),
    .out_last_o  (bd_last)
  );

  // ---------------------------------------------------------------- traverser
  logic                 bm_we;
  logic [BmAddrW-1:0]   bm_addr;
  logic [15:0]          bm_data;
  logic [BundleW-1:0]   fb_bundle;
  logic [Lanes-1:0]     fb_done;
  logic [Lanes*8-1:0]   fb_max, fb_min;
  logic                 tr_valid, tr_ready;
  tvr_pkg::ray_beat_t   tr_beat;
  logic [Lanes-1:0]     tr_mask, tr_alive;

  tvr_leap_traverser #(
    .Lanes(Lanes), .HasLeap(HasLeap), .BrickLog2(BrickLog2), .MaxDimLog2(MaxDimLog2),
    .BundleW(BundleW)
  ) u_leap_traverser (
    .clk_i, .rst_ni, .cfg_i, .lut_wr_i,
    .prep_i           (start_i),
    .prep_done_o      (prep_done),
    .tpl_we_i         (tpl_we),
    .tpl_addr_i       (tpl_addr),
    .tpl_a_i          (tpl_a),
    .tpl_b_i          (tpl_b),
    .cross_a_we_i     (cross_a_we),
    .cross_a_addr_i   (cross_a_addr),
    .cross_b_we_i     (cross_b_we),
    .cross_b_addr_i   (cross_b_addr),
    .cross_data_i     (cross_data),
    .bm_we_i          (bm_we),
    .bm_addr_i        (bm_addr),
    .bm_data_i        (bm_data),
    .in_valid_i       (bd_valid),
    .in_ready_o       (bd_ready),
    .in_i_lo_i        (bd_i_lo),
    .in_j_i           (bd_j),
    .in_alive_i       (bd_alive),
    .in_last_i        (bd_last),
    .fb_bundle_i      (fb_bundle),
    .fb_done_i        (fb_done),
    .fb_max_i         (fb_max),
    .fb_min_i         (fb_min),
    .out_valid_o      (tr_valid),
    .out_ready_i      (tr_ready),
    .out_beat_o       (tr_beat),
    .out_mask_o       (tr_mask),
    .out_alive_o      (tr_alive),
    .evt_leap_o       (evt_leap_o),
    .evt_leap_steps_o (evt_leap_steps_o),
    .evt_early_term_o (evt_early_term_o),
    .evt_bundle_o     (evt_bundle_o)
  );

  // ---------------------------------------------------------------- brick scan
  logic               sc_valid, sc_ready, sc_busy;
  tvr_pkg::ray_beat_t sc_beat;
  logic [Lanes-1:0]   sc_mask;
  logic               sc_in_ready;

  // ---------------------------------------------------------------- address unit
  logic               au_in_valid, au_in_ready;
  tvr_pkg::ray_beat_t au_in_beat;
  logic [Lanes-1:0]   au_in_mask, au_in_alive;
  logic               au_out_valid, au_out_ready;
  tvr_pkg::ray_beat_t au_out_beat;
  logic [Lanes-1:0]   au_out_mask, au_out_alive;
  logic [Lanes*8-1:0] au_out_voxels;
  logic [$clog2(Lanes+1)-1:0] au_samples;
  logic               au_stall_req, au_stall_rsp;
  logic               co_ready;

  assign au_in_valid  = scan_mode ? sc_valid : tr_valid;
  assign au_in_beat   = scan_mode ? sc_beat  : tr_beat;
  assign au_in_mask   = scan_mode ? sc_mask  : tr_mask;
  assign au_in_alive  = scan_mode ? '0       : tr_alive;
  assign sc_ready     = scan_mode && au_in_ready;
  assign tr_ready     = !scan_mode && au_in_ready;
  assign au_out_ready = scan_mode ? sc_in_ready : co_ready;

  tvr_addr_unit #(
    .Lanes(Lanes), .MemAddrW(MemAddrW), .MaxOutstanding(MaxOutstanding)
  ) u_addr_unit (
    .clk_i, .rst_ni, .cfg_i,
    .xyz_i           (scan_mode),
    .in_valid_i      (au_in_valid),
    .in_ready_o      (au_in_ready),
    .in_beat_i       (au_in_beat),
    .in_mask_i       (au_in_mask),
    .in_alive_i      (au_in_alive),
    .mc_req_valid_o,
    .mc_req_ready_i,
    .mc_req_addr_o,
    .mc_rsp_valid_i,
    .mc_rsp_data_i,
    .out_valid_o     (au_out_valid),
    .out_ready_i     (au_out_ready),
    .out_beat_o      (au_out_beat),
    .out_mask_o      (au_out_mask),
    .out_alive_o     (au_out_alive),
    .out_voxels_o    (au_out_voxels),
    .evt_samples_o   (au_samples),
    .evt_stall_req_o (au_stall_req),
    .evt_stall_rsp_o (au_stall_rsp),
    .fault_rsp_o
  );
  assign evt_samples_o   = scan_mode ? '0 : au_samples;
  assign evt_stall_req_o = !scan_mode && au_stall_req;
  assign evt_stall_rsp_o = !scan_mode && au_stall_rsp;

  if (HasLeap) begin : g_leap
    logic scan_mode_q;   // a brick scan owns the address unit
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) scan_mode_q <= 1'b0;
      else if (scan_i) scan_mode_q <= 1'b1;
      else if (scan_done_o) scan_mode_q <= 1'b0;
    end
    assign scan_mode = scan_mode_q;

    logic               sc_bm_we, bb_bm_we, bb_built, scan_clean_q;
    logic [BmAddrW-1:0] sc_bm_addr, bb_bm_addr;
    logic [15:0]        sc_bm_data, bb_bm_data;

    tvr_brick_scan #(
      .Lanes(Lanes), .BrickLog2(BrickLog2), .MaxDimLog2(MaxDimLog2)
    ) u_brick_scan (
      .clk_i, .rst_ni, .cfg_i,
      .start_i     (scan_i),
      .done_o      (scan_done_o),
      .busy_o      (sc_busy),
      .out_valid_o (sc_valid),
      .out_ready_i (sc_ready),
      .out_beat_o  (sc_beat),
      .out_mask_o  (sc_mask),
      .in_valid_i  (scan_mode && au_out_valid),
      .in_ready_o  (sc_in_ready),
      .in_beat_i   (au_out_beat),
      .in_mask_i   (au_out_mask),
      .in_voxels_i (au_out_voxels),
      .bm_we_o     (sc_bm_we),
      .bm_addr_o   (sc_bm_addr),
      .bm_data_o   (sc_bm_data)
    );

    tvr_brick_build #(
      .Lanes(Lanes), .BrickLog2(BrickLog2), .MaxDimLog2(MaxDimLog2), .MemAddrW(MemAddrW)
    ) u_brick_build (
      .clk_i, .rst_ni, .cfg_i,
      .wr_valid_i (vol_wr_valid_i),
      .wr_addr_i  (vol_wr_addr_i),
      .wr_be_i    (vol_wr_be_i),
      .wr_data_i  (vol_wr_data_i),
      .bm_we_o    (bb_bm_we),
      .bm_addr_o  (bb_bm_addr),
      .bm_data_o  (bb_bm_data),
      .built_o    (bb_built)
    );

    // The writes win a collision: a volume write during a scan leaves its result unclean.
    assign bm_we   = bb_bm_we || sc_bm_we;
    assign bm_addr = bb_bm_we ? bb_bm_addr : sc_bm_addr;
    assign bm_data = bb_bm_we ? bb_bm_data : sc_bm_data;

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) scan_clean_q <= 1'b0;
      else if (scan_i) scan_clean_q <= !vol_wr_valid_i;
      else if (vol_wr_valid_i) scan_clean_q <= 1'b0;
    end
    assign bricks_built_o = bb_built || (scan_done_o && scan_clean_q && !vol_wr_valid_i);
  end else begin : g_no_leap
    // No brick map to build: a scan request is done in the next cycle.
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) scan_done_o <= 1'b0;
      else         scan_done_o <= scan_i;
    end
    assign scan_mode   = 1'b0;
    assign sc_valid    = 1'b0;
    assign sc_beat     = '0;
    assign sc_mask     = '0;
    assign sc_in_ready = 1'b0;
    assign sc_busy     = 1'b0;
    assign bm_we       = 1'b0;
    assign bm_addr     = '0;
    assign bm_data     = '0;
    assign bricks_built_o = 1'b0;
    logic unused_vol_wr;
    assign unused_vol_wr = ^{vol_wr_valid_i, vol_wr_addr_i, vol_wr_be_i, vol_wr_data_i};
  end

  // ---------------------------------------------------------------- compositor
  tvr_compositor #(
    .Lanes(Lanes), .BundleW(BundleW), .MaxDimLog2(MaxDimLog2), .HasHitPos(HasShade),
    .HasComposite(HasComposite)
  ) u_compositor (
    .clk_i, .rst_ni, .cfg_i, .lut_wr_i,
    .frame_start_i (start_i),
    .in_valid_i    (!scan_mode && au_out_valid),
    .in_ready_o    (co_ready),
    .in_beat_i     (au_out_beat),
    .in_mask_i     (au_out_mask),
    .in_alive_i    (au_out_alive),
    .in_voxels_i   (au_out_voxels),
    .fb_bundle_o   (fb_bundle),
    .fb_done_o     (fb_done),
    .fb_max_o      (fb_max),
    .fb_min_o      (fb_min),
    .bp_valid_o,
    .bp_ready_i,
    .bp_pixel_o,
    .frame_done_o  (comp_done)
  );

  // Bundles in the traverser and compositor: one per dispatch, less one per END beat the
  // compositor takes. An END with none in flight, or one left when the frame is done, is a
  // fault.
  localparam int unsigned BundleCntW = BundleW + 1;
  logic [BundleCntW-1:0] bundles_q, bundles_d;
  logic                  bundle_in, bundle_out;
  assign bundle_in  = bd_valid && bd_ready;
  assign bundle_out = !scan_mode && au_out_valid && co_ready && au_out_beat.kind == tvr_pkg::BeatEnd;
  assign bundles_d  = bundles_q + BundleCntW'(bundle_in) - BundleCntW'(bundle_out);
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) bundles_q <= '0;
    else if (start_i) bundles_q <= '0;
    else bundles_q <= bundles_d;
  end
  assign fault_bundle_o = (bundle_out && !bundle_in && bundles_q == '0) || (comp_done && bundles_d != '0);
  `TVR_ASSERT(BundlesMatch, !fault_bundle_o)

  logic unused;
  assign unused = ^{cfg_i, sc_busy, sc_ready};
endmodule
