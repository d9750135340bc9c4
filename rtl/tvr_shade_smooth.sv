// tvr_shade_smooth: KxK normal smoothing, K = 3 or 5 (ref/README.md section 8, "Smoothing").
//   Twin of tvr::Shade::smooth (ref/src/model/shade.cpp).
//   in/out: shade_rec_t {pixel, n}, raster order, valid/ready.
//   For a pixel with a hit: sum n_q over the KxK pixels q with a hit and
//   ((n_q . n_P) >> 14) >= smooth_thr, normalise the sum (tvr_normalize); a zero sum keeps n_P.
//   tvr_line_ring gives the 5x5 window (K = 3 uses its inner 3x3), then a pipeline of one pixel
//   per cycle: A the 75 products n_q,c * n_P,c (16 x 16 bits) and the taps that count
//   (inside, hit, within K); B the dot products against the threshold; C the row sums of the
//   taken normals; D their sum; tvr_normalize (9 stages); the output register. (bp_w + 2) x
//   (bp_h + 2) cycles a frame; from an input record to the record of the pixel it completes
//   (two up and two left) 2 + 4 + 9 + 1 = 16 cycles. smooth_k = 0: a wire from in to out.
module tvr_shade_smooth #(
  parameter int unsigned MaxBpW = 512
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  tvr_pkg::cfg_t        cfg_i,
  input  tvr_pkg::lut_wr_t     lut_wr_i,
  input  logic                 start_i,
  input  logic                 in_valid_i,
  output logic                 in_ready_o,
  input  tvr_pkg::shade_rec_t  in_rec_i,
  output logic                 out_valid_o,
  input  logic                 out_ready_i,
  output tvr_pkg::shade_rec_t  out_rec_o
);
  localparam int unsigned RecW = tvr_pkg::ShadeRecW;
  localparam int unsigned Taps = 25;

  logic bypass, k5;
  assign bypass = (cfg_i.smooth_k != 4'd3) && (cfg_i.smooth_k != 4'd5);
  assign k5     = (cfg_i.smooth_k == 4'd5);

  logic en, out_valid_q;
  assign en = !out_valid_q || out_ready_i;

  // ---------------------------------------------------------------- window
  logic                 win_valid, ring_in_ready;
  logic [Taps*RecW-1:0] win;
  logic [Taps-1:0]      win_in;
  tvr_line_ring #(.Width(RecW), .Half(2), .MaxBpW(MaxBpW)) u_ring (
    .clk_i, .rst_ni, .start_i (start_i && !bypass), .bp_w_i (cfg_i.bp_w), .bp_h_i (cfg_i.bp_h), .up_i (cfg_i.warp_m11[31]),
    .in_valid_i (in_valid_i && !bypass), .in_ready_o (ring_in_ready), .in_data_i (in_rec_i),
    .out_valid_o (win_valid), .out_ready_i (en), .out_win_o (win), .out_in_o (win_in)
  );

  // Tap t = (dr + 2) * 5 + dc + 2; the centre is 12. Inner 3x3: |dr|, |dc| <= 1.
  // A: the products, the taps that count; B: the dot products against the threshold.
  tvr_pkg::shade_rec_t centre, p_a_q, p_b_q;
  logic [Taps-1:0]     take_b_q;
  logic signed [15:0]  na_b_q [Taps], nb_b_q [Taps], nk_b_q [Taps];   // the taps' normals
  assign centre = win[12*RecW +: RecW];
  always_ff @(posedge clk_i) begin
    if (en) begin
      p_a_q <= centre;
      p_b_q <= p_a_q;
    end
  end
  tvr_pkg::shade_rec_t rec;
  logic [Taps-1:0]     sel;
  logic signed [15:0]  ta [Taps], tb [Taps], tk [Taps];           // the taps' normals
  always_comb begin
    rec = '0;
    for (int t = 0; t < Taps; t++) begin
      rec = win[t*RecW +: RecW];
      ta[t] = rec.n.a;
      tb[t] = rec.n.b;
      tk[t] = rec.n.k;
      // Inner 3x3 or K = 5; inside the image; a hit.
      sel[t] = win_in[t] && (k5 || (t / 5 >= 1 && t / 5 <= 3 && t % 5 >= 1 && t % 5 <= 3)) &&
               (rec.px.depth != 16'hFFFF);
    end
  end
  logic [Taps-1:0]     sel_a_q;
  logic signed [15:0]  na_a_q [Taps], nb_a_q [Taps], nk_a_q [Taps];
  logic signed [31:0]  pa_a_q [Taps], pb_a_q [Taps], pk_a_q [Taps];
  logic signed [33:0]  dot [Taps];
  always_comb begin
    for (int t = 0; t < Taps; t++) dot[t] = 34'(pa_a_q[t]) + 34'(pb_a_q[t]) + 34'(pk_a_q[t]);
  end
  always_ff @(posedge clk_i) begin
    if (en) begin
      sel_a_q <= sel;
      for (int t = 0; t < Taps; t++) begin
        na_a_q[t]   <= ta[t];
        nb_a_q[t]   <= tb[t];
        nk_a_q[t]   <= tk[t];
        pa_a_q[t]   <= ta[t] * centre.n.a;
        pb_a_q[t]   <= tb[t] * centre.n.b;
        pk_a_q[t]   <= tk[t] * centre.n.k;
        na_b_q[t]   <= na_a_q[t];
        nb_b_q[t]   <= nb_a_q[t];
        nk_b_q[t]   <= nk_a_q[t];
        take_b_q[t] <= sel_a_q[t] && ((dot[t] >>> 14) >= 34'(cfg_i.smooth_thr));
      end
    end
  end

  // ---------------------------------------------------------------- C: row sums, D: sum
  tvr_pkg::shade_rec_t p_c_q, p_d_q;
  logic signed [18:0]  row [15];         // row j, component i at 3j + i
  logic signed [18:0]  row_c_q [15];
  logic signed [20:0]  sum_d_q [3];
  always_comb begin
    for (int j = 0; j < 5; j++) begin
      row[3*j]   = '0;
      row[3*j+1] = '0;
      row[3*j+2] = '0;
      for (int i = 0; i < 5; i++)
        if (take_b_q[5*j+i]) begin
          row[3*j]   = row[3*j]   + 19'(na_b_q[5*j+i]);
          row[3*j+1] = row[3*j+1] + 19'(nb_b_q[5*j+i]);
          row[3*j+2] = row[3*j+2] + 19'(nk_b_q[5*j+i]);
        end
    end
  end
  always_ff @(posedge clk_i) begin
    if (en) begin
      p_c_q <= p_b_q;
      for (int r = 0; r < 15; r++) row_c_q[r] <= row[r];
      p_d_q <= p_c_q;
      for (int c = 0; c < 3; c++)
        sum_d_q[c] <= 21'(row_c_q[c]) + 21'(row_c_q[3+c]) + 21'(row_c_q[6+c]) + 21'(row_c_q[9+c]) + 21'(row_c_q[12+c]);
    end
  end

  logic v_a_q, v_b_q, v_c_q, v_d_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      {v_a_q, v_b_q, v_c_q, v_d_q} <= '0;
    end else if (en) begin
      v_a_q <= win_valid;
      v_b_q <= v_a_q;
      v_c_q <= v_b_q;
      v_d_q <= v_c_q;
    end
  end

  // ---------------------------------------------------------------- normaliser, output
  logic                d_hit, d_zero, nm_valid, nm_keep;
  tvr_pkg::shade_rec_t nm_rec, out_q;
  tvr_pkg::normal_t    nm_out;
  assign d_hit  = (p_d_q.px.depth != 16'hFFFF);
  assign d_zero = (sum_d_q[0] == 0) && (sum_d_q[1] == 0) && (sum_d_q[2] == 0);
  tvr_normalize #(.InW(21), .TagW(RecW + 1)) u_normalize (
    .clk_i, .rst_ni, .lut_wr_i, .en_i (en),
    .in_valid_i (v_d_q), .in_vec_i ({sum_d_q[2], sum_d_q[1], sum_d_q[0]}),
    .in_tag_i ({p_d_q, !d_hit || d_zero}),
    .out_valid_o (nm_valid), .out_vec_o (nm_out), .out_tag_o ({nm_rec, nm_keep})
  );

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) out_valid_q <= 1'b0;
    else if (en) out_valid_q <= nm_valid;
  end
  always_ff @(posedge clk_i) begin
    if (en) begin
      out_q.px <= nm_rec.px;
      out_q.n  <= nm_keep ? nm_rec.n : nm_out;
    end
  end

  assign in_ready_o  = bypass ? out_ready_i : ring_in_ready;
  assign out_valid_o = bypass ? in_valid_i : out_valid_q;
  assign out_rec_o   = bypass ? in_rec_i : out_q;

  logic unused;
  assign unused = ^{cfg_i, rec.px.rgba, rec.px.hit_a, rec.px.hit_b, rec.px.hit_k};
endmodule
