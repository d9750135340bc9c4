// tvr_leap_traverser: walks each bundle of P rays along the ray template, leaping empty bricks
//   (ref/README.md sections 4-5). Holds the template RAMs tpl_a/tpl_b (256 x 10), the crossing
//   tables cross_a/cross_b (257 x 9, written by tvr_template_gen), the brick map (written by
//   tvr_brick_scan, read synchronously) and the prefix count pc[257] of TF alpha > 0 (built by
//   prep_i from the alpha bits of the TF LUT writes, 257 cycles).
//   in : bundle (i_lo, j, alive lanes, last) from tvr_ray_dispatch, valid/ready
//   out: SAMPLE / LEAP / END beats (tvr_pkg::ray_beat_t + lane mask + alive lanes) through a
//        skid register to tvr_addr_unit.
//   Timing: bundle set-up 3 cycles; one SAMPLE beat per cycle while walking; with leaping on,
//   a brick check costs 3 cycles (4 when it leaps) per run of steps in_vol the same bricks.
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

  // ---------------------------------------------------------------- tables
  logic [9:0]  tpl_a_q [256];
  logic [9:0]  tpl_b_q [256];
  logic [8:0]  cross_a_q [257];
  logic [8:0]  cross_b_q [257];
  logic [15:0] bm_q [BmDepth];
  logic [8:0]  pc_q [257];
  logic [255:0] alpha_nz_q;

  always_ff @(posedge clk_i) begin
    if (tpl_we_i) begin
      tpl_a_q[tpl_addr_i] <= tpl_a_i;
      tpl_b_q[tpl_addr_i] <= tpl_b_i;
    end
    if (cross_a_we_i) cross_a_q[cross_a_addr_i] <= cross_data_i;
    if (cross_b_we_i) cross_b_q[cross_b_addr_i] <= cross_data_i;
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
  logic [BrickW:0] nbx, nby;      // bricks along x, y: 1..2^BrickW (32 for a dim of 256)
  always_comb begin
    unique case (cfg_i.k_axis)
      2'd0:    begin na = {1'b0, cfg_i.ny_m1}; nb = {1'b0, cfg_i.nz_m1}; nk = {1'b0, cfg_i.nx_m1}; end
      2'd1:    begin na = {1'b0, cfg_i.nz_m1}; nb = {1'b0, cfg_i.nx_m1}; nk = {1'b0, cfg_i.ny_m1}; end
      default: begin na = {1'b0, cfg_i.nx_m1}; nb = {1'b0, cfg_i.ny_m1}; nk = {1'b0, cfg_i.nz_m1}; end
    endcase
    na = na + 9'd1;
    nb = nb + 9'd1;
    nk = nk + 9'd1;
    nbx = (BrickW+1)'(cfg_i.nx_m1 >> LB) + (BrickW+1)'(1);
    nby = (BrickW+1)'(cfg_i.ny_m1 >> LB) + (BrickW+1)'(1);
  end

  // clamp(t, 0, 256)
  function automatic logic [8:0] clamp256(input logic signed [13:0] t);
    if (t < 0) clamp256 = 9'd0;
    else if (t > 14'sd256) clamp256 = 9'd256;
    else clamp256 = t[8:0];
  endfunction

  // ---------------------------------------------------------------- walk state
  typedef enum logic [2:0] {StIdle, StSetupIn, StSetupOut, StWalk, StCheck, StBrickLo,
                            StBrickHi, StLeap} state_e;
  state_e state_q;

  logic signed [11:0] i_lo_q, j_q;
  logic [Lanes-1:0]   alive_q;
  logic               last_q;
  logic [8:0]         s_q, s_end_q, s_in_a_q, s_in_b_q, run_end_q, s_next_q;
  logic [BundleW-1:0] bundle_q;
  logic [BmAddrW-1:0] bm_hi_addr_q;
  logic               empty_lo_q;
  logic [15:0]        bm_rdata_q;

  logic signed [13:0] i_lo, i_hi, jj;
  assign i_lo = 14'(i_lo_q);
  assign i_hi = 14'(i_lo_q) + 14'(Lanes - 1);
  assign jj   = 14'(j_q);

  // The current step's voxel coordinates.
  logic signed [13:0] a_lo, a_hi, b_cur;
  logic [8:0]         k_cur;
  assign a_lo  = i_lo + 14'($signed(tpl_a_q[s_q[7:0]]));
  assign a_hi  = a_lo + 14'(Lanes - 1);
  assign b_cur = jj + 14'($signed(tpl_b_q[s_q[7:0]]));
  assign k_cur = cfg_i.k_dir ? nk - 9'd1 - s_q : s_q;

  logic fb_match;
  assign fb_match = (fb_bundle_i == bundle_q);

  logic [Lanes-1:0] in_vol, lane_done, mask;
  always_comb begin
    for (int unsigned l = 0; l < Lanes; l++) begin
      in_vol[l]    = (a_lo + $signed(14'(l)) >= 0) && (a_lo + $signed(14'(l)) < $signed({5'd0, na}));
      lane_done[l] = !alive_q[l] || (fb_match && fb_done_i[l]);
    end
    mask = in_vol & ~lane_done;
  end

  logic finished, want_check;
  assign finished   = (s_q >= s_end_q) || (&lane_done);
  assign want_check = cfg_i.leap && (&in_vol) && (s_q >= run_end_q);

  // ---------------------------------------------------------------- crossing reads
  logic [8:0] xa_addr, xb_addr, xa, xb;
  logic signed [13:0] t_a, t_b, na_s, nb_s;
  assign na_s = $signed({5'd0, na});
  assign nb_s = $signed({5'd0, nb});
  always_comb begin
    // brick boundary ahead of the leading lane (section 5)
    if (!cfg_i.a_neg) begin
      t_a = ((a_hi >>> LB) + 14'sd1) <<< LB;
      if (t_a > na_s) t_a = na_s;
    end else begin
      t_a = ((a_lo >>> LB) <<< LB) - 14'sd1;
    end
    if (!cfg_i.b_neg) begin
      t_b = ((b_cur >>> LB) + 14'sd1) <<< LB;
      if (t_b > nb_s) t_b = nb_s;
    end else begin
      t_b = ((b_cur >>> LB) <<< LB) - 14'sd1;
    end
    unique case (state_q)
      StSetupIn: begin
        xa_addr = cfg_i.a_neg ? clamp256(i_lo - (na_s - 14'sd1)) : clamp256(-i_hi);
        xb_addr = cfg_i.b_neg ? clamp256(jj - (nb_s - 14'sd1)) : clamp256(-jj);
      end
      StSetupOut: begin
        xa_addr = cfg_i.a_neg ? clamp256(i_hi + 14'sd1) : clamp256(na_s - i_lo);
        xb_addr = cfg_i.b_neg ? clamp256(jj + 14'sd1) : clamp256(nb_s - jj);
      end
      default: begin
        xa_addr = cfg_i.a_neg ? clamp256(i_lo - t_a) : clamp256(t_a - i_hi);
        xb_addr = cfg_i.b_neg ? clamp256(jj - t_b) : clamp256(t_b - jj);
      end
    endcase
  end
  assign xa = cross_a_q[xa_addr];
  assign xb = cross_b_q[xb_addr];

  logic [8:0] s_k, s_next;
  always_comb begin
    if (!cfg_i.k_dir) s_k = 9'(((k_cur >> LB) + 9'd1) << LB);
    else              s_k = nk - 9'((k_cur >> LB) << LB);
    s_next = s_end_q;
    if (s_k < s_next) s_next = s_k;
    if (xa < s_next)  s_next = xa;
    if (xb < s_next)  s_next = xb;
    if (s_next <= s_q) s_next = s_q + 9'd1;   // never stall (cannot happen on valid tables)
  end

  // ---------------------------------------------------------------- brick map
  // (a, b, k) brick -> (x, y, z) brick -> address bx + nbx*(by + nby*bz).
  function automatic logic [BmAddrW-1:0] brick_addr(input logic [BrickW-1:0] ba,
      input logic [BrickW-1:0] bb, input logic [BrickW-1:0] bk, input logic [1:0] k_axis,
      input logic [BrickW:0] nbx_f, input logic [BrickW:0] nby_f);
    logic [BrickW-1:0] bx, by, bz;
    unique case (k_axis)
      2'd0:    begin bx = bk; by = ba; bz = bb; end
      2'd1:    begin bx = bb; by = bk; bz = ba; end
      default: begin bx = ba; by = bb; bz = bk; end
    endcase
    brick_addr = BmAddrW'(bx) + BmAddrW'(nbx_f) * (BmAddrW'(by) + BmAddrW'(nby_f) * BmAddrW'(bz));
  endfunction

  logic [BrickW-1:0] br_a_lo, br_a_hi, br_b, br_k;
  assign br_a_lo = BrickW'(a_lo >>> LB);
  assign br_a_hi = BrickW'(a_hi >>> LB);
  assign br_b    = BrickW'(b_cur >>> LB);
  assign br_k    = BrickW'(k_cur >> LB);

  logic [BmAddrW-1:0] bm_raddr;
  assign bm_raddr = (state_q == StCheck)
      ? brick_addr(br_a_lo, br_b, br_k, cfg_i.k_axis, nbx, nby) : bm_hi_addr_q;
  always_ff @(posedge clk_i) bm_rdata_q <= bm_q[bm_raddr];

  // Is the brick just read empty for the lanes that use it (hi = 0: lower brick)?
  logic [7:0] bmin, bmax;
  assign bmin = bm_rdata_q[7:0];
  assign bmax = bm_rdata_q[15:8];
  logic [8:0] pc_hi, pc_lo;
  assign pc_hi = pc_q[{1'b0, bmax} + 9'd1];
  assign pc_lo = pc_q[{1'b0, bmin}];

  // MIP / MinIP: a lane that could still change in this brick. Every lane is checked against
  // both bricks, since a lane may move from one to the other during the leap.
  logic [Lanes-1:0] lane_blocks;
  for (genvar l = 0; l < Lanes; l++) begin : g_lane_empty
    logic [7:0] run_max, run_min;
    assign run_max = fb_match ? fb_max_i[l*8 +: 8] : 8'd0;
    assign run_min = fb_match ? fb_min_i[l*8 +: 8] : 8'd255;
    assign lane_blocks[l] = (cfg_i.mode == tvr_pkg::ModeMip) ? (bmax > run_max) : (bmin < run_min);
  end

  logic brick_is_empty;
  always_comb begin
    unique case (cfg_i.mode)
      tvr_pkg::ModeFirstHit:  brick_is_empty = bmax < cfg_i.threshold;
      tvr_pkg::ModeAverage:   brick_is_empty = bmax == 8'd0;
      tvr_pkg::ModeMip,
      tvr_pkg::ModeMinIp:     brick_is_empty = !(|lane_blocks);
      tvr_pkg::ModeComposite: brick_is_empty = pc_hi == pc_lo;
      default:                brick_is_empty = 1'b0;
    endcase
  end

  // ---------------------------------------------------------------- beat output
  logic               dec_valid, dec_ready;
  tvr_pkg::ray_beat_t dec_beat;
  logic [Lanes-1:0]   dec_mask;

  always_comb begin
    dec_valid   = 1'b0;
    dec_mask    = mask;
    dec_beat.kind = tvr_pkg::BeatSample;
    dec_beat.last = last_q;
    dec_beat.s    = s_q;
    dec_beat.a    = 11'(a_lo);
    dec_beat.b    = 9'(b_cur);
    dec_beat.k    = k_cur;
    dec_beat.n    = s_next_q - s_q;
    if (state_q == StWalk) begin
      if (finished) begin
        dec_valid     = 1'b1;
        dec_beat.kind = tvr_pkg::BeatEnd;
      end else if (!want_check && mask != '0) begin
        dec_valid = 1'b1;
      end
    end else if (state_q == StLeap) begin
      dec_valid     = 1'b1;
      dec_beat.kind = tvr_pkg::BeatLeap;
      dec_mask      = ~lane_done;
    end
  end

  logic dec_fire;
  assign dec_fire = dec_valid && dec_ready;

  tvr_skid #(.Width(OutW)) u_out (
    .clk_i, .rst_ni,
    .in_valid_i (dec_valid),
    .in_ready_o (dec_ready),
    .in_data_i  ({dec_beat, dec_mask, alive_q}),
    .out_valid_o,
    .out_ready_i,
    .out_data_o ({out_beat_o, out_mask_o, out_alive_o})
  );

  assign in_ready_o = (state_q == StIdle) && !pc_busy_q;

  assign evt_leap_o       = dec_fire && (state_q == StLeap);
  assign evt_leap_steps_o = dec_beat.n;
  assign evt_bundle_o     = dec_fire && (dec_beat.kind == tvr_pkg::BeatEnd);
  assign evt_early_term_o = evt_bundle_o && (s_q < s_end_q);

  // ---------------------------------------------------------------- control
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q      <= StIdle;
      bundle_q     <= '0;
      i_lo_q       <= '0;
      j_q          <= '0;
      alive_q      <= '0;
      last_q       <= 1'b0;
      s_q          <= '0;
      s_end_q      <= '0;
      s_in_a_q     <= '0;
      s_in_b_q     <= '0;
      run_end_q    <= '0;
      s_next_q     <= '0;
      bm_hi_addr_q <= '0;
      empty_lo_q   <= 1'b0;
    end else begin
      if (prep_i) bundle_q <= '0;
      unique case (state_q)
        StIdle: if (in_valid_i && in_ready_o) begin
          i_lo_q  <= in_i_lo_i;
          j_q     <= in_j_i;
          alive_q <= in_alive_i;
          last_q  <= in_last_i;
          state_q <= StSetupIn;
        end
        StSetupIn: begin
          s_in_a_q <= xa;
          s_in_b_q <= xb;
          state_q  <= StSetupOut;
        end
        StSetupOut: begin
          s_q       <= (s_in_a_q > s_in_b_q) ? s_in_a_q : s_in_b_q;
          s_end_q   <= (xa < xb) ? xa : xb;
          run_end_q <= '0;
          state_q   <= StWalk;
        end
        StWalk: begin
          if (finished) begin
            if (dec_ready) begin
              state_q  <= StIdle;
              bundle_q <= bundle_q + 1'b1;
            end
          end else if (want_check) begin
            state_q <= StCheck;
          end else if (mask == '0 || dec_ready) begin
            s_q <= s_q + 9'd1;
          end
        end
        StCheck: begin
          s_next_q     <= s_next;
          bm_hi_addr_q <= brick_addr(br_a_hi, br_b, br_k, cfg_i.k_axis, nbx, nby);
          state_q <= StBrickLo;
        end
        StBrickLo: begin
          empty_lo_q <= brick_is_empty;
          state_q    <= StBrickHi;
        end
        StBrickHi: begin
          if (empty_lo_q && brick_is_empty) begin
            state_q <= StLeap;
          end else begin
            run_end_q <= s_next_q;
            state_q   <= StWalk;
          end
        end
        StLeap: if (dec_ready) begin
          s_q     <= s_next_q;
          state_q <= StWalk;
        end
        default: state_q <= StIdle;
      endcase
    end
  end

  logic unused;
  assign unused = ^{cfg_i, lut_wr_i, a_hi[13:12], br_a_hi};
endmodule
