// tvr_warp: base-plane image -> viewport (ref/README.md section 9). Twin of tvr::warp_image
//   (ref/include/tvr/warp.h, ref/src/model/warp.cpp).
//   Loads bp_w*bp_h base-plane pixels in raster order, rows bottom-up when WARP_M11 < 0 (the
//   order of tvr_ray_dispatch; {depth16, rgba32} words), and walks the
//   viewport (x, y) with tvr_raster_walk (u, v in 42-bit accumulators, exact for any int32
//   coefficients and viewports up to 1024), emitting {depth, a, b, g, r} per pixel. Depth is
//   the nearest tap's.
//   HasBilinear = 1: the base plane in four banks by (row, column) parity (tvr_ram_1r1w each,
//   ceil(MaxBpH/2) x 2^(clog2(MaxBpW)-1) words): the four taps of a bilinear pixel (or the one
//   of a nearest pixel) fall in four different banks, so one pixel per cycle either way. The
//   walk overlaps the loading: a pixel goes as soon as the rows of its taps have arrived (a
//   pixel whose taps are all outside needs none), so the warp follows the ray caster where
//   the map lets it. Pipeline: taps and weights (4 multipliers 9 x 9), bank read; 16 products
//   w * channel (17 x 8); the sums into a 6-entry output FIFO (credits: no overflow). 3 cycles
//   from a pixel's issue to px_valid_o.
//   HasBilinear = 0: nearest only (cfg_i.bilinear is ignored: the register block of such a
//   build refuses bilinear frames, error 8), one RAM, the walk after the load, no multiplier,
//   no FIFO: a stallable pipeline of 1 pixel per cycle, px_valid_o 1 cycle after the tap.
//   done_o: the last pixel has left and every base-plane pixel has been taken.
//   Expects 2 <= MaxBpH, 1 <= bp_w <= MaxBpW, 1 <= bp_h <= MaxBpH, 1 <= out_w, out_h <= 1024
//   (tvr_csr's errors 3 and 4 keep other frames from starting).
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
  // u, v are kept modulo 2^AccW. With int32 coefficients and x, y < 1024 every tap has
  // |u| <= 2^31 * (1 + 2 * 1023) = 2^42 - 2^31, so no tap other than one near the base plane
  // (|u| < 2^27) has a residue near it: 42 bits decide inside/outside exactly.
  localparam int unsigned AccW  = 42;

  // ---------------------------------------------------------------- loading
  logic            load_q, walk_q, wr_en;
  logic            up;                // rows arrive bottom-up
  logic [ColW-1:0] in_col_q;
  logic [RowW-1:0] in_row_q;          // the row being written; the rows before it are complete
  logic [RowW-1:0] row_first;         // the first row to arrive
  logic [ColW:0]   in_col_next;
  logic [RowW:0]   in_row_next;
  logic            in_last_col, in_last_row;

  // bp_w <= MaxBpW <= 2^ColW, so bp_w fits ColW + 1 bits (bp_h likewise).
  assign up          = cfg_i.warp_m11[31];
  assign row_first   = up ? RowW'(cfg_i.bp_h[RowW:0] - 1'b1) : '0;
  assign in_ready_o  = load_q;
  assign wr_en       = in_valid_i && load_q;
  assign in_col_next = {1'b0, in_col_q} + 1'b1;
  assign in_row_next = up ? {1'b0, in_row_q} - 1'b1 : {1'b0, in_row_q} + 1'b1;
  assign in_last_col = (in_col_next == cfg_i.bp_w[ColW:0]);
  assign in_last_row = up ? (in_row_q == '0) : (in_row_next == cfg_i.bp_h[RowW:0]);

  // ---------------------------------------------------------------- viewport walk
  logic                   bilinear;   // this frame filters (never in a nearest-only build)
  logic                   walk_go;    // the walk may issue a pixel this cycle
  logic                   issue;      // a pixel goes
  logic [2*AccW-1:0]      coord;
  logic signed [AccW-1:0] u_q, v_q;
  logic                   first, last_x, last;
  logic [9:0]             walk_x, walk_y;

  assign bilinear = HasBilinear && cfg_i.bilinear;

  tvr_raster_walk #(.Axes(2), .AccW(AccW)) u_walk (
    .clk_i, .rst_ni, .out_w_i (cfg_i.out_w), .out_h_i (cfg_i.out_h),
    .origin_i ({cfg_i.warp_t1, cfg_i.warp_t0}), .dx_i ({cfg_i.warp_m10, cfg_i.warp_m00}),
    .dy_i ({cfg_i.warp_m11, cfg_i.warp_m01}),
    .load_i (!walk_q && !load_q && start_i), .step_i (issue),
    .coord_o (coord), .x_o (walk_x), .y_o (walk_y), .first_o (first), .last_x_o (last_x), .last_o (last)
  );
  assign u_q = coord[0 +: AccW];
  assign v_q = coord[AccW +: AccW];

  // Tap column (u >> 16) + inc, inc = 0 or 1. As bp_w <= 2^ColW, it is inside iff u >> 16 has
  // no bits above ColW and its low ColW + 1 bits plus inc are below bp_w, or u >> 16 = -1 and
  // inc = 1 (column 0). Rows likewise.
  logic col_hi_zero, row_hi_zero, col_minus1, row_minus1;
  assign col_hi_zero = ~|u_q[AccW-1:17+ColW];
  assign row_hi_zero = ~|v_q[AccW-1:17+RowW];
  assign col_minus1  = &u_q[AccW-1:16];
  assign row_minus1  = &v_q[AccW-1:16];

  // tap0: nearest: (u + 2^15) >> 16; bilinear: u >> 16. tap1 = tap0 + 1 (bilinear only).
  logic            inc0c, inc0r;
  logic [ColW+1:0] col0_lo, col1_lo;
  logic [RowW+1:0] row0_lo, row1_lo;
  logic            col0_in, col1_in, row0_in, row1_in;
  assign inc0c   = !bilinear && u_q[15];
  assign inc0r   = !bilinear && v_q[15];
  assign col0_lo = {1'b0, u_q[16 +: ColW+1]} + (ColW+2)'(inc0c);
  assign row0_lo = {1'b0, v_q[16 +: RowW+1]} + (RowW+2)'(inc0r);
  assign col1_lo = {1'b0, u_q[16 +: ColW+1]} + (ColW+2)'(1);
  assign row1_lo = {1'b0, v_q[16 +: RowW+1]} + (RowW+2)'(1);
  assign col0_in = (col_hi_zero && (col0_lo < {1'b0, cfg_i.bp_w[ColW:0]})) || (inc0c && col_minus1);
  assign row0_in = (row_hi_zero && (row0_lo < {1'b0, cfg_i.bp_h[RowW:0]})) || (inc0r && row_minus1);
  assign col1_in = bilinear && ((col_hi_zero && (col1_lo < {1'b0, cfg_i.bp_w[ColW:0]})) || col_minus1);
  assign row1_in = bilinear && ((row_hi_zero && (row1_lo < {1'b0, cfg_i.bp_h[RowW:0]})) || row_minus1);

  // ---------------------------------------------------------------- control
  logic out_free;      // the output side takes a pixel this cycle (filter-specific)
  logic rows_ready;    // the rows of this pixel's taps have arrived (filter-specific)
  assign issue = walk_go && out_free && rows_ready;

  logic load_done_q, walk_done_q, issued_q, last_out;   // last_out: the frame's last pixel leaves
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      load_q      <= 1'b0;
      walk_q      <= 1'b0;
      in_col_q    <= '0;
      in_row_q    <= '0;
      load_done_q <= 1'b0;
      walk_done_q <= 1'b0;
      issued_q    <= 1'b0;
      done_o      <= 1'b0;
    end else begin
      done_o <= 1'b0;
      if (!walk_q && !load_q && start_i) begin
        load_q      <= 1'b1;
        walk_q      <= 1'b1;
        in_col_q    <= '0;
        in_row_q    <= row_first;
        load_done_q <= 1'b0;
        walk_done_q <= 1'b0;
        issued_q    <= 1'b0;
      end else begin
        if (wr_en) begin
          if (in_last_col) begin
            in_col_q <= '0;
            in_row_q <= in_row_next[RowW-1:0];
            if (in_last_row) begin
              load_q      <= 1'b0;
              load_done_q <= 1'b1;
            end
          end else begin
            in_col_q <= in_col_next[ColW-1:0];
          end
        end
        if (issue && last) issued_q <= 1'b1;
        if (last_out) walk_done_q <= 1'b1;
        if (walk_q && (walk_done_q || last_out) && (load_done_q || (wr_en && in_last_col && in_last_row))) begin
          walk_q <= 1'b0;
          done_o <= 1'b1;
        end
      end
    end
  end

  // ---------------------------------------------------------------- filter and output
  if (HasBilinear) begin : g_bilinear
    localparam int unsigned FifoDepth = 6;
    localparam int unsigned OutW  = 48 + 3;              // {last, eol, sof, depth, rgba}
    localparam int unsigned BColW = (ColW > 1) ? ColW - 1 : 1;
    localparam int unsigned BRowW = (RowW > 1) ? RowW - 1 : 1;
    localparam int unsigned BankDepth = ((MaxBpH + 1) / 2) << BColW;

    logic [2:0] credit_q;               // output FIFO slots not yet promised
    assign walk_go  = walk_q && !issued_q;
    assign out_free = (credit_q != 3'd0);

    // A pixel needs the rows of its inside taps (any column inside); those before in_row_q
    // (below it, or above it when the rows arrive bottom-up) are complete, and they are never
    // the row being written.
    logic any_col_in;
    assign any_col_in = col0_in || col1_in;
    always_comb begin
      rows_ready = load_done_q || !any_col_in || !(row0_in || row1_in);
      if (!rows_ready) begin
        if (up) begin
          if (row0_in) rows_ready = (row0_lo[RowW:0] > {1'b0, in_row_q});
          else         rows_ready = (row1_lo[RowW:0] > {1'b0, in_row_q});
        end else begin
          if (row1_in) rows_ready = (row1_lo[RowW:0] < {1'b0, in_row_q});
          else         rows_ready = (row0_lo[RowW:0] < {1'b0, in_row_q});
        end
      end
    end

    // Bank (pr, pc) holds the pixels of row parity pr and column parity pc. tap0 and tap1 have
    // different parities, so each bank serves one tap: dx = 0 (tap0's column) or 1 (tap1's).
    logic [ColW-1:0] col0, col1;
    logic [RowW-1:0] row0, row1;
    logic [7:0]      fx, fy;
    assign col0 = col0_lo[ColW-1:0];
    assign col1 = col1_lo[ColW-1:0];
    assign row0 = row0_lo[RowW-1:0];
    assign row1 = row1_lo[RowW-1:0];
    assign fx   = bilinear ? u_q[15:8] : 8'd0;
    assign fy   = bilinear ? v_q[15:8] : 8'd0;

    logic [47:0] bank_rd [4];
    logic [3:0]  t_in_q, t_depth_q;
    logic [16:0] t_w_q [4];
    logic        t_valid_q, t_sof_q, t_eol_q, t_end_q;
    for (genvar b = 0; b < 4; b++) begin : g_bank
      localparam bit Pc = b[0];
      localparam bit Pr = b[1];
      logic            dx, dy, t_in;
      logic [ColW-1:0] c;
      logic [RowW-1:0] r;
      logic [8:0]      wx, wy;
      logic [17:0]     wxy;
      assign dx   = (col0[0] != Pc);
      assign dy   = (row0[0] != Pr);
      assign c    = dx ? col1 : col0;
      assign r    = dy ? row1 : row0;
      assign t_in = (dx ? col1_in : col0_in) && (dy ? row1_in : row0_in);
      assign wx   = dx ? {1'b0, fx} : 9'd256 - {1'b0, fx};
      assign wy   = dy ? {1'b0, fy} : 9'd256 - {1'b0, fy};
      assign wxy  = wx * wy;
      tvr_ram_1r1w #(.Depth(BankDepth), .Width(48), .AddrW(BRowW + BColW)) u_bank (
        .clk_i,
        .we_i (wr_en && in_row_q[0] == Pr && in_col_q[0] == Pc),
        .waddr_i ({BRowW'(in_row_q >> 1), BColW'(in_col_q >> 1)}),
        .wdata_i ({in_pixel_i.depth, in_pixel_i.rgba}),
        .re_i (issue), .raddr_i ({BRowW'(r >> 1), BColW'(c >> 1)}), .rdata_o (bank_rd[b])
      );
      always_ff @(posedge clk_i) begin
        if (issue) begin
          t_in_q[b]    <= t_in;
          t_w_q[b]     <= wxy[16:0];
          // The nearest tap of the four is (fx >= 128, fy >= 128); nearest mode: tap0.
          t_depth_q[b] <= (dx == fx[7]) && (dy == fy[7]);
        end
      end
      logic unused_w;
      assign unused_w = wxy[17];
    end

    always_ff @(posedge clk_i) begin
      if (issue) begin
        t_sof_q <= first;
        t_eol_q <= last_x;
        t_end_q <= last;
      end
    end

    // Products (registered), then the sums into the FIFO.
    logic        p_valid_q, p_sof_q, p_eol_q, p_end_q;
    logic [24:0] prod_q [16];            // bank b, channel c at 4b + c
    logic [15:0] p_depth_q;
    logic [15:0] depth_sel;
    always_comb begin
      depth_sel = 16'hFFFF;
      for (int b = 0; b < 4; b++)
        if (t_depth_q[b] && t_in_q[b]) depth_sel = bank_rd[b][47:32];
    end
    always_ff @(posedge clk_i) begin
      if (t_valid_q) begin
        for (int b = 0; b < 4; b++)
          for (int c = 0; c < 4; c++)
            prod_q[4*b+c] <= t_in_q[b] ? t_w_q[b] * bank_rd[b][8*c +: 8] : 25'd0;
        p_depth_q <= depth_sel;
        p_sof_q   <= t_sof_q;
        p_eol_q   <= t_eol_q;
        p_end_q   <= t_end_q;
      end
    end

    logic [OutW-1:0] out_word;
    logic [24:0]     acc [4];
    always_comb begin
      out_word = {p_end_q, p_eol_q, p_sof_q, p_depth_q, 32'd0};
      for (int c = 0; c < 4; c++) begin
        acc[c] = prod_q[c] + prod_q[4+c] + prod_q[8+c] + prod_q[12+c] + 25'd32768;
        out_word[8*c +: 8] = acc[c][23:16];
      end
    end

    // Output FIFO (it never overflows: credits).
    logic            fifo_valid, fifo_pop;
    logic [OutW-1:0] fifo_data;
    logic [2:0]      fifo_count;
    logic            fifo_in_ready, fifo_full, fifo_empty;
    tvr_fifo #(.Depth(FifoDepth), .Width(OutW)) u_out_fifo (
      .clk_i, .rst_ni,
      .in_valid_i (p_valid_q), .in_ready_o (fifo_in_ready), .in_data_i (out_word),
      .out_valid_o (fifo_valid), .out_ready_i (px_ready_i), .out_data_o (fifo_data),
      .count_o (fifo_count), .full_o (fifo_full), .empty_o (fifo_empty)
    );
    assign fifo_pop   = fifo_valid && px_ready_i;
    assign px_valid_o = fifo_valid;
    assign px_data_o  = fifo_data[47:0];
    assign px_sof_o   = fifo_data[48];
    assign px_eol_o   = fifo_data[49];
    assign last_out   = fifo_pop && fifo_data[50];

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        credit_q  <= 3'(FifoDepth);
        t_valid_q <= 1'b0;
        p_valid_q <= 1'b0;
      end else begin
        t_valid_q <= issue;
        p_valid_q <= t_valid_q;
        credit_q  <= credit_q - {2'd0, issue} + {2'd0, fifo_pop};
      end
    end

    logic unused_bilinear;
    assign unused_bilinear = ^{fifo_count, fifo_in_ready, fifo_full, fifo_empty, acc[0][24], acc[0][15:0],
                               acc[1][24], acc[1][15:0], acc[2][24], acc[2][15:0], acc[3][24], acc[3][15:0],
                               row1_lo[RowW+1], col0_lo[ColW], col1_lo[ColW+1:ColW], row0_lo[RowW+1:RowW]};
  end else begin : g_nearest
    // One RAM, the walk after the load; one register stage after the RAM; the whole pipeline
    // stalls while the output waits.
    localparam int unsigned Depth = MaxBpH << ColW;
    logic advance;
    logic d_valid_q, d_inside_q, d_sof_q, d_eol_q, d_end_q;
    logic [47:0] rd_data;

    assign advance    = !d_valid_q || px_ready_i;
    assign walk_go    = walk_q && !issued_q && load_done_q;
    assign out_free   = advance;
    assign rows_ready = 1'b1;

    tvr_ram_1r1w #(.Depth(Depth), .Width(48), .AddrW(RowW + ColW)) u_buf (
      .clk_i,
      .we_i (wr_en), .waddr_i ({in_row_q, in_col_q}), .wdata_i ({in_pixel_i.depth, in_pixel_i.rgba}),
      .re_i (advance), .raddr_i ({row0_lo[RowW-1:0], col0_lo[ColW-1:0]}), .rdata_o (rd_data)
    );

    always_ff @(posedge clk_i) begin
      if (advance) begin
        d_inside_q <= col0_in && row0_in;
        d_sof_q    <= first;
        d_eol_q    <= last_x;
        d_end_q    <= last;
      end
    end

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni)      d_valid_q <= 1'b0;
      else if (advance) d_valid_q <= issue;
    end

    // Outside the base plane: background, depth 0xFFFF and rgba 0.
    assign px_valid_o = d_valid_q;
    assign px_data_o  = d_inside_q ? rd_data : {16'hFFFF, 32'd0};
    assign px_sof_o   = d_sof_q;
    assign px_eol_o   = d_eol_q;
    assign last_out   = d_valid_q && px_ready_i && d_end_q;

    logic unused_nearest;
    assign unused_nearest = ^{col1_in, row1_in, col1_lo, row1_lo, col0_lo[ColW+1:ColW], row0_lo[RowW+1:RowW]};
  end

  // Inputs this stage does not use.
  logic unused;
  assign unused = ^{cfg_i, in_pixel_i.hit_a, in_pixel_i.hit_b, in_pixel_i.hit_k, walk_x, walk_y, u_q[14:0], v_q[14:0]};
endmodule
