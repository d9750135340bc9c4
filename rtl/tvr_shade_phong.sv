// tvr_shade_phong: Phong lighting of one base-plane pixel with its unit normal
//   (ref/README.md section 8, "Phong"). Twin of tvr::Shade::phong (ref/src/model/shade.cpp).
//   in : {pixel (75 bits), n_k, n_b, n_a (Q1.14)}; out: the pixel with shaded r, g, b (alpha,
//   depth, hit position unchanged); pixels without a hit pass unchanged.
//   One shared 3-multiplier dot product (n.L, n.V, L.V in turn), the spec LUT (256 x 8, written
//   through lut_wr_i, sel = LutSpec). 6 cycles per hit pixel, 2 per empty pixel.
//   2 (n.L)(n.V) is registered during the L.V cycle, so the spec-index cycle has no multiplier.
module tvr_shade_phong (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  tvr_pkg::cfg_t        cfg_i,
  input  tvr_pkg::lut_wr_t     lut_wr_i,
  input  logic                 in_valid_i,
  output logic                 in_ready_o,
  input  logic [122:0]         in_data_i,
  output logic                 out_valid_o,
  input  logic                 out_ready_i,
  output tvr_pkg::bp_pixel_t   out_pixel_o
);
  typedef enum logic [2:0] {StIdle, StNdl, StNdv, StLdv, StSpec, StMix, StOut} state_e;
  state_e state_q;

  logic [7:0] spec_q [256];
  logic [7:0] spec_idx, spec_rd_q;
  always_ff @(posedge clk_i) begin
    if (lut_wr_i.we && lut_wr_i.sel == tvr_pkg::LutSpec && lut_wr_i.idx < 10'd256)
      spec_q[lut_wr_i.idx[7:0]] <= lut_wr_i.data[7:0];
    spec_rd_q <= spec_q[spec_idx];
  end

  tvr_pkg::bp_pixel_t px_q;
  logic signed [15:0] n_q [3];
  logic signed [15:0] lv [3], vv [3], da [3], db [3];
  assign lv[0] = cfg_i.light_a;
  assign lv[1] = cfg_i.light_b;
  assign lv[2] = cfg_i.light_k;
  assign vv[0] = cfg_i.view_a;
  assign vv[1] = cfg_i.view_b;
  assign vv[2] = cfg_i.view_k;

  // The dot product of this cycle: n.L, n.V or L.V, >> 14.
  logic signed [33:0] dot;
  logic signed [19:0] dot14;
  always_comb begin
    for (int i = 0; i < 3; i++) begin
      da[i] = (state_q == StLdv) ? lv[i] : n_q[i];
      db[i] = (state_q == StNdl) ? lv[i] : vv[i];
    end
    dot = 34'(da[0] * db[0]) + 34'(da[1] * db[1]) + 34'(da[2] * db[2]);
  end
  assign dot14 = 20'(dot >>> 14);

  logic signed [19:0] ndl_q, ndv_q, ldv_q;
  logic signed [40:0] nn2, nn2_q;
  logic signed [26:0] rdv;
  logic [18:0]        diff;
  logic [31:0]        lit;
  logic [31:0]        lit_q;
  assign nn2  = 41'(ndl_q * ndv_q) <<< 1;
  assign rdv  = 27'(nn2_q >>> 14) - 27'(ldv_q);
  always_comb begin
    if (rdv < 0)                      spec_idx = 8'd0;
    else if ((rdv >>> 6) > 27'sd255)  spec_idx = 8'd255;
    else                              spec_idx = rdv[13:6];
  end
  assign diff = ndl_q[19] ? 19'd0 : ndl_q[18:0];
  assign lit  = {9'd0, cfg_i.ka, 14'd0} + 32'(cfg_i.kd) * 32'(diff);

  // Output channels.
  logic [16:0] hl_full;
  logic [8:0]  hl;
  logic [39:0] lit_c [3];
  logic [17:0] sum_c [3];
  logic [31:0] rgba_out;
  always_comb begin
    hl_full = 17'(cfg_i.ks) * 17'(spec_rd_q) + 17'd128;
    hl = hl_full[16:8];
    rgba_out = px_q.rgba;
    for (int c = 0; c < 3; c++) begin
      lit_c[c] = 40'(px_q.rgba[8*c +: 8]) * 40'(lit_q);
      sum_c[c] = 18'(lit_c[c] >> 22) + 18'(hl);
      rgba_out[8*c +: 8] = (sum_c[c] > 18'd255) ? 8'd255 : sum_c[c][7:0];
    end
  end

  assign in_ready_o  = (state_q == StIdle);
  assign out_valid_o = (state_q == StOut);
  assign out_pixel_o = px_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) state_q <= StIdle;
    else begin
      unique case (state_q)
        StIdle: if (in_valid_i) state_q <= (in_data_i[90:75] == 16'hFFFF) ? StOut : StNdl;
        StNdl:  state_q <= StNdv;
        StNdv:  state_q <= StLdv;
        StLdv:  state_q <= StSpec;
        StSpec: state_q <= StMix;
        StMix:  state_q <= StOut;
        StOut:  if (out_ready_i) state_q <= StIdle;
        default: state_q <= StIdle;
      endcase
    end
  end

  always_ff @(posedge clk_i) begin
    unique case (state_q)
      StIdle: begin
        if (in_valid_i) begin
          px_q <= in_data_i[122:48];
          for (int i = 0; i < 3; i++) n_q[i] <= in_data_i[16*i +: 16];
        end
      end
      StNdl: ndl_q <= dot14;
      StNdv: ndv_q <= dot14;
      StLdv: begin
        ldv_q <= dot14;
        nn2_q <= nn2;                 // ndl_q, ndv_q are final here
      end
      StSpec: lit_q <= lit;           // spec_rd_q loads from spec_idx in this cycle
      StMix: px_q.rgba <= rgba_out;
      default: ;
    endcase
  end

  logic unused;
  assign unused = ^{cfg_i, lut_wr_i.data[31:8], lut_wr_i.idx[9:8], dot[13:0], nn2, nn2_q[13:0], rdv,
                    hl_full[7:0], lit_c[0], lit_c[1], lit_c[2], sum_c[0], sum_c[1], sum_c[2]};
endmodule
