// tvr_compositor: the five ray operators for the P lanes of a bundle (ref/README.md section 7):
//   firsthit, average, mip, minip, composite (front to back, early termination), fed in order
//   of s with SAMPLE and LEAP beats from tvr_addr_unit. Each lane has its own copy of the TF
//   (256 x 32, written from the TF LUT writes, read synchronously: block RAM).
//   Input stages: the beat, masks and voxels are registered while the TF entries are read,
//   then again with the entries; the lane update then uses the registered entries (composite: A and done at once, the
//   colour term (w * q(c)) >> 8 one cycle later from the registered w). An END beat moves the
//   lane state into an output bank and clears the lanes; the bank serialises the alive lanes
//   (0 .. live-1), one per cycle, into the pixel pipeline while the next bundle composites:
//   M bank mux -> F1 X*255, gray, depth -> F2 to8 rounding, rgba -> tvr_div_pipe (average:
//   mean88 = num / count, 16 / DivStageBits stages) -> output register (bp_valid_o, bp_pixel_o).
//   Latency: the first pixel of a bundle is at bp_valid_o 8 cycles after its END enters the
//   lane update (4 divider stages); then one pixel per cycle. valid/ready: every stage holds
//   while the output stalls.
//   Throughput: one beat per cycle; END waits only while the bank still has pixels to send.
//   fb_*: lane state of bundle number fb_bundle_o for tvr_leap_traverser (it follows the beats
//   accepted at in_* by three cycles; ref/README.md section 5 allows stale feedback).
//   frame_done_o pulses the cycle after the frame's last pixel is accepted at bp_*.
//   MaxDimLog2 sizes the lane state and the pixel pipeline (steps, coordinates, counts);
//   HasHitPos = 0 (a build without shading) keeps no hit position: hit_a/b/k read 0.
//   HasComposite = 0 builds no composite operator (no TF copies, colour or opacity state;
//   tvr_csr refuses the mode with error 8); the other four operators are unchanged.
//   Mirrors tvr::Compositor in ref/.
module tvr_compositor #(
  parameter int unsigned Lanes   = 4,
  parameter int unsigned BundleW = 19,
  parameter int unsigned DivStageBits = 4,  // divider iterations per stage (tvr_div_pipe)
  parameter int unsigned MaxDimLog2   = 8,  // volume dims up to 2^MaxDimLog2: sizes the lane state
  parameter bit          HasHitPos    = 1'b1, // 0: hit_a/b/k are not kept and read 0 (no shading)
  parameter bit          HasComposite = 1'b1  // 0: no composite operator (MODE composite: error 8)
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  tvr_pkg::cfg_t        cfg_i,
  input  tvr_pkg::lut_wr_t     lut_wr_i,
  input  logic                 frame_start_i,
  // beats with voxels
  input  logic                 in_valid_i,
  output logic                 in_ready_o,
  input  tvr_pkg::ray_beat_t   in_beat_i,
  input  logic [Lanes-1:0]     in_mask_i,
  input  logic [Lanes-1:0]     in_alive_i,
  input  logic [Lanes*8-1:0]   in_voxels_i,
  // feedback to the traverser
  output logic [BundleW-1:0]   fb_bundle_o,
  output logic [Lanes-1:0]     fb_done_o,
  output logic [Lanes*8-1:0]   fb_max_o,
  output logic [Lanes*8-1:0]   fb_min_o,
  // base-plane pixels
  output logic                 bp_valid_o,
  input  logic                 bp_ready_i,
  output tvr_pkg::bp_pixel_t   bp_pixel_o,
  output logic                 frame_done_o     // pulse: last pixel of the frame accepted
);
  localparam int unsigned IdxW = (Lanes > 1) ? $clog2(Lanes) : 1;
  // Field widths from the largest volume: a step, a coordinate (PosW) and a sample count
  // (CntW) fit since dims <= 2^MaxDimLog2; a sum of counts 8-bit voxels fits SumW.
  localparam int unsigned PosW = MaxDimLog2 + 1;   // 9 at MaxDimLog2 = 8
  localparam int unsigned CntW = MaxDimLog2 + 1;
  localparam int unsigned SumW = MaxDimLog2 + 8;

  // One lane's state, LaneW bits, fields MSB first: done, seen, hit, value[8], max[8], min[8],
  // sum[SumW], count[CntW], acc_a/r/g/b[17 each], depth[PosW], hit_a/b/k[PosW each].
  localparam int unsigned LaneW = 3 + 24 + SumW + CntW + 68 + 4 * PosW;   // 156 at 8
  // The state at bundle start: all zero but min = 255.
  localparam logic [LaneW-1:0] LaneReset = {3'b000, 8'd0, 8'd0, 8'd255, SumW'(0), CntW'(0),
                                             68'd0, (4 * PosW)'(0)};

  function automatic logic [8:0] q8(input logic [7:0] x);
    q8 = {1'b0, x} + {8'd0, x[7]};
  endfunction

  logic [Lanes*LaneW-1:0] lane_q, lane_d;
  logic [Lanes*LaneW-1:0] lane_cur;    // lane_q with the pending composite colour added
  logic [Lanes*32-1:0]    tf_e;        // each lane's TF entry at s0's voxel (registered)
  logic [BundleW-1:0]     bundle_q;

  // ---------------------------------------------------------------- input stages
  // r holds one beat while its TF entries are read (block RAM, registered read); s0 holds it
  // with the entries registered again (the RAM's slow output stays off the lane update), and
  // the lane update takes it unless it is an END and the output bank is still busy.
  logic                  r_valid_q, r_ready, r_fire;
  tvr_pkg::ray_beat_t    r_beat_q;
  logic [Lanes-1:0]      r_mask_q, r_alive_q;
  logic [Lanes*8-1:0]    r_voxels_q;
  logic [Lanes*32-1:0]   tf_rd;       // each lane's TF entry at r's voxel
  logic                  s0_valid_q;
  tvr_pkg::ray_beat_t    s0_beat_q;
  logic [Lanes-1:0]      s0_mask_q, s0_alive_q;
  logic [Lanes*8-1:0]    s0_voxels_q;
  logic is_sample, is_leap, is_end;
  assign is_sample = s0_beat_q.kind == tvr_pkg::BeatSample;
  assign is_leap   = s0_beat_q.kind == tvr_pkg::BeatLeap;
  assign is_end    = s0_beat_q.kind == tvr_pkg::BeatEnd;

  logic out_busy_q, in_fire, s0_fire, s0_ready;
  assign s0_fire    = s0_valid_q && !(is_end && out_busy_q);
  assign s0_ready   = !s0_valid_q || s0_fire;
  assign r_ready    = !r_valid_q || s0_ready;
  assign r_fire     = r_valid_q && s0_ready;
  assign in_ready_o = r_ready;
  assign in_fire    = in_valid_i && in_ready_o;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      r_valid_q  <= 1'b0;
      s0_valid_q <= 1'b0;
    end else begin
      if (r_ready) r_valid_q <= in_valid_i;
      if (s0_ready) s0_valid_q <= r_valid_q;
    end
  end
  always_ff @(posedge clk_i) begin
    if (in_fire) begin
      r_beat_q   <= in_beat_i;
      r_mask_q   <= in_mask_i;
      r_alive_q  <= in_alive_i;
      r_voxels_q <= in_voxels_i;
    end
    if (r_fire) begin
      s0_beat_q   <= r_beat_q;
      s0_mask_q   <= r_mask_q;
      s0_alive_q  <= r_alive_q;
      s0_voxels_q <= r_voxels_q;
      tf_e        <= tf_rd;
    end
  end

  // ---------------------------------------------------------------- TF copies
  // Registered read with enable in_fire: the entry stays with its beat while r holds.
  logic tf_we;
  assign tf_we = lut_wr_i.we && lut_wr_i.sel == tvr_pkg::LutTf && lut_wr_i.idx[9:8] == 2'd0;
  if (HasComposite) begin : g_tf_copies
    for (genvar l = 0; l < Lanes; l++) begin : g_tf
      logic [31:0] tf_q [256];
      logic [31:0] tf_rd_q;
      always_ff @(posedge clk_i) begin
        if (tf_we) tf_q[lut_wr_i.idx[7:0]] <= lut_wr_i.data;
      end
      always_ff @(posedge clk_i) begin
        if (in_fire) tf_rd_q <= tf_q[in_voxels_i[l*8 +: 8]];
      end
      assign tf_rd[l*32 +: 32] = tf_rd_q;
    end
  end else begin : g_no_tf
    assign tf_rd = '0;
    logic unused_tf_we;
    assign unused_tf_we = tf_we;
  end

  // ---------------------------------------------------------------- lane update
  for (genvar l = 0; l < Lanes; l++) begin : g_lane
    logic c_done;
    logic c_seen;
    logic c_hit;
    logic [7:0] c_value;
    logic [7:0] c_max;
    logic [7:0] c_min;
    logic [SumW-1:0] c_sum;
    logic [CntW-1:0] c_count;
    logic [16:0] c_acc_a;
    logic [16:0] c_acc_r;
    logic [16:0] c_acc_g;
    logic [16:0] c_acc_b;
    logic [PosW-1:0] c_depth;
    logic [PosW-1:0] c_hit_a;
    logic [PosW-1:0] c_hit_b;
    logic [PosW-1:0] c_hit_k;
    logic n_done;
    logic n_seen;
    logic n_hit;
    logic [7:0] n_value;
    logic [7:0] n_max;
    logic [7:0] n_min;
    logic [SumW-1:0] n_sum;
    logic [CntW-1:0] n_count;
    logic [16:0] n_acc_a;
    logic [16:0] n_acc_r;
    logic [16:0] n_acc_g;
    logic [16:0] n_acc_b;
    logic [PosW-1:0] n_depth;
    logic [PosW-1:0] n_hit_a;
    logic [PosW-1:0] n_hit_b;
    logic [PosW-1:0] n_hit_k;
    logic [7:0]  v, alpha;
    logic [31:0] e;
    logic [16:0] t, w, cr, cg, cb, acc_a_next;
    logic [16:0] f_acc_r, f_acc_g, f_acc_b;
    logic        set_pos;
    assign {c_done, c_seen, c_hit, c_value, c_max, c_min, c_sum, c_count, c_acc_a, c_acc_r, c_acc_g, c_acc_b, c_depth, c_hit_a, c_hit_b, c_hit_k} = lane_q[l*LaneW +: LaneW];
    assign v     = s0_voxels_q[l*8 +: 8];
    assign e     = tf_e[l*32 +: 32];
    assign alpha = e[31:24];
    assign t     = 17'h10000 - c_acc_a;
    // products <= 2^24: T, w <= 2^16 and q <= 2^8
    assign w  = 17'(({8'd0, t} * {16'd0, q8(alpha)}) >> 8);
    assign acc_a_next = c_acc_a + w;

    // Composite colour one cycle late: a sample's w and TF colour are registered and
    // C_c += (w * q(c)) >> 8 is added in the next cycle (A and done are needed at once, C not).
    // f_acc_*: C with that pending term, the lane's true colour.
    logic        pend_d, pend_q;
    logic [16:0] pend_w_q;
    logic [23:0] pend_rgb_q;
    assign pend_d = HasComposite && s0_fire && is_sample && s0_mask_q[l] && !c_done &&
                    cfg_i.mode == tvr_pkg::ModeComposite;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) pend_q <= 1'b0;
      else pend_q <= pend_d && !frame_start_i;
    end
    always_ff @(posedge clk_i) begin
      if (pend_d) begin
        pend_w_q   <= w;
        pend_rgb_q <= e[23:0];
      end
    end
    assign cr = 17'(({8'd0, pend_w_q} * {16'd0, q8(pend_rgb_q[7:0])}) >> 8);
    assign cg = 17'(({8'd0, pend_w_q} * {16'd0, q8(pend_rgb_q[15:8])}) >> 8);
    assign cb = 17'(({8'd0, pend_w_q} * {16'd0, q8(pend_rgb_q[23:16])}) >> 8);
    assign f_acc_r = pend_q ? c_acc_r + cr : c_acc_r;
    assign f_acc_g = pend_q ? c_acc_g + cg : c_acc_g;
    assign f_acc_b = pend_q ? c_acc_b + cb : c_acc_b;
    assign lane_cur[l*LaneW +: LaneW] = {c_done, c_seen, c_hit, c_value, c_max, c_min, c_sum,
                                         c_count, c_acc_a, f_acc_r, f_acc_g, f_acc_b, c_depth,
                                         c_hit_a, c_hit_b, c_hit_k};

    always_comb begin
      {n_done, n_seen, n_hit, n_value, n_max, n_min, n_sum, n_count, n_acc_a, n_acc_r, n_acc_g, n_acc_b, n_depth, n_hit_a, n_hit_b, n_hit_k} = {c_done, c_seen, c_hit, c_value, c_max, c_min, c_sum, c_count, c_acc_a, c_acc_r, c_acc_g, c_acc_b, c_depth, c_hit_a, c_hit_b, c_hit_k};
      n_acc_r = f_acc_r;
      n_acc_g = f_acc_g;
      n_acc_b = f_acc_b;
      set_pos = 1'b0;
      if (s0_fire && is_sample && s0_mask_q[l] && !c_done) begin
        unique case (cfg_i.mode)
          tvr_pkg::ModeFirstHit: if (v >= cfg_i.threshold) begin
            n_value = v;
            n_done  = 1'b1;
            set_pos  = 1'b1;
          end
          tvr_pkg::ModeAverage: begin
            n_sum   = c_sum + SumW'(v);
            n_count = c_count + CntW'(1);
          end
          tvr_pkg::ModeMip: if (v > c_max) begin
            n_max  = v;
            set_pos = 1'b1;
          end
          tvr_pkg::ModeMinIp: begin
            n_seen = 1'b1;
            if (v < c_min) begin
              n_min  = v;
              set_pos = 1'b1;
            end
          end
          tvr_pkg::ModeComposite: if (HasComposite) begin
            set_pos  = (alpha != 8'd0) && !c_hit;
            n_acc_a = acc_a_next;
            if (acc_a_next >= cfg_i.opacity_limit) n_done = 1'b1;
          end
          default: ;
        endcase
        if (set_pos) begin
          n_hit   = 1'b1;
          n_depth = PosW'(s0_beat_q.s);
          n_hit_a = PosW'(s0_beat_q.a + $signed(11'(l)));
          n_hit_b = PosW'(s0_beat_q.b);
          n_hit_k = PosW'(s0_beat_q.k);
        end
      end else if (s0_fire && is_leap && s0_mask_q[l] && !c_done) begin
        if (cfg_i.mode == tvr_pkg::ModeAverage) n_count = c_count + CntW'(s0_beat_q.n);
        if (cfg_i.mode == tvr_pkg::ModeMinIp)   n_seen  = 1'b1;
      end
      if (s0_fire && is_end)
        {n_done, n_seen, n_hit, n_value, n_max, n_min, n_sum, n_count, n_acc_a, n_acc_r, n_acc_g, n_acc_b, n_depth, n_hit_a, n_hit_b, n_hit_k} = LaneReset;
      if (!HasHitPos) {n_hit_a, n_hit_b, n_hit_k} = '0;   // constant: no flip-flops
      if (!HasComposite) {n_acc_a, n_acc_r, n_acc_g, n_acc_b} = '0;
    end
    assign lane_d[l*LaneW +: LaneW] = {n_done, n_seen, n_hit, n_value, n_max, n_min, n_sum, n_count, n_acc_a, n_acc_r, n_acc_g, n_acc_b, n_depth, n_hit_a, n_hit_b, n_hit_k};
    assign fb_done_o[l]       = c_done;
    assign fb_max_o[l*8 +: 8] = c_max;
    assign fb_min_o[l*8 +: 8] = c_min;
  end
  assign fb_bundle_o = bundle_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      bundle_q <= '0;
      lane_q   <= {Lanes{LaneReset}};
    end else begin
      if (frame_start_i) bundle_q <= '0;
      else if (s0_fire && is_end) bundle_q <= bundle_q + 1'b1;
      lane_q <= frame_start_i ? {Lanes{LaneReset}} : lane_d;
    end
  end

  // ---------------------------------------------------------------- output bank
  logic [Lanes*LaneW-1:0] bank_q;
  logic [Lanes-1:0] bank_alive_q;
  logic             bank_last_q;
  logic [IdxW-1:0]  idx_q;

  // Pixel pipeline: all stages before the divider move while the divider takes a pixel
  // (pre_adv); the output register moves while it is empty or accepted (out_adv).
  logic pre_adv, out_adv, bank_emit, bank_last_pixel;
  assign bank_emit       = out_busy_q && pre_adv;
  assign bank_last_pixel = (32'(idx_q) == Lanes - 1) || !bank_alive_q[IdxW'(32'(idx_q) + 1)];

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      out_busy_q   <= 1'b0;
      idx_q        <= '0;
      bank_alive_q <= '0;
      bank_last_q  <= 1'b0;
    end else begin
      if (s0_fire && is_end) begin
        out_busy_q   <= 1'b1;
        idx_q        <= '0;
        bank_alive_q <= s0_alive_q;
        bank_last_q  <= s0_beat_q.last;
      end else if (bank_emit) begin
        if (bank_last_pixel) out_busy_q <= 1'b0;
        idx_q <= idx_q + 1'b1;
      end
    end
  end
  always_ff @(posedge clk_i) begin
    if (s0_fire && is_end) begin
      bank_q <= lane_cur;
    end
  end

  // ---- stage M: the bank's lane idx_q (P:1 mux), and whether it is the frame's last pixel.
  logic m_valid_q, m_last_q;
  logic m_done;
  logic m_seen;
  logic m_hit;
  logic [7:0] m_value;
  logic [7:0] m_max;
  logic [7:0] m_min;
  logic [SumW-1:0] m_sum;
  logic [CntW-1:0] m_count;
  logic [16:0] m_acc_a;
  logic [16:0] m_acc_r;
  logic [16:0] m_acc_g;
  logic [16:0] m_acc_b;
  logic [PosW-1:0] m_depth;
  logic [PosW-1:0] m_hit_a;
  logic [PosW-1:0] m_hit_b;
  logic [PosW-1:0] m_hit_k;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) m_valid_q <= 1'b0;
    else if (pre_adv) m_valid_q <= out_busy_q;
  end
  always_ff @(posedge clk_i) begin
    if (bank_emit) begin
      m_last_q <= bank_last_q && bank_last_pixel;
      {m_done, m_seen, m_hit, m_value, m_max, m_min, m_sum, m_count, m_acc_a, m_acc_r, m_acc_g,
       m_acc_b, m_depth, m_hit_a, m_hit_b, m_hit_k} <= bank_q[32'(idx_q)*LaneW +: LaneW];
    end
  end

  // ---- stage F1: X * 255 of the four composite channels, gray of the non-average modes,
  // depth, and the average's num = sum*256 + count/2 (count/2 < 256: a concatenation).
  logic        f1_valid_q, f1_last_q;
  logic [8:0]  f1_y_a, f1_y_r, f1_y_g, f1_y_b;   // (X * 255)[23:15]; X * 255 < 2^24
  logic [7:0]  f1_gray;
  logic        f1_nohit;                         // depth 16'hFFFF
  logic [PosW-1:0] f1_depth, f1_hit_a, f1_hit_b, f1_hit_k;
  logic [SumW+7:0] f1_num;
  logic [CntW-1:0] f1_den;

  function automatic logic [24:0] times255(input logic [16:0] x);
    times255 = {x, 8'd0} - {8'd0, x};
  endfunction
  logic [24:0] m_y_a, m_y_r, m_y_g, m_y_b;
  assign m_y_a = times255(m_acc_a);
  assign m_y_r = times255(m_acc_r);
  assign m_y_g = times255(m_acc_g);
  assign m_y_b = times255(m_acc_b);

  logic [7:0] m_gray;
  always_comb begin
    unique case (cfg_i.mode)
      tvr_pkg::ModeFirstHit: m_gray = m_value;
      tvr_pkg::ModeMip:      m_gray = m_max;
      tvr_pkg::ModeMinIp:    m_gray = m_seen ? m_min : 8'd0;
      default:               m_gray = 8'd0;
    endcase
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) f1_valid_q <= 1'b0;
    else if (pre_adv) f1_valid_q <= m_valid_q;
  end
  always_ff @(posedge clk_i) begin
    if (pre_adv && m_valid_q) begin
      f1_last_q <= m_last_q;
      f1_y_a    <= m_y_a[23:15];
      f1_y_r    <= m_y_r[23:15];
      f1_y_g    <= m_y_g[23:15];
      f1_y_b    <= m_y_b[23:15];
      f1_gray   <= m_gray;
      f1_nohit  <= !m_hit || cfg_i.mode == tvr_pkg::ModeAverage;
      f1_depth  <= m_depth;
      f1_hit_a  <= m_hit_a;
      f1_hit_b  <= m_hit_b;
      f1_hit_k  <= m_hit_k;
      f1_num    <= {m_sum, 8'(m_count[CntW-1:1])};
      f1_den    <= m_count;
    end
  end

  // ---- stage F2: to8(X) = min(255, (X*255 + 32768) >> 16) (the min is implied: < 255.5),
  // rgba of every mode but average (its gray comes out of the divider).
  function automatic logic [7:0] round8(input logic [8:0] y_hi);   // y_hi = y[23:15]
    round8 = 8'(({1'b0, y_hi} + 10'd1) >> 1);   // (y + 32768) >> 16, y_hi <= 510
  endfunction

  // The pixel as it travels to the output register: {hit_a, hit_b, hit_k, last, nohit, depth,
  // rgba} (the hit fields only with HasHitPos); depth is 16'hFFFF when nohit, else the step.
  localparam int unsigned CoreTagW = 2 + PosW + 32;
  localparam int unsigned TagW     = CoreTagW + (HasHitPos ? 3 * PosW : 0);
  logic            f2_valid_q;
  logic [TagW-1:0] f2_tag_q;
  logic [SumW+7:0] f2_num_q;
  logic [CntW-1:0] f2_den_q;
  logic [31:0]     f1_rgba;
  assign f1_rgba = (HasComposite && cfg_i.mode == tvr_pkg::ModeComposite) ?
                   {round8(f1_y_a), round8(f1_y_b), round8(f1_y_g), round8(f1_y_r)} :
                   {8'd255, f1_gray, f1_gray, f1_gray};
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) f2_valid_q <= 1'b0;
    else if (pre_adv) f2_valid_q <= f1_valid_q;
  end
  always_ff @(posedge clk_i) begin
    if (pre_adv && f1_valid_q) begin
      f2_tag_q <= TagW'({f1_hit_a, f1_hit_b, f1_hit_k, f1_last_q, f1_nohit, f1_depth, f1_rgba});
      f2_num_q <= f1_num;
      f2_den_q <= f1_den;
    end
  end

  // ---- divider: mean88 = num / count (num < count * 2^16, count 0 -> 0); the pixel rides
  // along as the tag.
  logic              dv_valid, dv_last, dv_nohit;
  logic [15:0]       dv_mean88;
  logic [PosW-1:0]   dv_depth, dv_hit_a, dv_hit_b, dv_hit_k;
  logic [31:0]       dv_rgba;
  logic [TagW-1:0]   dv_tag;
  assign {dv_last, dv_nohit, dv_depth, dv_rgba} = dv_tag[CoreTagW-1:0];
  if (HasHitPos) begin : g_hit_tag
    assign {dv_hit_a, dv_hit_b, dv_hit_k} = dv_tag[TagW-1:CoreTagW];
  end else begin : g_no_hit_tag
    assign {dv_hit_a, dv_hit_b, dv_hit_k} = '0;
  end
  tvr_div_pipe #(
    .NumW(SumW + 8), .DenW(CntW), .QuotW(16), .StageBits(DivStageBits), .TagW(TagW)
  ) u_div (
    .clk_i, .rst_ni,
    .in_valid_i  (f2_valid_q),
    .in_ready_o  (pre_adv),
    .num_i       (f2_num_q),
    .den_i       (f2_den_q),
    .tag_i       (f2_tag_q),
    .out_valid_o (dv_valid),
    .out_ready_i (out_adv),
    .quot_o      (dv_mean88),
    .tag_o       (dv_tag)
  );

  // ---- output register: average's value = (mean88 + 128) >> 8 (mean88 <= 65280: < 256).
  logic out_last_q;
  logic [31:0]       out_rgba_q;
  logic [15:0]       out_depth_q;
  logic [3*PosW-1:0] out_hit_q;
  // Without HasHitPos the hit fields are constant 0 and no stage keeps them.
  assign bp_pixel_o.rgba  = out_rgba_q;
  assign bp_pixel_o.depth = out_depth_q;
  assign bp_pixel_o.hit_a = HasHitPos ? 9'(out_hit_q[2*PosW +: PosW]) : 9'd0;
  assign bp_pixel_o.hit_b = HasHitPos ? 9'(out_hit_q[PosW +: PosW]) : 9'd0;
  assign bp_pixel_o.hit_k = HasHitPos ? 9'(out_hit_q[0 +: PosW]) : 9'd0;
  logic [8:0] dv_round;
  assign dv_round = dv_mean88[15:7] + 9'd1;
  assign out_adv  = !bp_valid_o || bp_ready_i;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      bp_valid_o   <= 1'b0;
      frame_done_o <= 1'b0;
    end else begin
      if (out_adv) bp_valid_o <= dv_valid;
      frame_done_o <= bp_valid_o && bp_ready_i && out_last_q;
    end
  end
  always_ff @(posedge clk_i) begin
    if (out_adv && dv_valid) begin
      out_last_q  <= dv_last;
      out_rgba_q  <= (cfg_i.mode == tvr_pkg::ModeAverage) ?
                     {8'd255, dv_round[8:1], dv_round[8:1], dv_round[8:1]} : dv_rgba;
      out_depth_q <= dv_nohit ? 16'hFFFF : 16'(dv_depth);
      out_hit_q   <= {dv_hit_a, dv_hit_b, dv_hit_k};
    end
  end

  logic unused;
  assign unused = ^{cfg_i, lut_wr_i, m_done, m_y_a[24], m_y_a[14:0], m_y_r[24], m_y_r[14:0],
                    m_y_g[24], m_y_g[14:0], m_y_b[24], m_y_b[14:0], dv_mean88[6:0], dv_round[0],
                    out_hit_q};
endmodule
