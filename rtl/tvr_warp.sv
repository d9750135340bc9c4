// tvr_warp: base-plane image -> viewport (ref/README.md section 9). Twin of tvr::warp_image
//   (ref/include/tvr/warp.h, ref/src/model/warp.cpp).
//   Phase 1 (after start_i): accepts bp_w*bp_h base-plane pixels in raster order into a
//   one-write, one-read RAM of MaxBpH rows of 2^clog2(MaxBpW) words of {depth16, rgba32}.
//   Phase 2: walks the viewport (x, y) with u, v in 42-bit accumulators (exact for any int32
//   coefficients and viewports up to 1024) and emits {depth, a, b, g, r} per pixel.
//   Nearest: 1 tap per pixel; bilinear: 4 taps, one per cycle. Depth is the nearest tap's.
//   HasBilinear = 1: 1 pixel per cycle (nearest), 1 per 4 cycles (bilinear); 2 cycles from
//   the last tap to px_valid_o (through a 4-entry output FIFO). Multipliers: one 9x9
//   (weights), four 17x8 (channels).
//   HasBilinear = 0: nearest only (cfg_i.bilinear is ignored: the register block of such a
//   build refuses bilinear frames, error 8), no multiplier, no FIFO: a stallable pipeline of
//   1 pixel per cycle, px_valid_o 1 cycle after the tap.
//   Expects 1 <= bp_w <= MaxBpW, 1 <= bp_h <= MaxBpH, 1 <= out_w, out_h <= 1024 (tvr_csr's
//   errors 3 and 4 keep other frames from starting).
module tvr_warp #(
  parameter int unsigned MaxBpW      = 512,
  parameter int unsigned MaxBpH      = 512,
  parameter bit          HasBilinear = 1'b1  // 0: nearest only, no multipliers
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  tvr_pkg::cfg_t        cfg_i,
  input  logic                 start_i,
  input  logic                 in_valid_i,
  output logic                 in_ready_o,
  input  tvr_pkg::bp_pixel_t   in_pixel_i,
  output logic                 px_valid_o,
  input  logic                 px_ready_i,
  output logic [47:0]          px_data_o,   // {depth, a, b, g, r}
  output logic                 px_sof_o,
  output logic                 px_eol_o,
  output logic                 done_o
);
  localparam int unsigned ColW  = (MaxBpW > 1) ? $clog2(MaxBpW) : 1;
  localparam int unsigned RowW  = (MaxBpH > 1) ? $clog2(MaxBpH) : 1;
  localparam int unsigned Depth = MaxBpH << ColW;
  localparam int unsigned AddrW = RowW + ColW;
  // u, v are kept modulo 2^AccW. With int32 coefficients and x, y < 1024 every tap has
  // |u| <= 2^31 * (1 + 2 * 1023) = 2^42 - 2^31, so no tap other than one near the base plane
  // (|u| < 2^27) has a residue near it: 42 bits decide inside/outside exactly.
  localparam int unsigned AccW  = 42;

  typedef enum logic [1:0] {StIdle, StLoad, StEmit} state_e;
  state_e state_q;

  // ---------------------------------------------------------------- base-plane buffer
  (* no_rw_check *)  // a read never meets a write: loading and walking are separate phases
  logic [47:0]      buf_q [Depth];
  logic             wr_en, rd_en;
  logic [AddrW-1:0] wr_addr, rd_addr;
  logic [47:0]      rd_data_q;
  logic [ColW-1:0]  in_col_q;
  logic [RowW-1:0]  in_row_q;
  logic [ColW:0]    in_col_next;
  logic [RowW:0]    in_row_next;
  logic             in_last_col, in_last_row;

  // bp_w <= MaxBpW <= 2^ColW, so bp_w fits ColW + 1 bits (bp_h likewise).
  assign in_ready_o  = (state_q == StLoad);
  assign wr_en       = in_valid_i && in_ready_o;
  assign wr_addr     = {in_row_q, in_col_q};
  assign in_col_next = {1'b0, in_col_q} + 1'b1;
  assign in_row_next = {1'b0, in_row_q} + 1'b1;
  assign in_last_col = (in_col_next == cfg_i.bp_w[ColW:0]);
  assign in_last_row = (in_row_next == cfg_i.bp_h[RowW:0]);

  always_ff @(posedge clk_i) begin
    if (wr_en) buf_q[wr_addr] <= {in_pixel_i.depth, in_pixel_i.rgba};
    if (rd_en) rd_data_q <= buf_q[rd_addr];
  end

  // ---------------------------------------------------------------- viewport walk (tap issue)
  logic bilinear;                    // this frame filters (never in a nearest-only build)
  logic [1:0] tap;                   // bilinear tap: bit 0 dx, bit 1 dy (0 when nearest)
  logic tap_fire, last_tap;          // a tap goes this cycle; it is its pixel's last
  logic coord_load, coord_step;

  // The walk starts from T0, T1 at start_i (cfg_i holds still for the whole frame).
  assign bilinear   = HasBilinear && cfg_i.bilinear;
  assign coord_load = (state_q == StIdle) && start_i;
  assign coord_step = tap_fire && last_tap;

  // last_x_q: x = out_w - 1, registered as it selects the adders' operands.
  logic [9:0]  x_q, y_q, x_next;
  logic [10:0] x_next2, y_next;
  logic        last_x_q, last_y, first_q, one_col;

  assign x_next  = x_q + 10'd1;
  assign x_next2 = {1'b0, x_q} + 11'd2;
  assign y_next  = {1'b0, y_q} + 11'd1;
  assign one_col = (cfg_i.out_w[10:0] == 11'd1);
  assign last_y  = (y_next == cfg_i.out_h[10:0]);

  // u, v of the current pixel and of the current row's start. One adder per axis: the next
  // pixel (u + M00, v + M10) or, at the end of a row, the next row's start (ur + M01,
  // vr + M11); the frame's first pixel loads T0, T1 into both (a mux in front of each
  // register, so that it packs with its flip-flop in one iCE40 logic cell).
  logic signed [AccW-1:0] u_q, v_q, ur_q, vr_q, u_base, v_base, u_next, v_next, u_load, v_load;
  logic signed [31:0]     u_inc, v_inc;

  assign u_base = last_x_q ? ur_q : u_q;
  assign v_base = last_x_q ? vr_q : v_q;
  assign u_inc  = last_x_q ? cfg_i.warp_m01 : cfg_i.warp_m00;
  assign v_inc  = last_x_q ? cfg_i.warp_m11 : cfg_i.warp_m10;
  assign u_next = u_base + AccW'(u_inc);
  assign v_next = v_base + AccW'(v_inc);
  assign u_load = AccW'($signed(cfg_i.warp_t0));
  assign v_load = AccW'($signed(cfg_i.warp_t1));

  always_ff @(posedge clk_i) begin
    if (coord_load || coord_step) begin
      u_q <= coord_load ? u_load : u_next;
      v_q <= coord_load ? v_load : v_next;
    end
    if (coord_load || (coord_step && last_x_q)) begin
      // The same values as coord_load ? load : next, selected by another signal, so that
      // synthesis keeps one mux per register instead of sharing one between u_q and ur_q.
      ur_q <= (last_x_q && !coord_load) ? u_next : u_load;
      vr_q <= (last_x_q && !coord_load) ? v_next : v_load;
    end
  end

  // Tap column col = (u >> 16) + inc, inc = u[15] (nearest: (u + 2^15) >> 16) or dx
  // (bilinear). As bp_w <= 2^ColW, col is inside iff u >> 16 has no bits above ColW and its
  // low ColW + 1 bits plus inc are below bp_w, or u >> 16 = -1 and inc = 1 (col = 0).
  // Rows likewise.
  logic          col_inc, row_inc, tap_in;
  logic [ColW+1:0] col_lo;
  logic [RowW+1:0] row_lo;
  logic          col_hi_zero, row_hi_zero, col_minus1, row_minus1, col_in, row_in;

  assign col_inc     = bilinear ? tap[0] : u_q[15];
  assign row_inc     = bilinear ? tap[1] : v_q[15];
  assign col_lo      = {1'b0, u_q[16 +: ColW+1]} + (ColW+2)'(col_inc);
  assign row_lo      = {1'b0, v_q[16 +: RowW+1]} + (RowW+2)'(row_inc);
  assign col_hi_zero = ~|u_q[AccW-1:17+ColW];
  assign row_hi_zero = ~|v_q[AccW-1:17+RowW];
  assign col_minus1  = &u_q[AccW-1:16];
  assign row_minus1  = &v_q[AccW-1:16];
  assign col_in = (col_hi_zero && (col_lo < {1'b0, cfg_i.bp_w[ColW:0]})) || (col_inc && col_minus1);
  assign row_in = (row_hi_zero && (row_lo < {1'b0, cfg_i.bp_h[RowW:0]})) || (row_inc && row_minus1);
  assign tap_in  = col_in && row_in;
  assign rd_addr = {row_lo[RowW-1:0], col_lo[ColW-1:0]};

  // ---------------------------------------------------------------- control
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q  <= StIdle;
      in_col_q <= '0;
      in_row_q <= '0;
      x_q      <= '0;
      y_q      <= '0;
      last_x_q <= 1'b0;
      first_q  <= 1'b0;
    end else begin
      unique case (state_q)
        StIdle: begin
          if (start_i) begin
            state_q  <= StLoad;
            in_col_q <= '0;
            in_row_q <= '0;
            x_q      <= '0;
            y_q      <= '0;
            last_x_q <= one_col;
            first_q  <= 1'b1;
          end
        end
        StLoad: begin
          if (wr_en) begin
            if (in_last_col) begin
              in_col_q <= '0;
              in_row_q <= in_row_next[RowW-1:0];
              if (in_last_row) state_q <= StEmit;
            end else begin
              in_col_q <= in_col_next[ColW-1:0];
            end
          end
        end
        StEmit: begin
          if (coord_step) begin
            first_q <= 1'b0;
            if (last_x_q) begin
              x_q    <= '0;
              y_q    <= y_next[9:0];
              last_x_q <= one_col;
              if (last_y) state_q <= StIdle;
            end else begin
              x_q    <= x_next;
              last_x_q <= (x_next2 == cfg_i.out_w[10:0]);
            end
          end
        end
        default: state_q <= StIdle;
      endcase
    end
  end

  // ---------------------------------------------------------------- filter and output
  if (HasBilinear) begin : g_bilinear
    localparam int unsigned FifoDepth = 4;
    localparam int unsigned OutW = 48 + 3;  // {last, eol, sof, depth, rgba}

    logic [1:0] tap_q;
    logic [2:0] credit_q;                   // output FIFO slots not yet promised

    assign tap      = tap_q;
    assign rd_en    = 1'b1;
    assign last_tap = !bilinear || (tap_q == 2'd3);
    // A pixel's last tap needs a free output slot; the others always go.
    assign tap_fire = (state_q == StEmit) && (!last_tap || credit_q != 3'd0);

    logic [7:0]  fx, fy;
    logic        depth_tap;
    logic [8:0]  wx, wy;
    logic [17:0] wxy;
    logic [16:0] weight;

    assign fx  = u_q[15:8];
    assign fy  = v_q[15:8];
    assign wx  = tap_q[0] ? {1'b0, fx} : 9'd256 - {1'b0, fx};
    assign wy  = tap_q[1] ? {1'b0, fy} : 9'd256 - {1'b0, fy};
    assign wxy = wx * wy;
    assign weight = bilinear ? wxy[16:0] : 17'h10000;
    // The nearest tap of the four is (fx >= 128, fy >= 128).
    assign depth_tap = !bilinear || (tap_q == {fy[7], fx[7]});

    // Accumulate (data stage).
    logic        d_valid_q, d_inside_q, d_first_q, d_last_q, d_depth_q, d_sof_q, d_eol_q, d_end_q;
    logic [16:0] d_weight_q;
    logic [24:0] acc_q [4];
    logic [24:0] acc_d [4];
    logic [15:0] depth_q, depth_d;
    logic        out_push;
    logic [OutW-1:0] out_word;

    logic [24:0] contrib [4];
    logic [24:0] rounded [4];
    always_comb begin
      for (int c = 0; c < 4; c++) begin
        contrib[c] = d_inside_q ? d_weight_q * rd_data_q[8*c +: 8] : 25'd0;
        acc_d[c] = (d_first_q ? 25'd0 : acc_q[c]) + contrib[c];
      end
      depth_d = depth_q;
      if (d_depth_q) depth_d = d_inside_q ? rd_data_q[47:32] : 16'hFFFF;
    end

    assign out_push = d_valid_q && d_last_q;
    always_comb begin
      out_word = {d_end_q, d_eol_q, d_sof_q, depth_d, 32'd0};
      for (int c = 0; c < 4; c++) begin
        rounded[c] = acc_d[c] + 25'd32768;
        out_word[8*c +: 8] = rounded[c][23:16];
      end
    end

    always_ff @(posedge clk_i) begin
      if (d_valid_q) begin
        for (int c = 0; c < 4; c++) acc_q[c] <= acc_d[c];
        depth_q <= depth_d;
      end
      if (tap_fire) begin
        d_inside_q <= tap_in;
        d_first_q  <= !bilinear || (tap_q == 2'd0);
        d_last_q   <= last_tap;
        d_depth_q  <= depth_tap;
        d_weight_q <= weight;
        d_sof_q    <= first_q;
        d_eol_q    <= last_x_q;
        d_end_q    <= last_x_q && last_y;
      end
    end

    // Output FIFO (it never overflows: credits).
    logic            fifo_valid, fifo_pop;
    logic [OutW-1:0] fifo_data;
    logic [2:0]      fifo_count;
    logic            fifo_in_ready, fifo_full, fifo_empty;

    tvr_fifo #(.Depth(FifoDepth), .Width(OutW)) u_out_fifo (
      .clk_i, .rst_ni,
      .in_valid_i (out_push), .in_ready_o (fifo_in_ready), .in_data_i (out_word),
      .out_valid_o (fifo_valid), .out_ready_i (px_ready_i), .out_data_o (fifo_data),
      .count_o (fifo_count), .full_o (fifo_full), .empty_o (fifo_empty)
    );
    assign fifo_pop   = fifo_valid && px_ready_i;
    assign px_valid_o = fifo_valid;
    assign px_data_o  = fifo_data[47:0];
    assign px_sof_o   = fifo_data[48];
    assign px_eol_o   = fifo_data[49];

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        tap_q     <= '0;
        credit_q  <= 3'(FifoDepth);
        d_valid_q <= 1'b0;
        done_o    <= 1'b0;
      end else begin
        done_o    <= fifo_pop && fifo_data[50];
        d_valid_q <= tap_fire;
        credit_q  <= credit_q - {2'd0, tap_fire && last_tap} + {2'd0, fifo_pop};
        if (coord_load) tap_q <= '0;
        else if (tap_fire) tap_q <= last_tap ? 2'd0 : tap_q + 2'd1;
      end
    end

    logic unused_bilinear;
    assign unused_bilinear = ^{wxy[17], fifo_count, fifo_in_ready, fifo_full, fifo_empty};
  end else begin : g_nearest
    // One register stage after the RAM; the whole pipeline stalls while the output waits.
    logic advance;
    logic d_valid_q, d_inside_q, d_sof_q, d_eol_q, d_end_q;

    assign advance  = !d_valid_q || px_ready_i;
    assign tap      = 2'd0;
    assign rd_en    = advance;
    assign last_tap = 1'b1;
    assign tap_fire = (state_q == StEmit) && advance;

    always_ff @(posedge clk_i) begin
      if (advance) begin
        d_inside_q <= tap_in;
        d_sof_q    <= first_q;
        d_eol_q    <= last_x_q;
        d_end_q    <= last_x_q && last_y;
      end
    end

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        d_valid_q <= 1'b0;
        done_o    <= 1'b0;
      end else begin
        done_o <= d_valid_q && px_ready_i && d_end_q;
        if (advance) d_valid_q <= tap_fire;
      end
    end

    // Outside the base plane: background, depth 0xFFFF and rgba 0.
    assign px_valid_o = d_valid_q;
    assign px_data_o  = d_inside_q ? rd_data_q : {16'hFFFF, 32'd0};
    assign px_sof_o   = d_sof_q;
    assign px_eol_o   = d_eol_q;
  end

  // Inputs this stage does not use.
  logic unused;
  assign unused = ^{cfg_i, in_pixel_i.hit_a, in_pixel_i.hit_b, in_pixel_i.hit_k};
endmodule
