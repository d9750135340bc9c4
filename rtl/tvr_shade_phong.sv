// tvr_shade_phong: Phong lighting of the base-plane pixels with their unit normals
//   (ref/README.md section 8, "Phong"). Twin of tvr::Shade::phong (ref/src/model/shade.cpp).
//   in : shade_rec_t {pixel, n}; out: the pixel with shaded r, g, b (alpha, depth, hit position
//   unchanged); pixels without a hit pass unchanged. Valid/ready, one pixel per cycle.
//   Per frame (registered from cfg_i, settled two cycles after a change): ldv = (L.V) >> 14.
//   Pipeline of 6 stages: 1 the six products n_c L_c, n_c V_c (16 x 16); 2 ndl, ndv;
//   3 nn2 = 2 ndl ndv (18 x 18) and lit = (ka << 14) + kd max(0, ndl) (9 x 17); 4 the spec
//   index, read from the spec LUT (256 x 8, tvr_ram_1r1w, written through lut_wr_i, sel =
//   LutSpec); 5 ks * spec and the three c * lit; 6 sums, clamp, out.
module tvr_shade_phong (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  tvr_pkg::cfg_t        cfg_i,
  input  tvr_pkg::lut_wr_t     lut_wr_i,
  input  logic                 in_valid_i,
  output logic                 in_ready_o,
  input  tvr_pkg::shade_rec_t  in_rec_i,
  output logic                 out_valid_o,
  input  logic                 out_ready_i,
  output tvr_pkg::bp_pixel_t   out_pixel_o
);
  localparam int unsigned Stages = 6;

  logic              en;
  logic [Stages-1:0] valid_q;
  assign en          = !valid_q[Stages-1] || out_ready_i;
  assign in_ready_o  = en;
  assign out_valid_o = valid_q[Stages-1];
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) valid_q <= '0;
    else if (en) valid_q <= {valid_q[Stages-2:0], in_valid_i};
  end

  // ---------------------------------------------------------------- per frame: L.V >> 14
  logic signed [31:0] lvp_q [3];
  logic signed [19:0] ldv_q;
  logic signed [33:0] lv_dot;
  always_ff @(posedge clk_i) begin
    lvp_q[0] <= cfg_i.light_a * cfg_i.view_a;
    lvp_q[1] <= cfg_i.light_b * cfg_i.view_b;
    lvp_q[2] <= cfg_i.light_k * cfg_i.view_k;
    ldv_q    <= 20'(lv_dot >>> 14);
  end
  assign lv_dot = 34'(lvp_q[0]) + 34'(lvp_q[1]) + 34'(lvp_q[2]);

  // ---------------------------------------------------------------- 1: products
  tvr_pkg::bp_pixel_t px1_q, px2_q, px3_q, px4_q, px5_q, px6_q;
  logic signed [31:0] nl1_q [3], nv1_q [3];
  always_ff @(posedge clk_i) begin
    if (en) begin
      px1_q    <= in_rec_i.px;
      nl1_q[0] <= in_rec_i.n.a * cfg_i.light_a;
      nl1_q[1] <= in_rec_i.n.b * cfg_i.light_b;
      nl1_q[2] <= in_rec_i.n.k * cfg_i.light_k;
      nv1_q[0] <= in_rec_i.n.a * cfg_i.view_a;
      nv1_q[1] <= in_rec_i.n.b * cfg_i.view_b;
      nv1_q[2] <= in_rec_i.n.k * cfg_i.view_k;
    end
  end

  // ---------------------------------------------------------------- 2: ndl, ndv
  // |n_c| <= 2^15 and |L_c|, |V_c| <= 2^14, so |ndl|, |ndv| < 3 * 2^15: 18 bits.
  logic signed [33:0] ndl_dot, ndv_dot;
  logic signed [17:0] ndl2_q, ndv2_q;
  assign ndl_dot = 34'(nl1_q[0]) + 34'(nl1_q[1]) + 34'(nl1_q[2]);
  assign ndv_dot = 34'(nv1_q[0]) + 34'(nv1_q[1]) + 34'(nv1_q[2]);
  always_ff @(posedge clk_i) begin
    if (en) begin
      px2_q  <= px1_q;
      ndl2_q <= 18'(ndl_dot >>> 14);
      ndv2_q <= 18'(ndv_dot >>> 14);
    end
  end

  // ---------------------------------------------------------------- 3: 2 ndl ndv, lit
  logic signed [35:0] nn3_q;
  logic [26:0]        lit3_q, lit4_q;
  logic [16:0]        diff;
  assign diff = ndl2_q[17] ? 17'd0 : ndl2_q[16:0];
  always_ff @(posedge clk_i) begin
    if (en) begin
      px3_q  <= px2_q;
      nn3_q  <= ndl2_q * ndv2_q;
      lit3_q <= {4'd0, cfg_i.ka, 14'd0} + 27'(cfg_i.kd) * 27'(diff);
    end
  end

  // ---------------------------------------------------------------- 4: spec index, LUT read
  // rdv = ((2 ndl ndv) >> 14) - ldv = (ndl ndv >> 13) - ldv.
  logic signed [22:0] rdv;
  logic [7:0]         spec_idx, spec5;
  assign rdv = 23'(nn3_q >>> 13) - 23'(ldv_q);
  always_comb begin
    if (rdv < 0)                      spec_idx = 8'd0;
    else if ((rdv >>> 6) > 23'sd255)  spec_idx = 8'd255;
    else                              spec_idx = rdv[13:6];
  end
  tvr_ram_1r1w #(.Depth(256), .Width(8)) u_spec (
    .clk_i,
    .we_i (lut_wr_i.we && lut_wr_i.sel == tvr_pkg::LutSpec && lut_wr_i.idx < 10'd256),
    .waddr_i (lut_wr_i.idx[7:0]), .wdata_i (lut_wr_i.data[7:0]),
    .re_i (en), .raddr_i (spec_idx), .rdata_o (spec5)
  );
  always_ff @(posedge clk_i) begin
    if (en) begin
      px4_q  <= px3_q;
      lit4_q <= lit3_q;
    end
  end

  // ---------------------------------------------------------------- 5: highlight, c * lit
  logic [16:0] hl5_q;
  logic [34:0] litc5_q [3];
  always_ff @(posedge clk_i) begin
    if (en) begin
      px5_q  <= px4_q;
      hl5_q  <= 17'(cfg_i.ks) * 17'(spec5) + 17'd128;
      for (int c = 0; c < 3; c++) litc5_q[c] <= 35'(px4_q.rgba[8*c +: 8]) * 35'(lit4_q);
    end
  end

  // ---------------------------------------------------------------- 6: sums, clamp
  logic [13:0] sum_c [3];
  logic [31:0] rgba_out;
  always_comb begin
    rgba_out = px5_q.rgba;
    for (int c = 0; c < 3; c++) begin
      sum_c[c] = 14'(litc5_q[c] >> 22) + 14'(hl5_q[16:8]);
      rgba_out[8*c +: 8] = (sum_c[c] > 14'd255) ? 8'd255 : sum_c[c][7:0];
    end
  end
  always_ff @(posedge clk_i) begin
    if (en) begin
      px6_q <= px5_q;
      if (px5_q.depth != 16'hFFFF) px6_q.rgba <= rgba_out;
    end
  end
  assign out_pixel_o = px6_q;

  logic unused;
  assign unused = ^{cfg_i, lut_wr_i.data[31:8], lut_wr_i.idx[9:8], lv_dot[13:0], ndl_dot[13:0], ndv_dot[13:0],
                    nn3_q[12:0], hl5_q[7:0]};
endmodule
