// tvr_leap_traverser: walks each bundle of P rays along the ray template, leaping empty bricks
//   (ref/README.md sections 4-5). Every table is a RAM read synchronously, a copy per reader,
//   so that it maps to block RAM: the template tpl_a/tpl_b (Steps x 10) and the crossing tables
//   cross_a/cross_b (Steps x 9; entry Steps = Nk), written by tvr_template_gen (Steps =
//   2^MaxDimLog2, the longest ray); the brick map (written by tvr_brick_scan); nz[256], the next
//   TF entry with alpha > 0 (composite), built by prep_i from the alpha bits of the TF LUT
//   writes (257 cycles).
//   in : bundle (i_lo, j, alive lanes, last) from tvr_ray_dispatch, valid/ready
//   out: SAMPLE / LEAP / END beats (tvr_pkg::ray_beat_t + lane mask + alive lanes) through a
//        skid register to tvr_addr_unit.
//   Structure (all stages valid/ready, one item per cycle):
//     set-up    the next bundle while the current one walks, in three stages: its interval
//               [s_start, s_end) from four crossing reads; the offsets at s_start; the
//               crossing steps of the first a and b brick boundaries;
//     generator one segment per cycle: a brick run (every lane inside, leaping on: steps s ..
//               s_next-1 up to the next brick boundary), a single step, or the bundle's END.
//               Per axis the next boundary's crossing step is kept in a register and the one
//               after it read ahead, so s_next is a minimum of registers; the template is
//               read at the new s, the brick map (both bricks) as the segment is registered;
//     check     the data-only part of "empty" (firsthit, average; composite via nz[]);
//               firsthit and composite leap an empty run here (no beat) and queue the rest;
//     queue     SegQueue segments (tvr_fifo_ram), so the generator leaps while the walker walks;
//     walker    per segment: a LEAP beat (1 cycle; average, MinIP), a leap without a beat
//               (1 cycle; MIP), its SAMPLE beats (1 per cycle; the template read a step
//               ahead), or END.
//   So a leap over one brick costs the generator 1 cycle (and the walker none in firsthit and
//   composite, 1 in the other modes), a walk 1 cycle per step, a bundle 1 cycle (END) on top,
//   set-up hidden. When the feedback says every lane is done the walker ends the bundle at
//   once; the segments already made for it are dropped in the same cycle (the queue emptied
//   when the generator is still on that bundle; otherwise one per cycle as they reach the
//   walker).
//   fb_*: the compositor's lane state (done, running max / min) for bundle number fb_bundle_i;
//   used only when it is this bundle, and only to stop or leap less (section 5).
//   HasLeap = 0 (small FPGAs) builds none of the leaping hardware (no brick map, nz[], crossing
//   steps or segment pipeline; lut_wr_i and bm_* are ignored): one set-up stage reads the four
//   crossings, and the walker steps s_start .. s_end-1 one step per cycle with a single
//   template copy, emitting the beats of MODE.leap = 0 whatever MODE.leap says (a step with no
//   lane to sample costs a cycle and no beat; END 1 cycle). prep_done_o follows prep_i by one.
//   Mirrors tvr::LeapTraverser in ref/.
module tvr_leap_traverser #(
  parameter int unsigned Lanes      = 4,
  parameter bit          HasLeap    = 1'b1,   // 0: no space leaping, no brick map
  parameter int unsigned BrickLog2  = 3,
  parameter int unsigned MaxDimLog2 = 8,
  parameter int unsigned BundleW    = 19,
  parameter int unsigned SegQueue   = 8,      // segments between the check stage and the walker
  localparam int unsigned BrickW    = MaxDimLog2 - BrickLog2,   // bits per brick coordinate
  localparam int unsigned BmAddrW   = 3 * BrickW
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  tvr_pkg::cfg_t        cfg_i,
  input  tvr_pkg::lut_wr_t     lut_wr_i,
  input  logic                 prep_i,         // frame start: build nz, restart bundle count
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
  // Steps all equal cross[Steps] = Nk: reads clamp to Steps, writes from Steps up are dropped.
  localparam int unsigned Steps = 1 << MaxDimLog2;
  localparam int unsigned StepW = MaxDimLog2;
  localparam int unsigned CrossW = MaxDimLog2 + 1;   // crossing-table address: 0 .. Steps

  // ---------------------------------------------------------------- frame constants, helpers
  // The ray-axis sizes, registered (off the set-up's timing paths): cfg_i holds still while a
  // frame runs (tvr_csr refuses writes while BUSY), and bundles come many cycles after START
  // (template generation first).
  logic [8:0] na, nb, nk;
  always_ff @(posedge clk_i) begin
    unique case (cfg_i.k_axis)
      2'd0:    begin na <= 9'(cfg_i.ny_m1) + 9'd1; nb <= 9'(cfg_i.nz_m1) + 9'd1; nk <= 9'(cfg_i.nx_m1) + 9'd1; end
      2'd1:    begin na <= 9'(cfg_i.nz_m1) + 9'd1; nb <= 9'(cfg_i.nx_m1) + 9'd1; nk <= 9'(cfg_i.ny_m1) + 9'd1; end
      default: begin na <= 9'(cfg_i.nx_m1) + 9'd1; nb <= 9'(cfg_i.ny_m1) + 9'd1; nk <= 9'(cfg_i.nz_m1) + 9'd1; end
    endcase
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

  // Brick boundaries (section 5) are tracked per axis as the value t the leading lane reaches
  // next: a and b rise (neg = 0) to t = min((c >> LB) + 1) << LB, N) or fall (neg = 1) to
  // t = ((c >> LB) << LB) - 1. The offset moves by at most 1 per step, so after t is crossed
  // the next one is bnd_step(t): t + B (clamped to N) or t - B.
  function automatic logic signed [13:0] bnd_first(input logic neg, input logic signed [13:0] c_lo,
      input logic signed [13:0] c_hi, input logic signed [13:0] n);
    logic signed [13:0] t;
    if (!neg) begin
      t = ((c_hi >>> LB) + 14'sd1) <<< LB;
      if (t > n) t = n;
    end else begin
      t = ((c_lo >>> LB) <<< LB) - 14'sd1;
    end
    bnd_first = t;
  endfunction
  function automatic logic signed [13:0] bnd_step(input logic neg, input logic signed [13:0] t,
      input logic signed [13:0] n);
    logic signed [13:0] u;
    if (!neg) begin
      u = t + (14'sd1 <<< LB);
      if (u > n) u = n;
    end else begin
      u = t - (14'sd1 <<< LB);
    end
    bnd_step = u;
  endfunction
  // The crossing-table address of boundary t: the |offset| at which the leading lane is on t.
  function automatic logic [CrossW-1:0] bnd_addr(input logic neg, input logic signed [13:0] t,
      input logic signed [13:0] c_lo, input logic signed [13:0] c_hi);
    bnd_addr = neg ? clamp256(c_lo - t) : clamp256(t - c_hi);
  endfunction

  // Bundle and segment records.
  typedef struct packed {
    logic signed [11:0] i_lo;
    logic signed [11:0] j;
    logic [Lanes-1:0]   alive;
    logic               last;
  } bundle_t;

  localparam int unsigned SegW = 2 + 9 + 9 + 2 * 10 + BundleW + 12 + 12 + Lanes + 1;   // seg_t
  typedef struct packed {
    logic [1:0]         kind;
    logic [8:0]         s;
    logic [8:0]         n;
    logic [9:0]         ta, tb;   // tpl_a/b[s]
    logic [BundleW-1:0] bundle;
    logic signed [11:0] i_lo;
    logic signed [11:0] j;
    logic [Lanes-1:0]   alive;
    logic               last;
  } seg_t;

  // Brick map addresses {bz, by, bx} of the (at most two) bricks of the run.
  function automatic logic [BmAddrW-1:0] brick_addr(input logic [BrickW-1:0] ba,
      input logic [BrickW-1:0] bb, input logic [BrickW-1:0] bk, input logic [1:0] k_axis);
    unique case (k_axis)
      2'd0:    brick_addr = {bb, ba, bk};   // x = k, y = a, z = b
      2'd1:    brick_addr = {ba, bk, bb};   // x = b, y = k, z = a
      default: brick_addr = {bk, bb, ba};   // x = a, y = b, z = k
    endcase
  endfunction

  // The records with fields are declared here, not in the generate blocks below: Yosys 0.23
  // resolves a struct field only of a signal declared outside them.
  bundle_t            sa_q, sb_q, sc_q;   // leap: set-up stages A, B, C; no leap: A, walker
  seg_t               g_seg, s1_q, s2_q, hd_q;  // leap: generator, check, queue, walker
  tvr_pkg::ray_beat_t dec_beat;           // the beat into the output skid register

  if (HasLeap) begin : g_leap
    // ---------------------------------------------------------------- tables
    // Every table is a RAM with one synchronous read port per reader (a copy each, all written
    // by the same ports), so that it maps to block RAM. A crossing table holds entries
    // 0 .. Steps-1; entry Steps is Nk (as every entry above the largest offset), given by a flag
    // read beside the data.
    logic [9:0]  tpl_a_s_q [Steps];     // set-up: offsets at s_start
    logic [9:0]  tpl_b_s_q [Steps];
    logic [9:0]  tpl_a_g_q [Steps];     // generator: offsets at the next segment's s
    logic [9:0]  tpl_b_g_q [Steps];
    logic [9:0]  tpl_a_w_q [Steps];     // walker: offsets at the next step of a run
    logic [9:0]  tpl_b_w_q [Steps];
    logic [8:0]  cross_a_i_q [Steps];   // set-up: s_in
    logic [8:0]  cross_b_i_q [Steps];
    logic [8:0]  cross_a_o_q [Steps];   // set-up: s_out
    logic [8:0]  cross_b_o_q [Steps];
    logic [8:0]  cross_a_s_q [Steps];   // set-up: the first brick boundary
    logic [8:0]  cross_b_s_q [Steps];
    logic [8:0]  cross_a_g_q [Steps];   // generator: the boundary after the current one
    logic [8:0]  cross_b_g_q [Steps];
    logic [15:0] bm_q [BmDepth];       // brick map {max, min} at {bz, by, bx}
    logic [8:0]  nz_lo_q [256];        // composite: nz[v] = the smallest u >= v with TF alpha[u] > 0,
    logic [8:0]  nz_hi_q [256];        //   else 256 (a copy per brick of a run)
    logic [255:0] alpha_nz_q;

    // Template writes come for s < Nk <= Steps only; crossing writes are kept below Steps.
    logic [StepW-1:0] tpl_waddr, cross_a_waddr, cross_b_waddr;
    logic             cross_a_keep, cross_b_keep;
    assign tpl_waddr     = tpl_addr_i[StepW-1:0];
    assign cross_a_waddr = cross_a_addr_i[StepW-1:0];
    assign cross_b_waddr = cross_b_addr_i[StepW-1:0];
    assign cross_a_keep  = cross_a_addr_i < 9'(Steps);
    assign cross_b_keep  = cross_b_addr_i < 9'(Steps);
    always_ff @(posedge clk_i) begin
      if (tpl_we_i) begin
        tpl_a_s_q[tpl_waddr] <= tpl_a_i;
        tpl_b_s_q[tpl_waddr] <= tpl_b_i;
        tpl_a_g_q[tpl_waddr] <= tpl_a_i;
        tpl_b_g_q[tpl_waddr] <= tpl_b_i;
        tpl_a_w_q[tpl_waddr] <= tpl_a_i;
        tpl_b_w_q[tpl_waddr] <= tpl_b_i;
      end
      if (cross_a_we_i && cross_a_keep) begin
        cross_a_i_q[cross_a_waddr] <= cross_data_i;
        cross_a_o_q[cross_a_waddr] <= cross_data_i;
        cross_a_s_q[cross_a_waddr] <= cross_data_i;
        cross_a_g_q[cross_a_waddr] <= cross_data_i;
      end
      if (cross_b_we_i && cross_b_keep) begin
        cross_b_i_q[cross_b_waddr] <= cross_data_i;
        cross_b_o_q[cross_b_waddr] <= cross_data_i;
        cross_b_s_q[cross_b_waddr] <= cross_data_i;
        cross_b_g_q[cross_b_waddr] <= cross_data_i;
      end
      if (bm_we_i) bm_q[bm_addr_i] <= bm_data_i;
    end

    // Alpha > 0 bits from TF LUT writes. Like the TF RAM they mirror they have no reset, so
    // an abort (which resets the datapath) keeps them.
    always_ff @(posedge clk_i) begin
      if (lut_wr_i.we && lut_wr_i.sel == tvr_pkg::LutTf && lut_wr_i.idx[9:8] == 2'd0)
        alpha_nz_q[lut_wr_i.idx[7:0]] <= lut_wr_i.data[31:24] != 8'd0;
    end

    // nz[] from alpha_nz_q, one entry per cycle for v = 255 .. 0 after prep_i, then a cycle for
    // the done pulse (257 cycles). A brick [min, max] holds no TF entry with alpha > 0 exactly when
    // nz[min] > max: the spec's pc[max+1] == pc[min] (min <= max in every brick).
    logic       prep_busy_q;
    logic [8:0] prep_t_q, nz_run_q;   // nz_run_q: nz[v + 1]
    logic [7:0] prep_v;
    logic [8:0] prep_nz;
    assign prep_v  = ~prep_t_q[7:0];
    assign prep_nz = alpha_nz_q[prep_v] ? {1'b0, prep_v} : nz_run_q;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        prep_busy_q <= 1'b0;
        prep_t_q    <= '0;
        nz_run_q    <= 9'd256;
        prep_done_o <= 1'b0;
      end else begin
        prep_done_o <= 1'b0;
        if (prep_i) begin
          prep_busy_q <= 1'b1;
          prep_t_q    <= '0;
          nz_run_q    <= 9'd256;
        end else if (prep_busy_q) begin
          prep_t_q <= prep_t_q + 9'd1;
          if (!prep_t_q[8]) nz_run_q <= prep_nz;
          if (prep_t_q == 9'd256) begin
            prep_busy_q <= 1'b0;
            prep_done_o <= 1'b1;
          end
        end
      end
    end
    always_ff @(posedge clk_i) begin
      if (prep_busy_q && !prep_t_q[8]) begin
        nz_lo_q[prep_v] <= prep_nz;
        nz_hi_q[prep_v] <= prep_nz;
      end
    end

    // ---------------------------------------------------------------- set-up (next bundle)
    // Three stages, one bundle per cycle: A reads the four crossings of [s_start, s_end);
    // B the offsets at s_start; C the crossing steps of the first a / b brick boundaries.

    logic    sa_valid_q, sb_valid_q, sc_valid_q;
    logic    sa_load, sb_load, sc_load, sa_ready, sb_ready, sc_ready, nb_take;

    assign sc_ready   = !sc_valid_q || nb_take;
    assign sb_ready   = !sb_valid_q || sc_ready;
    assign sa_ready   = !sa_valid_q || sb_ready;
    assign sc_load    = sb_valid_q && sc_ready;
    assign sb_load    = sa_valid_q && sb_ready;
    assign in_ready_o = sa_ready && !prep_busy_q;
    assign sa_load    = in_valid_i && in_ready_o;

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        sa_valid_q <= 1'b0;
        sb_valid_q <= 1'b0;
        sc_valid_q <= 1'b0;
      end else if (prep_i) begin
        sa_valid_q <= 1'b0;
        sb_valid_q <= 1'b0;
        sc_valid_q <= 1'b0;
      end else begin
        if (sa_ready) sa_valid_q <= sa_load;
        if (sb_ready) sb_valid_q <= sb_load;
        if (sc_ready) sc_valid_q <= sc_load;
      end
    end

    // Stage A: crossing reads at the input bundle's addresses.
    logic [CrossW-1:0] sa_in_a_addr, sa_out_a_addr, sa_in_b_addr, sa_out_b_addr;
    always_comb begin
      logic signed [13:0] lo, hi, j;
      lo = 14'(in_i_lo_i);
      hi = 14'(in_i_lo_i) + 14'(Lanes - 1);
      j  = 14'(in_j_i);
      sa_in_a_addr  = cfg_i.a_neg ? clamp256(lo - (na_s - 14'sd1)) : clamp256(-hi);
      sa_out_a_addr = cfg_i.a_neg ? clamp256(hi + 14'sd1) : clamp256(na_s - lo);
      sa_in_b_addr  = cfg_i.b_neg ? clamp256(j - (nb_s - 14'sd1)) : clamp256(-j);
      sa_out_b_addr = cfg_i.b_neg ? clamp256(j + 14'sd1) : clamp256(nb_s - j);
    end
    logic [8:0] sa_in_a_q, sa_out_a_q, sa_in_b_q, sa_out_b_q;   // RAM outputs
    logic       sa_in_a_top_q, sa_out_a_top_q, sa_in_b_top_q, sa_out_b_top_q;
    always_ff @(posedge clk_i) begin
      if (sa_load) begin
        sa_q           <= {in_i_lo_i, in_j_i, in_alive_i, in_last_i};
        sa_in_a_q      <= cross_a_i_q[sa_in_a_addr[StepW-1:0]];
        sa_out_a_q     <= cross_a_o_q[sa_out_a_addr[StepW-1:0]];
        sa_in_b_q      <= cross_b_i_q[sa_in_b_addr[StepW-1:0]];
        sa_out_b_q     <= cross_b_o_q[sa_out_b_addr[StepW-1:0]];
        sa_in_a_top_q  <= sa_in_a_addr[StepW];
        sa_out_a_top_q <= sa_out_a_addr[StepW];
        sa_in_b_top_q  <= sa_in_b_addr[StepW];
        sa_out_b_top_q <= sa_out_b_addr[StepW];
      end
    end

    // Stage B: the interval, and the offsets at s_start.
    logic [8:0] sa_in_a, sa_out_a, sa_in_b, sa_out_b, sa_s, sa_s_end;
    assign sa_in_a  = sa_in_a_top_q  ? nk : sa_in_a_q;
    assign sa_out_a = sa_out_a_top_q ? nk : sa_out_a_q;
    assign sa_in_b  = sa_in_b_top_q  ? nk : sa_in_b_q;
    assign sa_out_b = sa_out_b_top_q ? nk : sa_out_b_q;
    assign sa_s     = (sa_in_a > sa_in_b) ? sa_in_a : sa_in_b;
    assign sa_s_end = min9(sa_out_a, sa_out_b);

    logic [8:0] sb_s_q, sb_s_end_q;
    logic [9:0] sb_ta_q, sb_tb_q;   // RAM outputs
    always_ff @(posedge clk_i) begin
      if (sb_load) begin
        sb_q       <= sa_q;
        sb_s_q     <= sa_s;
        sb_s_end_q <= sa_s_end;
        sb_ta_q    <= tpl_a_s_q[sa_s[StepW-1:0]];
        sb_tb_q    <= tpl_b_s_q[sa_s[StepW-1:0]];
      end
    end

    // Stage C: the boundaries at s_start and their crossing steps; the k boundary.
    logic signed [13:0] sb_i_lo, sb_i_hi, sb_j, sb_bnd_a, sb_bnd_b, sb_bnd2_a, sb_bnd2_b;
    logic [CrossW-1:0]  sb_xa_addr, sb_xb_addr, sb_xa2_addr, sb_xb2_addr;
    logic [8:0]         sb_k, sb_sk;
    always_comb begin
      logic signed [13:0] a_lo, b;
      sb_i_lo     = 14'(sb_q.i_lo);
      sb_i_hi     = 14'(sb_q.i_lo) + 14'(Lanes - 1);
      sb_j        = 14'(sb_q.j);
      a_lo        = sb_i_lo + 14'($signed(sb_ta_q));
      b           = sb_j + 14'($signed(sb_tb_q));
      sb_bnd_a    = bnd_first(cfg_i.a_neg, a_lo, a_lo + 14'(Lanes - 1), na_s);
      sb_bnd_b    = bnd_first(cfg_i.b_neg, b, b, nb_s);
      sb_xa_addr  = bnd_addr(cfg_i.a_neg, sb_bnd_a, sb_i_lo, sb_i_hi);
      sb_xb_addr  = bnd_addr(cfg_i.b_neg, sb_bnd_b, sb_j, sb_j);
      sb_bnd2_a   = bnd_step(cfg_i.a_neg, sb_bnd_a, na_s);
      sb_bnd2_b   = bnd_step(cfg_i.b_neg, sb_bnd_b, nb_s);
      sb_xa2_addr = bnd_addr(cfg_i.a_neg, sb_bnd2_a, sb_i_lo, sb_i_hi);
      sb_xb2_addr = bnd_addr(cfg_i.b_neg, sb_bnd2_b, sb_j, sb_j);
      sb_k        = cfg_i.k_dir ? nk - 9'd1 - sb_s_q : sb_s_q;
      if (!cfg_i.k_dir) sb_sk = 9'(((sb_k >> LB) + 9'd1) << LB);
      else              sb_sk = nk - 9'((sb_k >> LB) << LB);
    end

    logic [8:0]         sc_s_q, sc_s_end_q, sc_sk_q;
    logic signed [13:0] sc_bnd2_a_q, sc_bnd2_b_q;   // the boundaries after the first
    logic [CrossW-1:0]  sc_xa2_addr_q, sc_xb2_addr_q;
    logic [8:0]         sc_xa_q, sc_xb_q;   // RAM outputs
    logic               sc_xa_top_q, sc_xb_top_q;
    always_ff @(posedge clk_i) begin
      if (sc_load) begin
        sc_q          <= sb_q;
        sc_s_q        <= sb_s_q;
        sc_s_end_q    <= sb_s_end_q;
        sc_sk_q       <= sb_sk;
        sc_bnd2_a_q   <= sb_bnd2_a;
        sc_bnd2_b_q   <= sb_bnd2_b;
        sc_xa2_addr_q <= sb_xa2_addr;
        sc_xb2_addr_q <= sb_xb2_addr;
        sc_xa_q       <= cross_a_s_q[sb_xa_addr[StepW-1:0]];
        sc_xb_q       <= cross_b_s_q[sb_xb_addr[StepW-1:0]];
        sc_xa_top_q   <= sb_xa_addr[StepW];
        sc_xb_top_q   <= sb_xb_addr[StepW];
      end
    end

    // ---------------------------------------------------------------- generator
    // Per bundle: s, s_end; the offsets at s (g_ta_q, g_tb_q: the generator's template read);
    // per axis the crossing step of the current boundary (g_xa_q, g_xb_q, g_sk_q) and the boundary
    // after it (g_bnd_*_q) with its crossing step being read (g_xa_nx_q, g_xb_nx_q). A segment's
    // end is then a minimum of registers, and every table read has its address a cycle early.
    logic               g_active_q;
    logic signed [11:0] g_i_lo_q, g_j_q;
    logic [Lanes-1:0]   g_alive_q;
    logic               g_last_q;
    logic [8:0]         g_s_q, g_s_end_q;
    logic [BundleW-1:0] g_bundle_q;
    logic signed [13:0] g_in_lo_q, g_in_hi_q;   // every lane inside: g_in_lo_q <= tpl_a < g_in_hi_q
    logic [8:0]         g_xa_q, g_xb_q, g_sk_q;
    logic signed [13:0] g_bnd_a_q, g_bnd_b_q;
    logic [CrossW-1:0]  g_xa_addr_q, g_xb_addr_q;   // crossing address of the boundary after g_bnd
    logic [9:0]         g_ta_q, g_tb_q;             // RAM outputs: tpl_a/b[g_s_q]
    logic [8:0]         g_xa_nx_q, g_xb_nx_q;       // RAM outputs: crossings of g_bnd_a/b_q
    logic               g_xa_nx_top_q, g_xb_nx_top_q;

    logic               abort;           // walker ends bundle w_bundle_q early (this cycle)
    logic [BundleW-1:0] w_bundle_q;

    logic signed [13:0] g_i_lo, g_jj, g_a_lo, g_a_hi, g_b;
    logic [8:0]         g_k;
    assign g_i_lo = 14'(g_i_lo_q);
    assign g_jj   = 14'(g_j_q);
    assign g_a_lo = g_i_lo + 14'($signed(g_ta_q));
    assign g_a_hi = g_a_lo + 14'(Lanes - 1);
    assign g_b    = g_jj + 14'($signed(g_tb_q));
    assign g_k    = cfg_i.k_dir ? nk - 9'd1 - g_s_q : g_s_q;

    logic g_all_in, g_at_end, g_run;
    assign g_all_in = ($signed(14'($signed(g_ta_q))) >= g_in_lo_q) && ($signed(14'($signed(g_ta_q))) < g_in_hi_q);
    assign g_at_end = g_s_q >= g_s_end_q;
    assign g_run    = cfg_i.leap && g_all_in;

    // The next segment's s: a run ends at the nearest boundary (or s_end), a step after 1.
    logic [8:0] g_s_run, g_s_new;
    assign g_s_run = min9(min9(g_sk_q, g_s_end_q), min9(g_xa_q, g_xb_q));
    assign g_s_new = g_run ? g_s_run : g_s_q + 9'd1;

    logic [1:0] g_kind;
    logic [8:0] g_n;
    assign g_kind = g_at_end ? SegEnd : g_run ? SegRun : SegStep;
    assign g_n    = g_s_new - g_s_q;

    logic [8:0] g_xa_nx, g_xb_nx;
    assign g_xa_nx = g_xa_nx_top_q ? nk : g_xa_nx_q;
    assign g_xb_nx = g_xb_nx_top_q ? nk : g_xb_nx_q;

    logic [BmAddrW-1:0] g_bm_lo, g_bm_hi;
    assign g_bm_lo = brick_addr(BrickW'(g_a_lo >>> LB), BrickW'(g_b >>> LB), BrickW'(g_k >> LB), cfg_i.k_axis);
    assign g_bm_hi = brick_addr(BrickW'(g_a_hi >>> LB), BrickW'(g_b >>> LB), BrickW'(g_k >> LB), cfg_i.k_axis);

  `ifndef SYNTHESIS
    // Simulation check: the tracked offsets and run ends are those of the direct formulas of
    // section 5 (template and crossing tables read at s).
    logic [8:0] chk_s_next;
    always_comb begin
      logic signed [13:0] t_a, t_b;
      logic [CrossW-1:0]  ad_a, ad_b;
      logic [8:0]         x_a, x_b, s_k;
      t_a  = bnd_first(cfg_i.a_neg, g_a_lo, g_a_hi, na_s);
      t_b  = bnd_first(cfg_i.b_neg, g_b, g_b, nb_s);
      ad_a = bnd_addr(cfg_i.a_neg, t_a, g_i_lo, g_i_lo + 14'(Lanes - 1));
      ad_b = bnd_addr(cfg_i.b_neg, t_b, g_jj, g_jj);
      x_a  = ad_a[StepW] ? nk : cross_a_g_q[ad_a[StepW-1:0]];
      x_b  = ad_b[StepW] ? nk : cross_b_g_q[ad_b[StepW-1:0]];
      if (!cfg_i.k_dir) s_k = 9'(((g_k >> LB) + 9'd1) << LB);
      else              s_k = nk - 9'((g_k >> LB) << LB);
      chk_s_next = min9(min9(s_k, g_s_end_q), min9(x_a, x_b));
    end
    always_ff @(posedge clk_i) begin
      if (g_active_q && !g_at_end) begin
        if (g_ta_q != tpl_a_g_q[g_s_q[StepW-1:0]] || g_tb_q != tpl_b_g_q[g_s_q[StepW-1:0]])
          $fatal(1, "tvr_leap_traverser: offsets at s = %0d are not the template's", g_s_q);
        if (g_run && (g_s_run != chk_s_next || g_s_run <= g_s_q))
          $fatal(1, "tvr_leap_traverser: run at s = %0d ends at %0d, not %0d", g_s_q, g_s_run, chk_s_next);
      end
    end
  `endif

    // ---------------------------------------------------------------- segment pipeline
    // Stage 1: segment + both bricks' {max, min}. Stage 2: + the data-only emptiness.

    logic        s1_valid_q, s2_valid_q, s1_ready, s2_ready, g_fire, s1_fire, s2_pop;
    logic [15:0] s1_bm_lo_q, s1_bm_hi_q;
    logic        s2_static_empty_q;   // firsthit / average / composite: both bricks empty
    logic [7:0]  s2_mm_q;             // MIP: the larger max; MinIP: the smaller min
    logic [7:0]  s2_bound_q;          // MIP: the smaller min; MinIP: the larger max

    assign g_seg = {g_kind, g_s_q, g_n, g_ta_q, g_tb_q, g_bundle_q, g_i_lo_q, g_j_q, g_alive_q, g_last_q};

    // The generator's table addresses (made below).
    logic [StepW-1:0]  g_tpl_addr;
    logic [CrossW-1:0] g_xa_addr, g_xb_addr, g_xa_addr_take, g_xb_addr_take, g_xa_addr_adv, g_xb_addr_adv;

    logic g_dead;   // the generator's bundle is being aborted: emit nothing more for it
    assign g_dead   = abort && (g_bundle_q == w_bundle_q);
    assign s1_ready = !s1_valid_q || s2_ready;
    assign s2_ready = !s2_valid_q || s2_pop;
    assign g_fire   = g_active_q && !g_dead && s1_ready;
    assign s1_fire  = s1_valid_q && s2_ready;

    // The generator takes the next bundle when it has none, after its END segment, or on abort.
    logic g_stop, g_adv, g_adv_a, g_adv_b;
    assign g_stop  = g_dead || (g_fire && g_kind == SegEnd);
    assign nb_take = sc_valid_q && (!g_active_q || g_stop);
    assign g_adv   = !nb_take && g_fire && g_kind != SegEnd;   // on to s = g_s_new
    assign g_adv_a = g_adv && g_s_new >= g_xa_q;                // boundary crossed at g_s_new
    assign g_adv_b = g_adv && g_s_new >= g_xb_q;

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
        g_in_lo_q  <= '0;
        g_in_hi_q  <= '0;
        g_sk_q     <= '0;
        g_xa_q     <= '0;
        g_xb_q     <= '0;
        g_bnd_a_q  <= '0;
        g_bnd_b_q  <= '0;
        g_xa_addr_q <= '0;
        g_xb_addr_q <= '0;
      end else if (prep_i) begin
        g_active_q <= 1'b0;
        g_bundle_q <= '0;
      end else begin
        if (nb_take) begin
          g_active_q <= 1'b1;
          g_i_lo_q   <= sc_q.i_lo;
          g_j_q      <= sc_q.j;
          g_alive_q  <= sc_q.alive;
          g_last_q   <= sc_q.last;
          g_s_q      <= sc_s_q;
          g_s_end_q  <= sc_s_end_q;
          g_in_lo_q  <= 14'sd0 - 14'(sc_q.i_lo);
          g_in_hi_q  <= na_s - (14'(sc_q.i_lo) + 14'(Lanes - 1));
          g_sk_q     <= sc_sk_q;
          g_xa_q     <= sc_xa_top_q ? nk : sc_xa_q;
          g_xb_q     <= sc_xb_top_q ? nk : sc_xb_q;
          g_bnd_a_q  <= sc_bnd2_a_q;
          g_bnd_b_q  <= sc_bnd2_b_q;
          g_xa_addr_q <= g_xa_addr_take;
          g_xb_addr_q <= g_xb_addr_take;
        end else if (g_stop) begin
          g_active_q <= 1'b0;
        end else if (g_adv) begin
          g_s_q <= g_s_new;
          if (g_s_new >= g_sk_q) g_sk_q <= g_sk_q + 9'(1 << LB);
          if (g_adv_a) begin
            g_xa_q      <= g_xa_nx;
            g_bnd_a_q   <= bnd_step(cfg_i.a_neg, g_bnd_a_q, na_s);
            g_xa_addr_q <= g_xa_addr_adv;
          end
          if (g_adv_b) begin
            g_xb_q      <= g_xb_nx;
            g_bnd_b_q   <= bnd_step(cfg_i.b_neg, g_bnd_b_q, nb_s);
            g_xb_addr_q <= g_xb_addr_adv;
          end
        end
        if (g_active_q && g_stop) g_bundle_q <= g_bundle_q + 1'b1;
      end
    end

    // The generator's reads: the template at the new s, each crossing table at the boundary
    // after the one now current (on a new bundle: after the first). The crossing addresses are
    // registers, made a boundary ahead: g_x*_addr_take / _adv, the address after the next
    // g_bnd on a new bundle / on a crossing, each from registers only.
    always_comb begin
      logic signed [13:0] sc_i_lo, sc_j;
      sc_i_lo        = 14'(sc_q.i_lo);
      sc_j           = 14'(sc_q.j);
      g_tpl_addr     = nb_take ? sc_s_q[StepW-1:0] : g_s_new[StepW-1:0];
      g_xa_addr      = nb_take ? sc_xa2_addr_q : g_xa_addr_q;
      g_xb_addr      = nb_take ? sc_xb2_addr_q : g_xb_addr_q;
      g_xa_addr_take = bnd_addr(cfg_i.a_neg, bnd_step(cfg_i.a_neg, sc_bnd2_a_q, na_s),
                                sc_i_lo, sc_i_lo + 14'(Lanes - 1));
      g_xb_addr_take = bnd_addr(cfg_i.b_neg, bnd_step(cfg_i.b_neg, sc_bnd2_b_q, nb_s), sc_j, sc_j);
      g_xa_addr_adv  = bnd_addr(cfg_i.a_neg, bnd_step(cfg_i.a_neg, bnd_step(cfg_i.a_neg, g_bnd_a_q, na_s), na_s),
                                g_i_lo, g_i_lo + 14'(Lanes - 1));
      g_xb_addr_adv  = bnd_addr(cfg_i.b_neg, bnd_step(cfg_i.b_neg, bnd_step(cfg_i.b_neg, g_bnd_b_q, nb_s), nb_s),
                                g_jj, g_jj);
    end
    always_ff @(posedge clk_i) begin
      if (nb_take || g_adv) begin
        g_ta_q <= tpl_a_g_q[g_tpl_addr];
        g_tb_q <= tpl_b_g_q[g_tpl_addr];
      end
      if (nb_take || g_adv_a) begin
        g_xa_nx_q     <= cross_a_g_q[g_xa_addr[StepW-1:0]];
        g_xa_nx_top_q <= g_xa_addr[StepW];
      end
      if (nb_take || g_adv_b) begin
        g_xb_nx_q     <= cross_b_g_q[g_xb_addr[StepW-1:0]];
        g_xb_nx_top_q <= g_xb_addr[StepW];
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

    // Stage 1 -> 2: data-only emptiness of both bricks (composite: nz[min] read here, compared
    // with max in the walker).
    logic       s1_static_empty;
    logic [7:0] s1_mm, s1_bound;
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
        default: begin
          e_lo = 1'b0;
          e_hi = 1'b0;
        end
      endcase
      s1_static_empty = e_lo && e_hi;
      if (cfg_i.mode == tvr_pkg::ModeMip) begin
        s1_mm    = (mx_lo > mx_hi) ? mx_lo : mx_hi;
        s1_bound = (mn_lo < mn_hi) ? mn_lo : mn_hi;
      end else begin
        s1_mm    = (mn_lo < mn_hi) ? mn_lo : mn_hi;
        s1_bound = (mx_lo > mx_hi) ? mx_lo : mx_hi;
      end
    end

    logic [7:0] s2_mx_lo_q, s2_mx_hi_q;
    logic [8:0] s2_nz_lo_q, s2_nz_hi_q;   // RAM outputs: nz[min] of both bricks
    always_ff @(posedge clk_i) begin
      if (s1_fire) begin
        s2_q              <= s1_q;
        s2_static_empty_q <= s1_static_empty;
        s2_mm_q           <= s1_mm;
        s2_bound_q        <= s1_bound;
        s2_mx_lo_q        <= s1_bm_lo_q[15:8];
        s2_mx_hi_q        <= s1_bm_hi_q[15:8];
        s2_nz_lo_q        <= nz_lo_q[s1_bm_lo_q[7:0]];
        s2_nz_hi_q        <= nz_hi_q[s1_bm_hi_q[7:0]];
      end
    end
    logic s2_static_empty;
    assign s2_static_empty = (cfg_i.mode == tvr_pkg::ModeComposite)
        ? (s2_nz_lo_q > {1'b0, s2_mx_lo_q}) && (s2_nz_hi_q > {1'b0, s2_mx_hi_q}) : s2_static_empty_q;

    // Stage 2 -> segment queue -> walker. In first hit and composite a run whose bricks are
    // empty is leapt here, without a beat, and never reaches the walker, so a leap costs the
    // walker no cycle: the generator runs up to SegQueue segments ahead of it, leaping while it
    // walks. Every other segment waits in the queue (tvr_fifo_ram: its head, the walker's segment
    // hd_q, from a register).
    logic s2_drop, sq_in_valid, sq_in_ready, hd_valid, hd_pop, hd_static_empty;
    logic [7:0] hd_mm, hd_bound;
    logic [$clog2(SegQueue+1)-1:0] sq_count;
    logic       sq_full, sq_empty;
    assign s2_drop     = s2_valid_q && !s2_kill && (s2_q.kind == SegRun) && s2_static_empty &&
                         (cfg_i.mode == tvr_pkg::ModeFirstHit || cfg_i.mode == tvr_pkg::ModeComposite);
    assign sq_in_valid = s2_valid_q && !s2_kill && !s2_drop;
    // Emptied at a frame's start, and on an abort while the generator is still on the walker's
    // bundle: every queued segment is then that bundle's (s1 and s2 drop theirs).
    logic sq_clear;
    assign sq_clear    = prep_i || g_dead;
    assign s2_pop      = s2_kill || s2_drop || sq_in_ready;
    tvr_fifo_ram #(.Depth(SegQueue), .Width(SegW + 17)) u_seg_queue (
      .clk_i, .rst_ni, .clear_i (sq_clear),
      .in_valid_i (sq_in_valid), .in_ready_o (sq_in_ready),
      .in_data_i ({s2_q, s2_static_empty, s2_mm_q, s2_bound_q}),
      .out_valid_o (hd_valid), .out_ready_i (hd_pop),
      .out_data_o ({hd_q, hd_static_empty, hd_mm, hd_bound}),
      .count_o (sq_count), .full_o (sq_full), .empty_o (sq_empty)
    );

    // ---------------------------------------------------------------- walker
    logic       in_run_q;   // sampling a run: at step w_s_q of segment hd_q
    logic [8:0] w_s_q;

    logic head, stale;
    assign head  = hd_valid && (hd_q.bundle == w_bundle_q);
    assign stale = hd_valid && (hd_q.bundle != w_bundle_q);   // left over from an abort

    logic [8:0] w_s;
    assign w_s = in_run_q ? w_s_q : hd_q.s;

    // Offsets at w_s: the segment's own at its first step, then the walker's template read
    // (made as the run moves on to w_s + 1).
    logic [9:0]         w_ta_q, w_tb_q;   // RAM outputs: tpl_a/b[w_s_q]
    logic [9:0]         w_ta, w_tb;
    logic signed [13:0] w_a_lo;
    logic [8:0]         w_b, w_k;
    assign w_ta   = in_run_q ? w_ta_q : hd_q.ta;
    assign w_tb   = in_run_q ? w_tb_q : hd_q.tb;
    assign w_a_lo = 14'(hd_q.i_lo) + 14'($signed(w_ta));
    assign w_b    = 9'(14'(hd_q.j) + 14'($signed(w_tb)));
    assign w_k    = cfg_i.k_dir ? nk - 9'd1 - w_s : w_s;

    logic fb_match;
    assign fb_match = (fb_bundle_i == w_bundle_q);

    logic [Lanes-1:0] in_vol, lane_done, mask;
    always_comb begin
      for (int unsigned l = 0; l < Lanes; l++) begin
        in_vol[l]    = (w_a_lo + $signed(14'(l)) >= 0) && (w_a_lo + $signed(14'(l)) < na_s);
        lane_done[l] = !hd_q.alive[l] || (fb_match && fb_done_i[l]);
      end
      mask = in_vol & ~lane_done;
    end

    // MIP / MinIP: every lane against both bricks (hd_mm), with its running max / min: the
    // larger (smaller) of the compositor's, a memory latency late, and the walker's own bound
    // own_q. A lane that took a sample in a run has a running max >= the smaller min (MIP;
    // MinIP: a running min <= the larger max) of the run's two bricks, so own_q never passes
    // the lane's true running max / min and a leap it allows leaves the pixel as it is.
    logic [Lanes-1:0] lane_blocks;
    logic [Lanes*8-1:0] own_q;   // per lane; updated below, from the beats taken
    for (genvar l = 0; l < Lanes; l++) begin : g_lane_empty
      logic [7:0] run_max, run_min, fb_mx, fb_mn;
      assign fb_mx   = fb_match ? fb_max_i[l*8 +: 8] : 8'd0;
      assign fb_mn   = fb_match ? fb_min_i[l*8 +: 8] : 8'd255;
      assign run_max = (fb_mx > own_q[l*8 +: 8]) ? fb_mx : own_q[l*8 +: 8];
      assign run_min = (fb_mn < own_q[l*8 +: 8]) ? fb_mn : own_q[l*8 +: 8];
      assign lane_blocks[l] = (cfg_i.mode == tvr_pkg::ModeMip) ? (hd_mm > run_max) : (hd_mm < run_min);
    end
    logic run_empty;
    assign run_empty = (cfg_i.mode == tvr_pkg::ModeMip || cfg_i.mode == tvr_pkg::ModeMinIp)
                     ? !(|lane_blocks) : hd_static_empty;

    logic all_done, is_end_seg, do_leap, run_last, leap_beat, leap_now;
    assign all_done   = &lane_done;
    assign is_end_seg = hd_q.kind == SegEnd;
    assign do_leap    = (hd_q.kind == SegRun) && !in_run_q && run_empty;
    assign run_last   = (w_s + 9'd1) == (hd_q.s + hd_q.n);   // last step of the segment
    // Only average (the steps count) and MinIP (a leaped brick is seen) read a LEAP beat; in
    // the other modes a leap leaves the walker without one.
    assign leap_beat  = cfg_i.mode == tvr_pkg::ModeAverage || cfg_i.mode == tvr_pkg::ModeMinIp;
    assign leap_now   = head && !is_end_seg && !all_done && do_leap;

    logic               dec_valid, dec_ready, dec_fire, early;
    logic [Lanes-1:0]   dec_mask;

    always_comb begin
      dec_valid     = 1'b0;
      early         = 1'b0;
      dec_mask      = mask;
      dec_beat.kind = tvr_pkg::BeatSample;
      dec_beat.last = hd_q.last;
      dec_beat.s    = w_s;
      dec_beat.a    = 11'(w_a_lo);
      dec_beat.b    = w_b;
      dec_beat.k    = w_k;
      dec_beat.n    = hd_q.n;
      if (head) begin
        if (is_end_seg) begin
          dec_valid     = 1'b1;
          dec_beat.kind = tvr_pkg::BeatEnd;
        end else if (all_done) begin
          dec_valid     = 1'b1;
          dec_beat.kind = tvr_pkg::BeatEnd;
          early         = 1'b1;
        end else if (do_leap) begin
          dec_valid     = leap_beat;
          dec_beat.kind = tvr_pkg::BeatLeap;
          dec_mask      = ~lane_done;
        end else begin
          dec_valid = mask != '0;
        end
      end
    end
    assign dec_fire  = dec_valid && dec_ready;
    assign abort     = dec_fire && early;

    // own_q: from "nothing seen" at each bundle's END, then the bound of every run a lane samples
    // (a run's lanes are all inside its two bricks; a single step's need not be).
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) own_q <= '0;
      else for (int unsigned l = 0; l < Lanes; l++) begin
        if (prep_i || (dec_fire && dec_beat.kind == tvr_pkg::BeatEnd))
          own_q[l*8 +: 8] <= (cfg_i.mode == tvr_pkg::ModeMip) ? 8'd0 : 8'd255;
        else if (dec_fire && dec_beat.kind == tvr_pkg::BeatSample && hd_q.kind == SegRun && dec_mask[l]) begin
          if (cfg_i.mode == tvr_pkg::ModeMip) own_q[l*8 +: 8] <= (hd_bound > own_q[l*8 +: 8]) ? hd_bound : own_q[l*8 +: 8];
          else                                own_q[l*8 +: 8] <= (hd_bound < own_q[l*8 +: 8]) ? hd_bound : own_q[l*8 +: 8];
        end
      end
    end

    // The head segment leaves: stale; END / early END / LEAP beat taken; a step (or a run's last
    // step) taken or skipped (no lane to sample).
    logic step_done;
    assign step_done = (hd_q.kind == SegStep) || run_last;
    always_comb begin
      hd_pop = stale;
      if (head) begin
        if (is_end_seg || all_done) hd_pop = dec_fire;
        else if (do_leap) hd_pop = leap_beat ? dec_fire : 1'b1;
        else hd_pop = step_done && (dec_fire || !dec_valid);
      end
    end

    // A run moves on to its next step.
    logic       w_adv;
    logic [8:0] w_s_next;
    assign w_adv    = !hd_pop && head && !is_end_seg && !all_done && !do_leap && hd_q.kind == SegRun &&
                      (dec_fire || !dec_valid);
    assign w_s_next = w_s + 9'd1;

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
        if (hd_pop) in_run_q <= 1'b0;
        else if (w_adv) begin
          in_run_q <= 1'b1;
          w_s_q    <= w_s_next;
        end
      end
    end
    always_ff @(posedge clk_i) begin
      if (w_adv) begin
        w_ta_q <= tpl_a_w_q[w_s_next[StepW-1:0]];
        w_tb_q <= tpl_b_w_q[w_s_next[StepW-1:0]];
      end
    end
  `ifndef SYNTHESIS
    // Simulation check: the walker's offsets are the template's at w_s.
    always_ff @(posedge clk_i) begin
      if (head && !is_end_seg && (w_ta != tpl_a_w_q[w_s[StepW-1:0]] || w_tb != tpl_b_w_q[w_s[StepW-1:0]]))
        $fatal(1, "tvr_leap_traverser: walker offsets at s = %0d are not the template's", w_s);
    end
  `endif

    tvr_skid #(.Width(OutW)) u_out (
      .clk_i, .rst_ni,
      .in_valid_i (dec_valid),
      .in_ready_o (dec_ready),
      .in_data_i  ({dec_beat, dec_mask, hd_q.alive}),
      .out_valid_o,
      .out_ready_i,
      .out_data_o ({out_beat_o, out_mask_o, out_alive_o})
    );

    assign evt_leap_o       = s2_drop || (leap_now && (leap_beat ? dec_fire : 1'b1));
    assign evt_leap_steps_o = s2_drop ? s2_q.n : dec_beat.n;
    assign evt_bundle_o     = dec_fire && (dec_beat.kind == tvr_pkg::BeatEnd);
    assign evt_early_term_o = abort;

    logic unused;
    assign unused = ^{cfg_i, lut_wr_i, sq_count, sq_full, sq_empty, g_a_hi[13:12], g_b[13:9], w_a_lo[13:11], tpl_addr_i, cross_a_addr_i, cross_b_addr_i};
  end else begin : g_no_leap
    // ---------------------------------------------------------------- tables
    // The template (one reader: the walker) and the crossing tables (readers: s_in and s_out
    // of the set-up), each a RAM read synchronously; writes as in g_leap.
    logic [9:0] tpl_a_q [Steps];
    logic [9:0] tpl_b_q [Steps];
    logic [8:0] cross_a_i_q [Steps];
    logic [8:0] cross_b_i_q [Steps];
    logic [8:0] cross_a_o_q [Steps];
    logic [8:0] cross_b_o_q [Steps];

    logic [StepW-1:0] tpl_waddr, cross_a_waddr, cross_b_waddr;
    logic             cross_a_keep, cross_b_keep;
    assign tpl_waddr     = tpl_addr_i[StepW-1:0];
    assign cross_a_waddr = cross_a_addr_i[StepW-1:0];
    assign cross_b_waddr = cross_b_addr_i[StepW-1:0];
    assign cross_a_keep  = cross_a_addr_i < 9'(Steps);
    assign cross_b_keep  = cross_b_addr_i < 9'(Steps);
    always_ff @(posedge clk_i) begin
      if (tpl_we_i) begin
        tpl_a_q[tpl_waddr] <= tpl_a_i;
        tpl_b_q[tpl_waddr] <= tpl_b_i;
      end
      if (cross_a_we_i && cross_a_keep) begin
        cross_a_i_q[cross_a_waddr] <= cross_data_i;
        cross_a_o_q[cross_a_waddr] <= cross_data_i;
      end
      if (cross_b_we_i && cross_b_keep) begin
        cross_b_i_q[cross_b_waddr] <= cross_data_i;
        cross_b_o_q[cross_b_waddr] <= cross_data_i;
      end
    end

    // Nothing to prepare (no nz[]): done the cycle after prep_i.
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) prep_done_o <= 1'b0;
      else         prep_done_o <= prep_i;
    end

    // ---------------------------------------------------------------- set-up
    // One stage: the four crossing reads of [s_start, s_end) (section 4); the walker takes the
    // bundle from here, computing the interval from the RAM outputs.
    logic    sa_valid_q, sa_ready, sa_load, w_take;
    assign sa_ready   = !sa_valid_q || w_take;
    assign in_ready_o = sa_ready;
    assign sa_load    = in_valid_i && sa_ready;

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni)       sa_valid_q <= 1'b0;
      else if (prep_i)   sa_valid_q <= 1'b0;
      else if (sa_ready) sa_valid_q <= sa_load;
    end

    // The addresses of section 4 with hi = lo + P - 1 and y = neg ? lo : -lo:
    //   neg = 0: s_in at cl(-hi) = cl(y + 1 - P),        s_out at cl(Na - lo) = cl(y + Na);
    //   neg = 1: s_in at cl(lo - (Na-1)) = cl(y + 1 - Na), s_out at cl(hi + 1) = cl(y + P);
    // axis b the same with P = 1. As -lo = ~lo + 1, each is cl((neg ? lo : ~lo) + k) with a
    // frame constant k (registered like na, nb): one adder per address.
    logic signed [13:0] k_in_a_q, k_out_a_q, k_in_b_q, k_out_b_q;
    always_ff @(posedge clk_i) begin
      k_in_a_q  <= cfg_i.a_neg ? 14'sd1 - na_s : 14'sd2 - $signed(14'(Lanes));
      k_out_a_q <= cfg_i.a_neg ? $signed(14'(Lanes)) : na_s + 14'sd1;
      k_in_b_q  <= cfg_i.b_neg ? 14'sd1 - nb_s : 14'sd1;
      k_out_b_q <= cfg_i.b_neg ? 14'sd1 : nb_s + 14'sd1;
    end
    logic [CrossW-1:0] sa_in_a_addr, sa_out_a_addr, sa_in_b_addr, sa_out_b_addr;
    always_comb begin
      logic signed [13:0] x_a, x_b;
      x_a           = cfg_i.a_neg ? 14'(in_i_lo_i) : ~(14'(in_i_lo_i));
      x_b           = cfg_i.b_neg ? 14'(in_j_i) : ~(14'(in_j_i));
      sa_in_a_addr  = clamp256(x_a + k_in_a_q);
      sa_out_a_addr = clamp256(x_a + k_out_a_q);
      sa_in_b_addr  = clamp256(x_b + k_in_b_q);
      sa_out_b_addr = clamp256(x_b + k_out_b_q);
    end
    logic [8:0] sa_in_a_q, sa_out_a_q, sa_in_b_q, sa_out_b_q;   // RAM outputs
    logic       sa_in_a_top_q, sa_out_a_top_q, sa_in_b_top_q, sa_out_b_top_q;
    always_ff @(posedge clk_i) begin
      if (sa_load) begin
        sa_q           <= {in_i_lo_i, in_j_i, in_alive_i, in_last_i};
        sa_in_a_q      <= cross_a_i_q[sa_in_a_addr[StepW-1:0]];
        sa_out_a_q     <= cross_a_o_q[sa_out_a_addr[StepW-1:0]];
        sa_in_b_q      <= cross_b_i_q[sa_in_b_addr[StepW-1:0]];
        sa_out_b_q     <= cross_b_o_q[sa_out_b_addr[StepW-1:0]];
        sa_in_a_top_q  <= sa_in_a_addr[StepW];
        sa_out_a_top_q <= sa_out_a_addr[StepW];
        sa_in_b_top_q  <= sa_in_b_addr[StepW];
        sa_out_b_top_q <= sa_out_b_addr[StepW];
      end
    end

    logic [8:0] sa_in_a, sa_out_a, sa_in_b, sa_out_b, sa_s, sa_s_end;
    assign sa_in_a  = sa_in_a_top_q  ? nk : sa_in_a_q;
    assign sa_out_a = sa_out_a_top_q ? nk : sa_out_a_q;
    assign sa_in_b  = sa_in_b_top_q  ? nk : sa_in_b_q;
    assign sa_out_b = sa_out_b_top_q ? nk : sa_out_b_q;
    assign sa_s     = (sa_in_a > sa_in_b) ? sa_in_a : sa_in_b;
    assign sa_s_end = min9(sa_out_a, sa_out_b);

    // ---------------------------------------------------------------- walker
    // One bundle at step w_s_q of [s_start, s_end); w_ta_q / w_tb_q are the template's offsets
    // at w_s_q, read as the walker takes the bundle (at s_start) or moves on (at s + 1).
    logic               w_valid_q;
    logic [8:0]         w_s_q, w_s_end_q;
    logic [9:0]         w_ta_q, w_tb_q;   // RAM outputs: tpl_a/b[w_s_q]
    logic [BundleW-1:0] w_bundle_q;

    logic signed [13:0] w_a_lo;
    logic [8:0]         w_b, w_k;
    assign w_a_lo = 14'(sb_q.i_lo) + 14'($signed(w_ta_q));
    assign w_b    = 9'(14'(sb_q.j) + 14'($signed(w_tb_q)));
    assign w_k    = cfg_i.k_dir ? nk - 9'd1 - w_s_q : w_s_q;

    logic fb_match;
    assign fb_match = (fb_bundle_i == w_bundle_q);

    logic [Lanes-1:0] in_vol, lane_done, mask;
    always_comb begin
      for (int unsigned l = 0; l < Lanes; l++) begin
        in_vol[l]    = (w_a_lo + $signed(14'(l)) >= 0) && (w_a_lo + $signed(14'(l)) < na_s);
        lane_done[l] = !sb_q.alive[l] || (fb_match && fb_done_i[l]);
      end
      mask = in_vol & ~lane_done;
    end

    logic at_end, all_done;
    assign at_end   = w_s_q >= w_s_end_q;
    assign all_done = &lane_done;

    logic               dec_valid, dec_ready, dec_fire, early;
    always_comb begin
      dec_valid     = 1'b0;
      early         = 1'b0;
      dec_beat.kind = tvr_pkg::BeatSample;
      dec_beat.last = sb_q.last;
      dec_beat.s    = w_s_q;
      dec_beat.a    = 11'(w_a_lo);
      dec_beat.b    = w_b;
      dec_beat.k    = w_k;
      dec_beat.n    = 9'd1;
      if (w_valid_q) begin
        if (at_end) begin
          dec_valid     = 1'b1;
          dec_beat.kind = tvr_pkg::BeatEnd;
        end else if (all_done) begin
          dec_valid     = 1'b1;
          dec_beat.kind = tvr_pkg::BeatEnd;
          early         = 1'b1;
        end else begin
          dec_valid = mask != '0;
        end
      end
    end
    assign dec_fire = dec_valid && dec_ready;

    // The bundle ends with its END beat; a step moves on once its SAMPLE is taken (or at once
    // when no lane samples); the next bundle is taken when the walker is empty or ending.
    logic w_end, w_step;
    logic [8:0] w_s_next;
    assign w_end    = dec_fire && (dec_beat.kind == tvr_pkg::BeatEnd);
    assign w_step   = w_valid_q && !at_end && !all_done && (dec_fire || !dec_valid);
    assign w_take   = sa_valid_q && (!w_valid_q || w_end);
    assign w_s_next = w_s_q + 9'd1;

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        w_valid_q  <= 1'b0;
        w_bundle_q <= '0;
        sb_q       <= '0;
        w_s_q      <= '0;
        w_s_end_q  <= '0;
      end else if (prep_i) begin
        w_valid_q  <= 1'b0;
        w_bundle_q <= '0;
      end else begin
        if (w_end) w_bundle_q <= w_bundle_q + 1'b1;
        if (w_take) begin
          w_valid_q <= 1'b1;
          sb_q      <= sa_q;
          w_s_q     <= sa_s;
          w_s_end_q <= sa_s_end;
        end else if (w_end) begin
          w_valid_q <= 1'b0;
        end else if (w_step) begin
          w_s_q <= w_s_next;
        end
      end
    end

    logic [StepW-1:0] w_tpl_addr;
    assign w_tpl_addr = w_take ? sa_s[StepW-1:0] : w_s_next[StepW-1:0];
    always_ff @(posedge clk_i) begin
      if (w_take || w_step) begin
        w_ta_q <= tpl_a_q[w_tpl_addr];
        w_tb_q <= tpl_b_q[w_tpl_addr];
      end
    end
`ifndef SYNTHESIS
    // Simulation check: the walker's offsets are the template's at w_s_q.
    always_ff @(posedge clk_i) begin
      if (w_valid_q && !at_end && (w_ta_q != tpl_a_q[w_s_q[StepW-1:0]] || w_tb_q != tpl_b_q[w_s_q[StepW-1:0]]))
        $fatal(1, "tvr_leap_traverser: walker offsets at s = %0d are not the template's", w_s_q);
    end
`endif

    tvr_skid #(.Width(OutW)) u_out (
      .clk_i, .rst_ni,
      .in_valid_i (dec_valid),
      .in_ready_o (dec_ready),
      .in_data_i  ({dec_beat, mask, sb_q.alive}),
      .out_valid_o,
      .out_ready_i,
      .out_data_o ({out_beat_o, out_mask_o, out_alive_o})
    );

    assign evt_leap_o       = 1'b0;
    assign evt_leap_steps_o = '0;
    assign evt_bundle_o     = w_end;
    assign evt_early_term_o = dec_fire && early;

    assign sc_q  = '0;
    assign g_seg = '0;
    assign s1_q  = '0;
    assign s2_q  = '0;
    assign hd_q  = '0;

    logic unused;
    assign unused = ^{cfg_i, lut_wr_i, bm_we_i, sc_q, g_seg, s1_q, s2_q, hd_q, bm_addr_i, bm_data_i, fb_max_i, fb_min_i, w_a_lo[13:11],
                      tpl_addr_i, cross_a_addr_i, cross_b_addr_i};
  end
endmodule
