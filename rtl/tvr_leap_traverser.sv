// tvr_leap_traverser: walks each bundle of P rays along the ray template, leaping empty bricks
//   (ref/README.md sections 4-5). Holds the template RAMs tpl_a/tpl_b (Steps x 10), the crossing
//   tables cross_a/cross_b (Steps + 1 x 9, written by tvr_template_gen; Steps = 2^MaxDimLog2,
//   the longest ray), the brick map (written by
//   tvr_brick_scan, read synchronously) and the prefix count pc[257] of TF alpha > 0 (built by
//   prep_i from the alpha bits of the TF LUT writes, 257 cycles).
//   in : bundle (i_lo, j, alive lanes, last) from tvr_ray_dispatch, valid/ready
//   out: SAMPLE / LEAP / END beats (tvr_pkg::ray_beat_t + lane mask + alive lanes) through a
//        skid register to tvr_addr_unit.
//   Structure (all stages valid/ready, one item per cycle):
//     set-up    the next bundle's interval [s_start, s_end) from four crossing reads, while the
//               current bundle walks;
//     generator one segment per cycle: a brick run (every lane inside, leaping on: steps s ..
//               s_next-1 up to the next brick boundary), a single step, or the bundle's END;
//               the brick map is read (both bricks) as the segment is registered;
//     check     the data-only part of "empty" (firsthit, average, composite via pc[]);
//     walker    per segment: a LEAP beat (1 cycle), its SAMPLE beats (1 per cycle), or END.
//   So a leap over one brick costs 1 cycle, a walk 1 cycle per step, a bundle 1 cycle (END)
//   on top, set-up hidden. When the feedback says every lane is done the walker ends the
//   bundle at once and the segments already made for it are dropped in the same cycle.
//   fb_*: the compositor's lane state (done, running max / min) for bundle number fb_bundle_i;
//   used only when it is this bundle, and only to stop or leap less (section 5).
//   Mirrors tvr::LeapTraverser in ref/.
module tvr_leap_traverser #(
  parameter int unsigned Lanes      = 4,
  parameter int unsigned BrickLog2  = 3,
  parameter int unsigned MaxDimLog2 = 8,
  parameter int unsigned BundleW    = 19,
  localparam int unsigned BrickW    = MaxDimLog2 - BrickLog2,   // bits per brick coordinate
  localparam int unsigned BmAddrW   = 3 * BrickW
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  tvr_pkg::cfg_t        cfg_i,
  input  tvr_pkg::lut_wr_t     lut_wr_i,
  input  logic                 prep_i,         // frame start: build pc, restart bundle count
  output logic                 prep_done_o,    // pulse
  // table writes
  input  logic                 tpl_we_i,
  input  logic [7:0]           tpl_addr_i,
  input  logic [9:0]           tpl_a_i,
  input  logic [9:0]           tpl_b_i,
  input  logic                 cross_a_we_i,
  input  logic [8:0]           cross_a_addr_i,
  input  logic                 cross_b_we_i,
  input  logic [8:0]           cross_b_addr_i,
  input  logic [8:0]           cross_data_i,
  input  logic                 bm_we_i,
  input  logic [BmAddrW-1:0]   bm_addr_i,
  input  logic [15:0]          bm_data_i,      // {max, min}
  // bundles
  input  logic                 in_valid_i,
  output logic                 in_ready_o,
  input  logic signed [11:0]   in_i_lo_i,
  input  logic signed [11:0]   in_j_i,
  input  logic [Lanes-1:0]     in_alive_i,
  input  logic                 in_last_i,
  // compositor feedback
  input  logic [BundleW-1:0]   fb_bundle_i,
  input  logic [Lanes-1:0]     fb_done_i,
  input  logic [Lanes*8-1:0]   fb_max_i,
  input  logic [Lanes*8-1:0]   fb_min_i,
  // beats
  output logic                 out_valid_o,
  input  logic                 out_ready_i,
  output tvr_pkg::ray_beat_t   out_beat_o,
  output logic [Lanes-1:0]     out_mask_o,
  output logic [Lanes-1:0]     out_alive_o,
  // events
  output logic                 evt_leap_o,
  output logic [8:0]           evt_leap_steps_o,
  output logic                 evt_early_term_o,
  output logic                 evt_bundle_o
);
  localparam int unsigned LB = BrickLog2;
  localparam int unsigned BmDepth = 1 << BmAddrW;
  localparam int unsigned OutW = tvr_pkg::RayBeatW + 2 * Lanes;
  // A ray has at most Steps steps and |offset| <= Steps - 1, so the crossing entries above
  // Steps all equal cross[Steps] = Nk: reads clamp to Steps, writes above it are dropped.
  localparam int unsigned Steps = 1 << MaxDimLog2;
  localparam int unsigned StepW = MaxDimLog2;
  localparam int unsigned CrossW = MaxDimLog2 + 1;   // crossing-table address: 0 .. Steps

  // ---------------------------------------------------------------- tables
  // Template and crossing tables are small and read asynchronously; each reader has its own
  // copy (generator, walker; set-up in / out), all written by the same ports.
  logic [9:0]  tpl_a_g_q [Steps];       // generator
  logic [9:0]  tpl_b_g_q [Steps];
  logic [9:0]  tpl_a_w_q [Steps];       // walker
  logic [9:0]  tpl_b_w_q [Steps];
  logic [8:0]  cross_a_g_q [Steps + 1]; // generator: brick boundaries
  logic [8:0]  cross_b_g_q [Steps + 1];
  logic [8:0]  cross_a_i_q [Steps + 1]; // set-up: s_in
  logic [8:0]  cross_b_i_q [Steps + 1];
  logic [8:0]  cross_a_o_q [Steps + 1]; // set-up: s_out
  logic [8:0]  cross_b_o_q [Steps + 1];
  logic [15:0] bm_q [BmDepth];    // brick map {max, min} at {bz, by, bx}, read synchronously
  logic [8:0]  pc_q [257];
  logic [255:0] alpha_nz_q;

  // Template writes come for s < Nk <= Steps only; crossing writes are kept up to Steps.
  logic [StepW-1:0] tpl_waddr;
  logic             cross_a_keep, cross_b_keep;
  assign tpl_waddr    = tpl_addr_i[StepW-1:0];
  assign cross_a_keep = cross_a_addr_i <= 9'(Steps);
  assign cross_b_keep = cross_b_addr_i <= 9'(Steps);
  always_ff @(posedge clk_i) begin
    if (tpl_we_i) begin
      tpl_a_g_q[tpl_waddr] <= tpl_a_i;
      tpl_b_g_q[tpl_waddr] <= tpl_b_i;
      tpl_a_w_q[tpl_waddr] <= tpl_a_i;
      tpl_b_w_q[tpl_waddr] <= tpl_b_i;
    end
    if (cross_a_we_i && cross_a_keep) begin
      cross_a_g_q[cross_a_addr_i[CrossW-1:0]] <= cross_data_i;
      cross_a_i_q[cross_a_addr_i[CrossW-1:0]] <= cross_data_i;
      cross_a_o_q[cross_a_addr_i[CrossW-1:0]] <= cross_data_i;
    end
    if (cross_b_we_i && cross_b_keep) begin
      cross_b_g_q[cross_b_addr_i[CrossW-1:0]] <= cross_data_i;
      cross_b_i_q[cross_b_addr_i[CrossW-1:0]] <= cross_data_i;
      cross_b_o_q[cross_b_addr_i[CrossW-1:0]] <= cross_data_i;
    end
    if (bm_we_i) bm_q[bm_addr_i] <= bm_data_i;
  end

  // Alpha > 0 bits from TF LUT writes.
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) alpha_nz_q <= '0;
    else if (lut_wr_i.we && lut_wr_i.sel == tvr_pkg::LutTf && lut_wr_i.idx[9:8] == 2'd0)
      alpha_nz_q[lut_wr_i.idx[7:0]] <= lut_wr_i.data[31:24] != 8'd0;
  end

  // Prefix count pc[t] = #{u < t : alpha[u] > 0}, one entry per cycle after prep_i.
  logic       pc_busy_q;
  logic [8:0] pc_t_q, pc_sum_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      pc_busy_q   <= 1'b0;
      pc_t_q      <= '0;
      pc_sum_q    <= '0;
      prep_done_o <= 1'b0;
    end else begin
      prep_done_o <= 1'b0;
      if (prep_i) begin
        pc_busy_q <= 1'b1;
        pc_t_q    <= '0;
        pc_sum_q  <= '0;
      end else if (pc_busy_q) begin
        pc_t_q   <= pc_t_q + 9'd1;
        pc_sum_q <= pc_sum_q + {8'd0, !pc_t_q[8] && alpha_nz_q[pc_t_q[7:0]]};
        if (pc_t_q == 9'd256) begin
          pc_busy_q   <= 1'b0;
          prep_done_o <= 1'b1;
        end
      end
    end
  end
  always_ff @(posedge clk_i) begin
    if (pc_busy_q) pc_q[pc_t_q] <= pc_sum_q;
  end

  // ---------------------------------------------------------------- frame constants
  logic [8:0] na, nb, nk;
  always_comb begin
    unique case (cfg_i.k_axis)
      2'd0:    begin na = {1'b0, cfg_i.ny_m1}; nb = {1'b0, cfg_i.nz_m1}; nk = {1'b0, cfg_i.nx_m1}; end
      2'd1:    begin na = {1'b0, cfg_i.nz_m1}; nb = {1'b0, cfg_i.nx_m1}; nk = {1'b0, cfg_i.ny_m1}; end
      default: begin na = {1'b0, cfg_i.nx_m1}; nb = {1'b0, cfg_i.ny_m1}; nk = {1'b0, cfg_i.nz_m1}; end
    endcase
    na = na + 9'd1;
    nb = nb + 9'd1;
    nk = nk + 9'd1;
  end
  logic signed [13:0] na_s, nb_s;
  assign na_s = $signed({5'd0, na});
  assign nb_s = $signed({5'd0, nb});

  // clamp(t, 0, 256) of the spec, as a crossing-table address: clamp(t, 0, Steps).
  function automatic logic [CrossW-1:0] clamp256(input logic signed [13:0] t);
    if (t < 0) clamp256 = '0;
    else if (t > 14'(Steps)) clamp256 = CrossW'(Steps);
    else clamp256 = t[CrossW-1:0];
  endfunction

  function automatic logic [8:0] min9(input logic [8:0] x, input logic [8:0] y);
    min9 = (x < y) ? x : y;
  endfunction

  // Segment kinds.
  localparam logic [1:0] SegStep = 2'd0;   // one SAMPLE at s for the lanes inside
  localparam logic [1:0] SegRun  = 2'd1;   // every lane inside steps s .. s+n-1, same bricks
  localparam logic [1:0] SegEnd  = 2'd2;   // the bundle's END

  // ---------------------------------------------------------------- set-up (next bundle)
  logic               nb_valid_q, nb_take, nb_load;
  logic signed [11:0] nb_i_lo_q, nb_j_q;
  logic [Lanes-1:0]   nb_alive_q;
  logic               nb_last_q;
  logic [8:0]         nb_s_q, nb_s_end_q;

  logic [8:0] su_in_a, su_in_b, su_out_a, su_out_b;
  always_comb begin
    logic signed [13:0] lo, hi, j;
    lo = 14'(in_i_lo_i);
    hi = 14'(in_i_lo_i) + 14'(Lanes - 1);
    j  = 14'(in_j_i);
    su_in_a  = cross_a_i_q[cfg_i.a_neg ? clamp256(lo - (na_s - 14'sd1)) : clamp256(-hi)];
    su_out_a = cross_a_o_q[cfg_i.a_neg ? clamp256(hi + 14'sd1) : clamp256(na_s - lo)];
    su_in_b  = cross_b_i_q[cfg_i.b_neg ? clamp256(j - (nb_s - 14'sd1)) : clamp256(-j)];
    su_out_b = cross_b_o_q[cfg_i.b_neg ? clamp256(j + 14'sd1) : clamp256(nb_s - j)];
  end

  assign in_ready_o = (!nb_valid_q || nb_take) && !pc_busy_q;
  assign nb_load    = in_valid_i && in_ready_o;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) nb_valid_q <= 1'b0;
    else if (prep_i) nb_valid_q <= 1'b0;
    else if (nb_load) nb_valid_q <= 1'b1;
    else if (nb_take) nb_valid_q <= 1'b0;
  end
  always_ff @(posedge clk_i) begin
    if (nb_load) begin
      nb_i_lo_q  <= in_i_lo_i;
      nb_j_q     <= in_j_i;
      nb_alive_q <= in_alive_i;
      nb_last_q  <= in_last_i;
      nb_s_q     <= (su_in_a > su_in_b) ? su_in_a : su_in_b;
      nb_s_end_q <= min9(su_out_a, su_out_b);
    end
  end

  // ---------------------------------------------------------------- generator
  logic               g_active_q;
  logic signed [11:0] g_i_lo_q, g_j_q;
  logic [Lanes-1:0]   g_alive_q;
  logic               g_last_q;
  logic [8:0]         g_s_q, g_s_end_q;
  logic [BundleW-1:0] g_bundle_q;

  logic               abort;           // walker ends bundle w_bundle_q early (this cycle)
  logic [BundleW-1:0] w_bundle_q;

  logic signed [13:0] g_i_lo, g_i_hi, g_jj, g_a_lo, g_a_hi, g_b;
  logic [8:0]         g_k;
  assign g_i_lo = 14'(g_i_lo_q);
  assign g_i_hi = 14'(g_i_lo_q) + 14'(Lanes - 1);
  assign g_jj   = 14'(g_j_q);
  assign g_a_lo = g_i_lo + 14'($signed(tpl_a_g_q[g_s_q[StepW-1:0]]));
  assign g_a_hi = g_a_lo + 14'(Lanes - 1);
  assign g_b    = g_jj + 14'($signed(tpl_b_g_q[g_s_q[StepW-1:0]]));
  assign g_k    = cfg_i.k_dir ? nk - 9'd1 - g_s_q : g_s_q;

  logic g_all_in, g_at_end;
  assign g_all_in = (g_a_lo >= 0) && (g_a_hi < na_s);
  assign g_at_end = g_s_q >= g_s_end_q;

  // Steps to the next brick boundary of the leading lane (section 5).
  logic [8:0] g_s_next;
  always_comb begin
    logic signed [13:0] t_a, t_b;
    logic [8:0] x_a, x_b, s_k;
    if (!cfg_i.a_neg) begin
      t_a = ((g_a_hi >>> LB) + 14'sd1) <<< LB;
      if (t_a > na_s) t_a = na_s;
      x_a = cross_a_g_q[clamp256(t_a - g_i_hi)];
    end else begin
      t_a = ((g_a_lo >>> LB) <<< LB) - 14'sd1;
      x_a = cross_a_g_q[clamp256(g_i_lo - t_a)];
    end
    if (!cfg_i.b_neg) begin
      t_b = ((g_b >>> LB) + 14'sd1) <<< LB;
      if (t_b > nb_s) t_b = nb_s;
      x_b = cross_b_g_q[clamp256(t_b - g_jj)];
    end else begin
      t_b = ((g_b >>> LB) <<< LB) - 14'sd1;
      x_b = cross_b_g_q[clamp256(g_jj - t_b)];
    end
    if (!cfg_i.k_dir) s_k = 9'(((g_k >> LB) + 9'd1) << LB);
    else              s_k = nk - 9'((g_k >> LB) << LB);
    g_s_next = min9(min9(s_k, g_s_end_q), min9(x_a, x_b));
    if (g_s_next <= g_s_q) g_s_next = g_s_q + 9'd1;   // never stall (cannot happen on valid tables)
  end

  logic [1:0] g_kind;
  logic [8:0] g_n;
  assign g_kind = g_at_end ? SegEnd : (cfg_i.leap && g_all_in) ? SegRun : SegStep;
  assign g_n    = (g_kind == SegRun) ? g_s_next - g_s_q : 9'd1;

  // Brick map addresses {bz, by, bx} of the (at most two) bricks of the run.
  function automatic logic [BmAddrW-1:0] brick_addr(input logic [BrickW-1:0] ba,
      input logic [BrickW-1:0] bb, input logic [BrickW-1:0] bk, input logic [1:0] k_axis);
    unique case (k_axis)
      2'd0:    brick_addr = {bb, ba, bk};   // x = k, y = a, z = b
      2'd1:    brick_addr = {ba, bk, bb};   // x = b, y = k, z = a
      default: brick_addr = {bk, bb, ba};   // x = a, y = b, z = k
    endcase
  endfunction
  logic [BmAddrW-1:0] g_bm_lo, g_bm_hi;
  assign g_bm_lo = brick_addr(BrickW'(g_a_lo >>> LB), BrickW'(g_b >>> LB), BrickW'(g_k >> LB), cfg_i.k_axis);
  assign g_bm_hi = brick_addr(BrickW'(g_a_hi >>> LB), BrickW'(g_b >>> LB), BrickW'(g_k >> LB), cfg_i.k_axis);

  // ---------------------------------------------------------------- segment pipeline
  // Stage 1: segment + both bricks' {max, min}. Stage 2: + the data-only emptiness.
  typedef struct packed {
    logic [1:0]         kind;
    logic [8:0]         s;
    logic [8:0]         n;
    logic [BundleW-1:0] bundle;
    logic signed [11:0] i_lo;
    logic signed [11:0] j;
    logic [Lanes-1:0]   alive;
    logic               last;
  } seg_t;

  seg_t        g_seg, s1_q, s2_q;
  logic        s1_valid_q, s2_valid_q, s1_ready, s2_ready, g_fire, s1_fire, s2_pop;
  logic [15:0] s1_bm_lo_q, s1_bm_hi_q;
  logic        s2_static_empty_q;   // firsthit / average / composite: both bricks empty
  logic [7:0]  s2_mm_q;             // MIP: the larger max; MinIP: the smaller min

  assign g_seg = {g_kind, g_s_q, g_n, g_bundle_q, g_i_lo_q, g_j_q, g_alive_q, g_last_q};

  logic g_dead;   // the generator's bundle is being aborted: emit nothing more for it
  assign g_dead   = abort && (g_bundle_q == w_bundle_q);
  assign s1_ready = !s1_valid_q || s2_ready;
  assign s2_ready = !s2_valid_q || s2_pop;
  assign g_fire   = g_active_q && !g_dead && s1_ready;
  assign s1_fire  = s1_valid_q && s2_ready;

  // The generator takes the next bundle when it has none, after its END segment, or on abort.
  assign nb_take = nb_valid_q && (!g_active_q || g_dead || (g_fire && g_kind == SegEnd));

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      g_active_q <= 1'b0;
      g_bundle_q <= '0;
      g_i_lo_q   <= '0;
      g_j_q      <= '0;
      g_alive_q  <= '0;
      g_last_q   <= 1'b0;
      g_s_q      <= '0;
      g_s_end_q  <= '0;
    end else if (prep_i) begin
      g_active_q <= 1'b0;
      g_bundle_q <= '0;
    end else begin
      if (nb_take) begin
        g_active_q <= 1'b1;
        g_i_lo_q   <= nb_i_lo_q;
        g_j_q      <= nb_j_q;
        g_alive_q  <= nb_alive_q;
        g_last_q   <= nb_last_q;
        g_s_q      <= nb_s_q;
        g_s_end_q  <= nb_s_end_q;
      end else if (g_dead || (g_fire && g_kind == SegEnd)) begin
        g_active_q <= 1'b0;
      end else if (g_fire) begin
        g_s_q <= g_s_q + g_n;
      end
      if (g_active_q && (g_dead || (g_fire && g_kind == SegEnd))) g_bundle_q <= g_bundle_q + 1'b1;
    end
  end

  // Segments of an aborted bundle are dropped wherever they are.
  logic s1_kill, s2_kill;
  assign s1_kill = abort && (s1_q.bundle == w_bundle_q);
  assign s2_kill = abort && (s2_q.bundle == w_bundle_q);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_valid_q <= 1'b0;
      s2_valid_q <= 1'b0;
    end else if (prep_i) begin
      s1_valid_q <= 1'b0;
      s2_valid_q <= 1'b0;
    end else begin
      if (s1_ready) s1_valid_q <= g_fire;
      else if (s1_kill) s1_valid_q <= 1'b0;
      if (s2_ready) s2_valid_q <= s1_fire && !s1_kill;
      else if (s2_kill) s2_valid_q <= 1'b0;
    end
  end

  always_ff @(posedge clk_i) begin
    if (g_fire) begin
      s1_q       <= g_seg;
      s1_bm_lo_q <= bm_q[g_bm_lo];
      s1_bm_hi_q <= bm_q[g_bm_hi];
    end
  end

  // Stage 1 -> 2: data-only emptiness of both bricks.
  logic       s1_static_empty;
  logic [7:0] s1_mm;
  always_comb begin
    logic [7:0] mn_lo, mx_lo, mn_hi, mx_hi;
    logic e_lo, e_hi;
    {mx_lo, mn_lo} = s1_bm_lo_q;
    {mx_hi, mn_hi} = s1_bm_hi_q;
    unique case (cfg_i.mode)
      tvr_pkg::ModeFirstHit: begin
        e_lo = mx_lo < cfg_i.threshold;
        e_hi = mx_hi < cfg_i.threshold;
      end
      tvr_pkg::ModeAverage: begin
        e_lo = mx_lo == 8'd0;
        e_hi = mx_hi == 8'd0;
      end
      tvr_pkg::ModeComposite: begin
        e_lo = pc_q[{1'b0, mx_lo} + 9'd1] == pc_q[{1'b0, mn_lo}];
        e_hi = pc_q[{1'b0, mx_hi} + 9'd1] == pc_q[{1'b0, mn_hi}];
      end
      default: begin
        e_lo = 1'b0;
        e_hi = 1'b0;
      end
    endcase
    s1_static_empty = e_lo && e_hi;
    if (cfg_i.mode == tvr_pkg::ModeMip) s1_mm = (mx_lo > mx_hi) ? mx_lo : mx_hi;
    else                                s1_mm = (mn_lo < mn_hi) ? mn_lo : mn_hi;
  end

  always_ff @(posedge clk_i) begin
    if (s1_fire) begin
      s2_q              <= s1_q;
      s2_static_empty_q <= s1_static_empty;
      s2_mm_q           <= s1_mm;
    end
  end

  // ---------------------------------------------------------------- walker
  logic       in_run_q;   // sampling a run: at step w_s_q of segment s2_q
  logic [8:0] w_s_q;

  logic head, stale;
  assign head  = s2_valid_q && (s2_q.bundle == w_bundle_q);
  assign stale = s2_valid_q && (s2_q.bundle != w_bundle_q);   // left over from an abort

  logic [8:0] w_s;
  assign w_s = in_run_q ? w_s_q : s2_q.s;

  logic signed [13:0] w_a_lo;
  logic [8:0]         w_b, w_k;
  assign w_a_lo = 14'(s2_q.i_lo) + 14'($signed(tpl_a_w_q[w_s[StepW-1:0]]));
  assign w_b    = 9'(14'(s2_q.j) + 14'($signed(tpl_b_w_q[w_s[StepW-1:0]])));
  assign w_k    = cfg_i.k_dir ? nk - 9'd1 - w_s : w_s;

  logic fb_match;
  assign fb_match = (fb_bundle_i == w_bundle_q);

  logic [Lanes-1:0] in_vol, lane_done, mask;
  always_comb begin
    for (int unsigned l = 0; l < Lanes; l++) begin
      in_vol[l]    = (w_a_lo + $signed(14'(l)) >= 0) && (w_a_lo + $signed(14'(l)) < na_s);
      lane_done[l] = !s2_q.alive[l] || (fb_match && fb_done_i[l]);
    end
    mask = in_vol & ~lane_done;
  end

  // MIP / MinIP: every lane against both bricks (s2_mm_q), with its running max / min.
  logic [Lanes-1:0] lane_blocks;
  for (genvar l = 0; l < Lanes; l++) begin : g_lane_empty
    logic [7:0] run_max, run_min;
    assign run_max = fb_match ? fb_max_i[l*8 +: 8] : 8'd0;
    assign run_min = fb_match ? fb_min_i[l*8 +: 8] : 8'd255;
    assign lane_blocks[l] = (cfg_i.mode == tvr_pkg::ModeMip) ? (s2_mm_q > run_max) : (s2_mm_q < run_min);
  end
  logic run_empty;
  assign run_empty = (cfg_i.mode == tvr_pkg::ModeMip || cfg_i.mode == tvr_pkg::ModeMinIp)
                   ? !(|lane_blocks) : s2_static_empty_q;

  logic all_done, is_end_seg, do_leap, run_last;
  assign all_done   = &lane_done;
  assign is_end_seg = s2_q.kind == SegEnd;
  assign do_leap    = (s2_q.kind == SegRun) && !in_run_q && run_empty;
  assign run_last   = (w_s + 9'd1) == (s2_q.s + s2_q.n);   // last step of the segment

  logic               dec_valid, dec_ready, dec_fire, early;
  tvr_pkg::ray_beat_t dec_beat;
  logic [Lanes-1:0]   dec_mask;

  always_comb begin
    dec_valid     = 1'b0;
    early         = 1'b0;
    dec_mask      = mask;
    dec_beat.kind = tvr_pkg::BeatSample;
    dec_beat.last = s2_q.last;
    dec_beat.s    = w_s;
    dec_beat.a    = 11'(w_a_lo);
    dec_beat.b    = w_b;
    dec_beat.k    = w_k;
    dec_beat.n    = s2_q.n;
    if (head) begin
      if (is_end_seg) begin
        dec_valid     = 1'b1;
        dec_beat.kind = tvr_pkg::BeatEnd;
      end else if (all_done) begin
        dec_valid     = 1'b1;
        dec_beat.kind = tvr_pkg::BeatEnd;
        early         = 1'b1;
      end else if (do_leap) begin
        dec_valid     = 1'b1;
        dec_beat.kind = tvr_pkg::BeatLeap;
        dec_mask      = ~lane_done;
      end else begin
        dec_valid = mask != '0;
      end
    end
  end
  assign dec_fire = dec_valid && dec_ready;
  assign abort    = dec_fire && early;

  // The head segment leaves: stale; END / early END / LEAP beat taken; a step (or a run's last
  // step) taken or skipped (no lane to sample).
  logic step_done;
  assign step_done = (s2_q.kind == SegStep) || run_last;
  always_comb begin
    s2_pop = stale;
    if (head) begin
      if (is_end_seg || all_done || do_leap) s2_pop = dec_fire;
      else s2_pop = step_done && (dec_fire || !dec_valid);
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      w_bundle_q <= '0;
      in_run_q   <= 1'b0;
      w_s_q      <= '0;
    end else if (prep_i) begin
      w_bundle_q <= '0;
      in_run_q   <= 1'b0;
    end else begin
      if (dec_fire && dec_beat.kind == tvr_pkg::BeatEnd) w_bundle_q <= w_bundle_q + 1'b1;
      if (s2_pop) in_run_q <= 1'b0;
      else if (head && !is_end_seg && !all_done && !do_leap && s2_q.kind == SegRun &&
               (dec_fire || !dec_valid)) begin
        in_run_q <= 1'b1;
        w_s_q    <= w_s + 9'd1;
      end
    end
  end

  tvr_skid #(.Width(OutW)) u_out (
    .clk_i, .rst_ni,
    .in_valid_i (dec_valid),
    .in_ready_o (dec_ready),
    .in_data_i  ({dec_beat, dec_mask, s2_q.alive}),
    .out_valid_o,
    .out_ready_i,
    .out_data_o ({out_beat_o, out_mask_o, out_alive_o})
  );

  assign evt_leap_o       = dec_fire && (dec_beat.kind == tvr_pkg::BeatLeap);
  assign evt_leap_steps_o = dec_beat.n;
  assign evt_bundle_o     = dec_fire && (dec_beat.kind == tvr_pkg::BeatEnd);
  assign evt_early_term_o = abort;

  logic unused;
  assign unused = ^{cfg_i, lut_wr_i, g_a_hi[13:12], g_b[13:9], w_a_lo[13:11], nb_s_end_q, tpl_addr_i, cross_a_addr_i, cross_b_addr_i};
endmodule
