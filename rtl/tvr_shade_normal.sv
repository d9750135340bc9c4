// tvr_shade_normal: unit normals of the base-plane pixels, five-polygon (sum or mean of unit
//   normals), gradient or sobel (ref/README.md section 8, "Neighbours", "Five-polygon normals",
//   "Gradient normal", "Sobel normal").
//   Twin of tvr::Shade::normals (ref/src/model/shade.cpp).
//   in : base-plane pixels, raster order, valid/ready
//   out: shade_rec_t {pixel, n}, raster order, valid/ready; n = 0 for a pixel without a hit,
//        V for a pixel whose N is 0
//   Polygon: tvr_line_ring (3x3 window; the taps E, N, W, S) and a pipeline of one pixel per
//   cycle: A validity and differences D; B the 24 products of the four cross products
//   D_q x D_q+1 (unscaled, 10 x 10 bits); C the crosses of the valid pairs; D their sum; E the
//   sum times the per-frame factors +-sc_b sc_k, +-sc_k sc_a, +-sc_a sc_b ((sc o D) x (sc o D')
//   = (sc_b sc_k, sc_k sc_a, sc_a sc_b) o (D x D'); the sign is V_k's); F doubled when all four
//   neighbours are valid (the quad term equals the sum of the four triangles), int32.
//   Polygon mean (cfg polygon_mean): after C, each triangle times the unsigned factors, the
//   quad as their sum, five tvr_normalize side by side, the sum of the unit normals of the
//   valid non-zero polygons, negated when V_k < 0 (9 cycles more).
//   Gradient, sobel: tvr_shade_gradient (6 or 26 voxel reads per hit pixel).
//   Then tvr_normalize (9 stages) and the output register. Polygon: one pixel per cycle,
//   (bp_w + 1) x (bp_h + 1) cycles a frame; from an input pixel to the record of the pixel
//   it completes (the one up and left) 2 + 6 + 9 + 1 = 18 cycles (mean 27).
module tvr_shade_normal #(
  parameter int unsigned Lanes = 4,
  parameter int unsigned MemAddrW = 24,
  parameter int unsigned MaxBpW = 512,
  parameter int unsigned MaxOutstanding = 16
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  tvr_pkg::cfg_t             cfg_i,
  input  tvr_pkg::lut_wr_t          lut_wr_i,
  input  logic                      start_i,
  input  logic                      in_valid_i,
  output logic                      in_ready_o,
  input  tvr_pkg::bp_pixel_t        in_pixel_i,
  output logic                      out_valid_o,
  input  logic                      out_ready_i,
  output tvr_pkg::shade_rec_t       out_rec_o,
  output logic [Lanes-1:0]          mc_req_valid_o,
  input  logic [Lanes-1:0]          mc_req_ready_i,
  output logic [Lanes*MemAddrW-1:0] mc_req_addr_o,
  input  logic [Lanes-1:0]          mc_rsp_valid_i,
  input  logic [Lanes*8-1:0]        mc_rsp_data_i,
  output logic                      fault_rsp_o   // a response found its bank's FIFO full
);
  localparam int unsigned PixW = tvr_pkg::BpPixelW;

  logic en;                  // the pipeline after the window and the gradient unit advances
  logic out_valid_q;
  assign en = !out_valid_q || out_ready_i;

  // ---------------------------------------------------------------- per-frame factors
  // sc2[c] = +-(product of the other two scales), negative when V_k < 0 (normals face the viewer).
  logic signed [17:0] sc2_q [3];
  logic [17:0]        scp_q [3];
  always_ff @(posedge clk_i) begin
    scp_q[0] <= 18'(cfg_i.nsc_b) * 18'(cfg_i.nsc_k);
    scp_q[1] <= 18'(cfg_i.nsc_k) * 18'(cfg_i.nsc_a);
    scp_q[2] <= 18'(cfg_i.nsc_a) * 18'(cfg_i.nsc_b);
    for (int c = 0; c < 3; c++) sc2_q[c] <= (cfg_i.view_k < 0) ? -$signed(scp_q[c]) : $signed(scp_q[c]);
  end

  // ---------------------------------------------------------------- window (polygon)
  logic               win_valid, win_ready, ring_in_valid, ring_in_ready;
  logic [9*PixW-1:0]  win;
  logic [8:0]         win_in;
  tvr_pkg::bp_pixel_t tap_p;         // the centre
  logic [PixW-1:0]    tap_q [4];     // its neighbours E, N, W, S
  logic [3:0]         tap_in;

  assign ring_in_valid = in_valid_i && !cfg_i.gradient;
  assign win_ready     = en;
  tvr_line_ring #(.Width(PixW), .Half(1), .MaxBpW(MaxBpW)) u_ring (
    .clk_i, .rst_ni, .start_i (start_i && !cfg_i.gradient), .bp_w_i (cfg_i.bp_w), .bp_h_i (cfg_i.bp_h), .up_i (cfg_i.warp_m11[31]),
    .in_valid_i (ring_in_valid), .in_ready_o (ring_in_ready), .in_data_i (in_pixel_i),
    .out_valid_o (win_valid), .out_ready_i (win_ready), .out_win_o (win), .out_in_o (win_in)
  );
  // Window tap (dr, dc) is at (dr + 1) * 3 + dc + 1: P (0,0), E (0,+1), N (+1,0), W (0,-1), S (-1,0).
  assign tap_p    = win[4*PixW +: PixW];
  assign tap_q[0] = win[5*PixW +: PixW];
  assign tap_q[1] = win[7*PixW +: PixW];
  assign tap_q[2] = win[3*PixW +: PixW];
  assign tap_q[3] = win[1*PixW +: PixW];
  assign tap_in   = {win_in[1], win_in[3], win_in[7], win_in[5]};

  // ---------------------------------------------------------------- A: validity, differences
  tvr_pkg::bp_pixel_t p_a_q;
  logic               v_a_q;
  logic [3:0]         ok_a_q;
  logic signed [9:0]  d_a_q [12];    // neighbour q (E, N, W, S), component i (a, b, k) at 3q + i
  always_ff @(posedge clk_i) begin
    if (en) p_a_q <= tap_p;
  end
  tvr_pkg::bp_pixel_t nb;
  logic [15:0]        nb_ddepth [4];
  logic               nb_hit [4];
  logic [8:0]         nb_a [4], nb_b [4], nb_k [4];
  always_comb begin
    nb = '0;
    for (int q = 0; q < 4; q++) begin
      nb = tap_q[q];
      nb_ddepth[q] = (nb.depth > tap_p.depth) ? nb.depth - tap_p.depth : tap_p.depth - nb.depth;
      nb_hit[q]    = (nb.depth != 16'hFFFF);
      nb_a[q]      = nb.hit_a;
      nb_b[q]      = nb.hit_b;
      nb_k[q]      = nb.hit_k;
    end
  end
  always_ff @(posedge clk_i) begin
    if (en)
      for (int q = 0; q < 4; q++) begin
        ok_a_q[q]    <= tap_in[q] && nb_hit[q] && (nb_ddepth[q] <= {12'd0, cfg_i.max_jump});
        d_a_q[3*q]   <= $signed({1'b0, nb_a[q]}) - $signed({1'b0, tap_p.hit_a});
        d_a_q[3*q+1] <= $signed({1'b0, nb_b[q]}) - $signed({1'b0, tap_p.hit_b});
        d_a_q[3*q+2] <= $signed({1'b0, nb_k[q]}) - $signed({1'b0, tap_p.hit_k});
      end
  end

  // ---------------------------------------------------------------- B: products
  // Pair q = (q, q+1 mod 4); prod_b_q[6q + ..]: a1 b2, a2 b1, a2 b0, a0 b2, a0 b1, a1 b0.
  tvr_pkg::bp_pixel_t p_b_q;
  logic               v_b_q;
  logic [3:0]         pv_b_q;
  logic               all_b_q;
  logic signed [19:0] prod_b_q [24];
  always_ff @(posedge clk_i) begin
    if (en) begin
      p_b_q   <= p_a_q;
      all_b_q <= (ok_a_q == 4'hF);
      for (int q = 0; q < 4; q++) begin
        pv_b_q[q] <= ok_a_q[q] && ok_a_q[(q+1)%4];
        prod_b_q[6*q]   <= d_a_q[3*q+1] * d_a_q[3*((q+1)%4)+2];
        prod_b_q[6*q+1] <= d_a_q[3*q+2] * d_a_q[3*((q+1)%4)+1];
        prod_b_q[6*q+2] <= d_a_q[3*q+2] * d_a_q[3*((q+1)%4)];
        prod_b_q[6*q+3] <= d_a_q[3*q]   * d_a_q[3*((q+1)%4)+2];
        prod_b_q[6*q+4] <= d_a_q[3*q]   * d_a_q[3*((q+1)%4)+1];
        prod_b_q[6*q+5] <= d_a_q[3*q+1] * d_a_q[3*((q+1)%4)];
      end
    end
  end

  // ---------------------------------------------------------------- C: crosses of valid pairs
  tvr_pkg::bp_pixel_t p_c_q;
  logic               v_c_q, all_c_q;
  logic [3:0]         pv_c_q;
  logic signed [20:0] cr_c_q [12];
  always_ff @(posedge clk_i) begin
    if (en) begin
      p_c_q   <= p_b_q;
      all_c_q <= all_b_q;
      pv_c_q  <= pv_b_q;
      for (int q = 0; q < 4; q++)
        for (int i = 0; i < 3; i++)
          cr_c_q[3*q+i] <= pv_b_q[q] ? 21'(prod_b_q[6*q+2*i]) - 21'(prod_b_q[6*q+2*i+1]) : 21'sd0;
    end
  end

  // ---------------------------------------------------------------- D: sum
  tvr_pkg::bp_pixel_t p_d_q;
  logic               v_d_q, all_d_q;
  logic signed [22:0] sum_d_q [3];
  always_ff @(posedge clk_i) begin
    if (en) begin
      p_d_q   <= p_c_q;
      all_d_q <= all_c_q;
      for (int i = 0; i < 3; i++)
        sum_d_q[i] <= 23'(cr_c_q[i]) + 23'(cr_c_q[3+i]) + 23'(cr_c_q[6+i]) + 23'(cr_c_q[9+i]);
    end
  end

  // ---------------------------------------------------------------- E: scaled
  tvr_pkg::bp_pixel_t p_e_q;
  logic               v_e_q, all_e_q;
  logic signed [40:0] sc_e_q [3];
  always_ff @(posedge clk_i) begin
    if (en) begin
      p_e_q   <= p_d_q;
      all_e_q <= all_d_q;
      for (int i = 0; i < 3; i++) sc_e_q[i] <= 41'(sum_d_q[i]) * 41'(sc2_q[i]);
    end
  end

  // ---------------------------------------------------------------- F: doubled, int32
  tvr_pkg::bp_pixel_t p_f_q;
  logic               v_f_q;
  logic signed [31:0] nv_f_q [3];
  logic signed [31:0] nv [3];
  always_comb begin
    for (int i = 0; i < 3; i++) nv[i] = all_e_q ? {sc_e_q[i][30:0], 1'b0} : sc_e_q[i][31:0];
  end
  always_ff @(posedge clk_i) begin
    if (en) begin
      p_f_q <= p_e_q;
      for (int i = 0; i < 3; i++) nv_f_q[i] <= nv[i];
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      {v_a_q, v_b_q, v_c_q, v_d_q, v_e_q, v_f_q} <= '0;
    end else if (en) begin
      v_a_q <= win_valid;
      v_b_q <= v_a_q;
      v_c_q <= v_b_q;
      v_d_q <= v_c_q;
      v_e_q <= v_d_q;
      v_f_q <= v_e_q;
    end
  end

  // ---------------------------------------------------------------- polygon mean
  // D: the four triangles scaled, P_q = (sc_b sc_k, sc_k sc_a, sc_a sc_b) o cross_q (unflipped);
  // E: the quad P5 = P1 + P2 + P3 + P4 and which polygons count (valid, non-zero); then five
  // normalisers side by side; G: the sum of the unit normals that count, negated when V_k < 0.
  logic signed [31:0] pm_d_q [12];
  logic [3:0]         pv_d_q;
  always_ff @(posedge clk_i) begin
    if (en) begin
      pv_d_q <= pv_c_q;
      for (int q = 0; q < 4; q++)
        for (int i = 0; i < 3; i++) pm_d_q[3*q+i] <= 32'(cr_c_q[3*q+i]) * 32'($signed({1'b0, scp_q[i]}));
    end
  end
  logic signed [31:0] pm_e_q [15];     // polygon q (P1..P4, P5), component i at 3q + i
  logic [4:0]         use_e_q;
  logic signed [31:0] quad [3];
  logic [4:0]         pm_nonzero;
  always_comb begin
    for (int i = 0; i < 3; i++) quad[i] = pm_d_q[i] + pm_d_q[3+i] + pm_d_q[6+i] + pm_d_q[9+i];
    for (int q = 0; q < 4; q++) pm_nonzero[q] = (pm_d_q[3*q] != 0) || (pm_d_q[3*q+1] != 0) || (pm_d_q[3*q+2] != 0);
    pm_nonzero[4] = (quad[0] != 0) || (quad[1] != 0) || (quad[2] != 0);
  end
  always_ff @(posedge clk_i) begin
    if (en) begin
      for (int j = 0; j < 12; j++) pm_e_q[j] <= pm_d_q[j];
      for (int i = 0; i < 3; i++) pm_e_q[12+i] <= quad[i];
      use_e_q <= {all_d_q, pv_d_q} & pm_nonzero;
    end
  end
  logic [4:0]         pu_valid;
  localparam int unsigned NW = tvr_pkg::NormalW;
  logic [5*NW-1:0]    pu;  // the five unit normals, normal_t each (one vector: Yosys reads unpacked struct arrays on ports as 1 bit)
  tvr_pkg::normal_t   pu_unit;
  tvr_pkg::bp_pixel_t pu_pixel;
  logic [4:0]         pu_use;
  for (genvar q = 0; q < 5; q++) begin : g_poly_unit
    logic [PixW+4:0] tag_in, tag_out;
    assign tag_in = (q == 0) ? {p_e_q, use_e_q} : '0;
    tvr_normalize #(.InW(32), .TagW(PixW + 5)) u_normalize (
      .clk_i, .rst_ni, .lut_wr_i, .en_i (en),
      .in_valid_i (v_e_q && cfg_i.polygon_mean), .in_vec_i ({pm_e_q[3*q+2], pm_e_q[3*q+1], pm_e_q[3*q]}),
      .in_tag_i (tag_in),
      .out_valid_o (pu_valid[q]), .out_vec_o (pu[q*NW +: NW]), .out_tag_o (tag_out)
    );
    if (q == 0) begin : g_tag
      assign {pu_pixel, pu_use} = tag_out;
    end else begin : g_no_tag
      logic unused_tag;
      assign unused_tag = ^tag_out;
    end
  end
  tvr_pkg::bp_pixel_t p_g_q;
  logic               v_g_q;
  logic signed [31:0] nv_g_q [3];
  logic signed [17:0] mean [3];
  always_comb begin
    for (int i = 0; i < 3; i++) mean[i] = '0;
    pu_unit = '0;
    for (int q = 0; q < 5; q++) begin
      pu_unit = pu[q*NW +: NW];
      if (pu_use[q]) begin
        mean[0] = mean[0] + 18'(pu_unit.a);
        mean[1] = mean[1] + 18'(pu_unit.b);
        mean[2] = mean[2] + 18'(pu_unit.k);
      end
    end
  end
  always_ff @(posedge clk_i) begin
    if (en) begin
      p_g_q <= pu_pixel;
      for (int i = 0; i < 3; i++) nv_g_q[i] <= (cfg_i.view_k < 0) ? -(32'(mean[i])) : 32'(mean[i]);
    end
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)  v_g_q <= 1'b0;
    else if (en)  v_g_q <= pu_valid[0];
  end

  // ---------------------------------------------------------------- gradient
  logic               g_in_valid, g_in_ready, g_valid, g_zero, g_hit;
  tvr_pkg::bp_pixel_t g_pixel;
  logic [95:0]        g_vec;
  assign g_in_valid = in_valid_i && cfg_i.gradient;
  tvr_shade_gradient #(
    .Lanes (Lanes), .MemAddrW (MemAddrW), .MaxOutstanding (MaxOutstanding)
  ) u_gradient (
    .clk_i, .rst_ni, .cfg_i,
    .in_valid_i (g_in_valid), .in_ready_o (g_in_ready), .in_pixel_i,
    .out_valid_o (g_valid), .out_ready_i (en), .out_pixel_o (g_pixel),
    .out_vec_o (g_vec), .out_zero_o (g_zero), .out_hit_o (g_hit),
    .mc_req_valid_o, .mc_req_ready_i, .mc_req_addr_o, .mc_rsp_valid_i, .mc_rsp_data_i, .fault_rsp_o
  );
  assign in_ready_o = cfg_i.gradient ? g_in_ready : ring_in_ready;

  // ---------------------------------------------------------------- normaliser, output
  logic               nm_in_valid, f_hit, f_zero, nm_valid, nm_hit, nm_zero;
  logic [95:0]        nm_vec;
  tvr_pkg::bp_pixel_t nm_pixel, nm_in_pixel;
  tvr_pkg::normal_t   nm_out;
  tvr_pkg::shade_rec_t out_q;
  always_comb begin
    if (cfg_i.gradient) begin
      nm_in_valid = g_valid;
      nm_in_pixel = g_pixel;
      nm_vec      = g_vec;
    end else if (cfg_i.polygon_mean) begin
      nm_in_valid = v_g_q;
      nm_in_pixel = p_g_q;
      nm_vec      = {nv_g_q[2], nv_g_q[1], nv_g_q[0]};
    end else begin
      nm_in_valid = v_f_q;
      nm_in_pixel = p_f_q;
      nm_vec      = {nv_f_q[2], nv_f_q[1], nv_f_q[0]};
    end
  end
  assign f_hit  = (nm_in_pixel.depth != 16'hFFFF);
  assign f_zero = (nm_vec == '0);
  tvr_normalize #(.InW(32), .TagW(PixW + 2)) u_normalize (
    .clk_i, .rst_ni, .lut_wr_i, .en_i (en),
    .in_valid_i (nm_in_valid), .in_vec_i (nm_vec),
    .in_tag_i ({nm_in_pixel, cfg_i.gradient ? g_hit : f_hit, cfg_i.gradient ? g_zero : f_zero}),
    .out_valid_o (nm_valid), .out_vec_o (nm_out), .out_tag_o ({nm_pixel, nm_hit, nm_zero})
  );

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)  out_valid_q <= 1'b0;
    else if (en)  out_valid_q <= nm_valid;
  end
  always_ff @(posedge clk_i) begin
    if (en) begin
      out_q.px <= nm_pixel;
      if (!nm_hit)      out_q.n <= '0;
      else if (nm_zero) out_q.n <= {cfg_i.view_k, cfg_i.view_b, cfg_i.view_a};
      else              out_q.n <= nm_out;
    end
  end
  assign out_valid_o = out_valid_q;
  assign out_rec_o   = out_q;

  logic unused;
  assign unused = ^{cfg_i, win_in, pu_valid[4:1], nb.rgba, win[8*PixW +: PixW], win[6*PixW +: PixW], win[2*PixW +: PixW], win[0 +: PixW], sc_e_q[0][40:32], sc_e_q[1][40:32], sc_e_q[2][40:32]};
endmodule
