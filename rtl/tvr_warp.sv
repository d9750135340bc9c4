// tvr_warp: base-plane image -> viewport (ref/README.md section 9). Twin of tvr::warp_image
//   (ref/include/tvr/warp.h, ref/src/warp.cpp).
//   Phase 1 (after start_i): accepts bp_w*bp_h base-plane pixels in raster order into a
//   one-write, one-read RAM of MaxBpH rows of 2^clog2(MaxBpW) words of {depth16, rgba32}.
//   Phase 2: walks the viewport (x, y) with u, v kept as 48-bit accumulators (exact for any
//   int32 coefficients and viewports up to 1024) and emits {depth, a, b, g, r} per pixel.
//   Nearest: 1 tap (weight 2^16) per pixel; bilinear: 4 taps, one per cycle. Depth is the
//   nearest tap's. Throughput: 1 pixel per cycle (nearest), 1 per 4 cycles (bilinear);
//   latency: 2 cycles from the last tap to px_valid_o. Multipliers: one 9x9 (weights), four
//   17x8 (channels).
module tvr_warp #(
  parameter int unsigned MaxBpW = 512,
  parameter int unsigned MaxBpH = 512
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
  localparam int unsigned FifoDepth = 4;
  localparam int unsigned OutW = 48 + 3;  // {last, eol, sof, depth, rgba}

  typedef enum logic [1:0] {StIdle, StLoad, StEmit} state_e;
  state_e state_q;

  // ---------------------------------------------------------------- base-plane buffer
  logic [47:0]      buf_q [Depth];
  logic             wr_en;
  logic [AddrW-1:0] wr_addr, rd_addr;
  logic [47:0]      rd_data_q;
  logic [ColW-1:0]  in_col_q;
  logic [RowW-1:0]  in_row_q;
  logic             in_last_col, in_last_row;

  assign in_ready_o  = (state_q == StLoad);
  assign wr_en       = in_valid_i && in_ready_o;
  assign wr_addr     = {in_row_q, in_col_q};
  assign in_last_col = (32'(in_col_q) == {16'd0, cfg_i.bp_w} - 32'd1);
  assign in_last_row = (32'(in_row_q) == {16'd0, cfg_i.bp_h} - 32'd1);

  always_ff @(posedge clk_i) begin
    if (wr_en) buf_q[wr_addr] <= {in_pixel_i.depth, in_pixel_i.rgba};
    rd_data_q <= buf_q[rd_addr];
  end

  // ---------------------------------------------------------------- viewport walk (tap issue)
  logic signed [47:0] u_q, v_q, ur_q, vr_q;   // current pixel, start of the current row
  logic [9:0]  x_q, y_q;
  logic [1:0]  tap_q;                        // bilinear tap: bit 0 dx, bit 1 dy
  logic [2:0]  credit_q;                     // output FIFO slots not yet promised
  logic        last_x, last_y, last_tap, tap_fire;

  assign last_x   = ({22'd0, x_q} == {16'd0, cfg_i.out_w} - 32'd1);
  assign last_y   = ({22'd0, y_q} == {16'd0, cfg_i.out_h} - 32'd1);
  assign last_tap = !cfg_i.bilinear || (tap_q == 2'd3);
  // A pixel's last tap needs a free output slot; the others always go.
  assign tap_fire = (state_q == StEmit) && (!last_tap || credit_q != 3'd0);

  // Tap coordinates: nearest rounds, bilinear floors and adds (dx, dy).
  logic signed [47:0] u_round, v_round;
  logic signed [31:0] col_s, row_s;
  logic [7:0]  fx, fy;
  logic        tap_in, depth_tap;
  logic [8:0]  wx, wy;
  logic [17:0] wxy;
  logic [16:0] weight;

  assign u_round = u_q + 48'sd32768;
  assign v_round = v_q + 48'sd32768;
  assign fx = u_q[15:8];
  assign fy = v_q[15:8];
  always_comb begin
    if (cfg_i.bilinear) begin
      col_s = u_q[47:16] + {31'd0, tap_q[0]};
      row_s = v_q[47:16] + {31'd0, tap_q[1]};
    end else begin
      col_s = u_round[47:16];
      row_s = v_round[47:16];
    end
  end
  assign tap_in = (col_s >= 0) && (row_s >= 0) &&
                  (col_s < $signed({16'd0, cfg_i.bp_w})) && (row_s < $signed({16'd0, cfg_i.bp_h}));
  assign rd_addr = {row_s[RowW-1:0], col_s[ColW-1:0]};
  assign wx  = tap_q[0] ? {1'b0, fx} : 9'd256 - {1'b0, fx};
  assign wy  = tap_q[1] ? {1'b0, fy} : 9'd256 - {1'b0, fy};
  assign wxy = wx * wy;
  assign weight = cfg_i.bilinear ? wxy[16:0] : 17'h10000;
  // The nearest tap of the four is (fx >= 128, fy >= 128).
  assign depth_tap = !cfg_i.bilinear || (tap_q == {fy[7], fx[7]});

  // ---------------------------------------------------------------- accumulate (data stage)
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
  end

  // ---------------------------------------------------------------- output FIFO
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

  // ---------------------------------------------------------------- control
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q   <= StIdle;
      in_col_q  <= '0;
      in_row_q  <= '0;
      x_q       <= '0;
      y_q       <= '0;
      tap_q     <= '0;
      credit_q  <= 3'(FifoDepth);
      d_valid_q <= 1'b0;
      done_o    <= 1'b0;
    end else begin
      done_o    <= fifo_pop && fifo_data[50];
      d_valid_q <= tap_fire;
      credit_q  <= credit_q - {2'd0, tap_fire && last_tap} + {2'd0, fifo_pop};
      unique case (state_q)
        StIdle: begin
          if (start_i) begin
            state_q  <= StLoad;
            in_col_q <= '0;
            in_row_q <= '0;
          end
        end
        StLoad: begin
          if (wr_en) begin
            if (in_last_col) begin
              in_col_q <= '0;
              in_row_q <= in_row_q + 1'b1;
              if (in_last_row) begin
                state_q <= StEmit;
                x_q     <= '0;
                y_q     <= '0;
                tap_q   <= '0;
              end
            end else begin
              in_col_q <= in_col_q + 1'b1;
            end
          end
        end
        StEmit: begin
          if (tap_fire) begin
            tap_q <= last_tap ? 2'd0 : tap_q + 2'd1;
            if (last_tap) begin
              if (last_x) begin
                x_q <= '0;
                y_q <= y_q + 10'd1;
                if (last_y) state_q <= StIdle;
              end else begin
                x_q <= x_q + 10'd1;
              end
            end
          end
        end
        default: state_q <= StIdle;
      endcase
    end
  end

  // Datapath registers: coordinates and the tap in flight.
  always_ff @(posedge clk_i) begin
    if (state_q == StLoad && wr_en && in_last_col && in_last_row) begin
      u_q  <= 48'(cfg_i.warp_t0);
      v_q  <= 48'(cfg_i.warp_t1);
      ur_q <= 48'(cfg_i.warp_t0);
      vr_q <= 48'(cfg_i.warp_t1);
    end else if (tap_fire && last_tap) begin
      if (last_x) begin
        u_q  <= ur_q + 48'(cfg_i.warp_m01);
        v_q  <= vr_q + 48'(cfg_i.warp_m11);
        ur_q <= ur_q + 48'(cfg_i.warp_m01);
        vr_q <= vr_q + 48'(cfg_i.warp_m11);
      end else begin
        u_q <= u_q + 48'(cfg_i.warp_m00);
        v_q <= v_q + 48'(cfg_i.warp_m10);
      end
    end
    if (tap_fire) begin
      d_inside_q <= tap_in;
      d_first_q  <= !cfg_i.bilinear || (tap_q == 2'd0);
      d_last_q   <= last_tap;
      d_depth_q  <= depth_tap;
      d_weight_q <= weight;
      d_sof_q    <= (x_q == 10'd0) && (y_q == 10'd0);
      d_eol_q    <= last_x;
      d_end_q    <= last_x && last_y;
    end
  end

  // Inputs and cell outputs this stage does not use (the FIFO never overflows: credits).
  logic unused;
  assign unused = ^{cfg_i, in_pixel_i.hit_a, in_pixel_i.hit_b, in_pixel_i.hit_k, u_round[15:0],
                    v_round[15:0], wxy[17], fifo_count, fifo_in_ready, fifo_full, fifo_empty};
endmodule
