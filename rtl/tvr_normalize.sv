// tvr_normalize: a non-zero integer vector -> unit normal, Q1.14 (ref/README.md section 8,
//   "Normalise"). Twin of tvr::normalize_q14 (ref/src/model/shade.cpp).
//   Shift all components by one amount so that 2^11 <= max|N_c| < 2^12; r = N.N; when
//   r >= 2^24 halve once more (arithmetic) and recompute r; idx = clamp((r >> 15) - 128, 0, 383);
//   n_c = (N_c * rsqrt_lut[idx] + 2^15) >> 16. The rsqrt LUT (384 x 20 bits, tvr_ram_1r1w) is
//   written through lut_wr_i (sel = LutRsqrt) while no frame runs.
//   A pipeline of Latency = 9 stages, one vector per cycle, all registers enabled by en_i (the
//   caller's stall); a tag (TagW bits) rides along. A zero input gives garbage (callers flag it).
//   Stages: 1 msb(|N_c|) per component; 2 their max -> the shift; 3 shifted vector (13 bits);
//   4 the squares of v and of v >>> 1 (6 multipliers 13 x 13); 5 both sums r, r'; 6 halve?,
//   idx; 7 rsqrt read; 8 v * rsqrt (3 multipliers 13 x 20); 9 rounding, out.
module tvr_normalize #(
  parameter int unsigned InW  = 32,  // signed input component width (<= 32)
  parameter int unsigned TagW = 1
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  tvr_pkg::lut_wr_t     lut_wr_i,
  input  logic                 en_i,
  input  logic                 in_valid_i,
  input  logic [3*InW-1:0]     in_vec_i,    // {k, b, a}, each signed InW
  input  logic [TagW-1:0]      in_tag_i,
  output logic                 out_valid_o,
  output tvr_pkg::normal_t     out_vec_o,
  output logic [TagW-1:0]      out_tag_o
);
  localparam int unsigned Latency = 9;
  localparam int unsigned MsbW = $clog2(InW + 1);

  // ---------------------------------------------------------------- valid and tag
  logic [Latency-1:0] valid_q;
  logic [TagW-1:0]    tag_q [Latency];
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)   valid_q <= '0;
    else if (en_i) valid_q <= {valid_q[Latency-2:0], in_valid_i};
  end
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      tag_q[0] <= in_tag_i;
      for (int s = 1; s < Latency; s++) tag_q[s] <= tag_q[s-1];
    end
  end
  assign out_valid_o = valid_q[Latency-1];
  assign out_tag_o   = tag_q[Latency-1];

  // ---------------------------------------------------------------- 1: msb per component
  // msb(max_c |N_c|) = max_c msb(|N_c|), as msb does not decrease with the value.
  logic signed [InW-1:0]  in [3];
  logic signed [InW-1:0]  v1_q [3];
  logic [MsbW-1:0]        msb1_q [3];
  logic [InW:0]           mag [3];
  logic [MsbW-1:0]        msb_c [3];
  always_comb begin
    for (int c = 0; c < 3; c++) begin
      in[c]    = in_vec_i[c*InW +: InW];
      mag[c]   = in[c][InW-1] ? -{in[c][InW-1], in[c]} : {1'b0, in[c]};
      msb_c[c] = '0;
      for (int i = 0; i <= InW; i++) if (mag[c][i]) msb_c[c] = MsbW'(i);
    end
  end
  always_ff @(posedge clk_i) begin
    if (en_i)
      for (int c = 0; c < 3; c++) begin
        v1_q[c]   <= in[c];
        msb1_q[c] <= msb_c[c];
      end
  end

  // ---------------------------------------------------------------- 2: the shift
  logic signed [InW-1:0] v2_q [3];
  logic [MsbW-1:0]       msb, sh2_q;
  logic                  left2_q;
  always_comb begin
    msb = msb1_q[0];
    if (msb1_q[1] > msb) msb = msb1_q[1];
    if (msb1_q[2] > msb) msb = msb1_q[2];
  end
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      for (int c = 0; c < 3; c++) v2_q[c] <= v1_q[c];
      left2_q <= (msb < MsbW'(11));
      sh2_q   <= (msb < MsbW'(11)) ? MsbW'(11) - msb : msb - MsbW'(11);
    end
  end

  // ---------------------------------------------------------------- 3: shifted, |v| < 2^12
  logic signed [12:0]    v3_q [3];
  logic signed [InW+10:0] shifted [3];
  always_comb begin
    for (int c = 0; c < 3; c++)
      shifted[c] = left2_q ? (InW+11)'(v2_q[c]) <<< sh2_q : (InW+11)'(v2_q[c]) >>> sh2_q;
  end
  always_ff @(posedge clk_i) begin
    if (en_i) for (int c = 0; c < 3; c++) v3_q[c] <= shifted[c][12:0];
  end

  // ---------------------------------------------------------------- 4: squares
  logic signed [12:0] v4_q [3];
  logic [25:0]        sq4_q [3], sqh4_q [3];
  logic signed [12:0] vh3 [3];
  always_comb begin
    for (int c = 0; c < 3; c++) vh3[c] = v3_q[c] >>> 1;
  end
  always_ff @(posedge clk_i) begin
    if (en_i)
      for (int c = 0; c < 3; c++) begin
        v4_q[c]   <= v3_q[c];
        sq4_q[c]  <= 26'(v3_q[c] * v3_q[c]);
        sqh4_q[c] <= 26'(vh3[c] * vh3[c]);
      end
  end

  // ---------------------------------------------------------------- 5: r = N.N, r' of v >>> 1
  logic signed [12:0] v5_q [3];
  logic [27:0]        r5_q, rh5_q;
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      for (int c = 0; c < 3; c++) v5_q[c] <= v4_q[c];
      r5_q  <= 28'(sq4_q[0]) + 28'(sq4_q[1]) + 28'(sq4_q[2]);
      rh5_q <= 28'(sqh4_q[0]) + 28'(sqh4_q[1]) + 28'(sqh4_q[2]);
    end
  end

  // ---------------------------------------------------------------- 6: halve, table index
  logic signed [12:0] v6_q [3];
  logic [8:0]         idx6_q, idx;
  logic               halve;
  logic [27:0]        r;
  logic [12:0]        r_hi;
  assign halve = (r5_q >= 28'h100_0000);
  assign r     = halve ? rh5_q : r5_q;
  assign r_hi  = r[27:15];
  always_comb begin
    if (r_hi < 13'd128)      idx = 9'd0;
    else if (r_hi > 13'd511) idx = 9'd383;
    else                     idx = 9'(r_hi - 13'd128);
  end
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      for (int c = 0; c < 3; c++) v6_q[c] <= halve ? v5_q[c] >>> 1 : v5_q[c];
      idx6_q <= idx;
    end
  end

  // ---------------------------------------------------------------- 7: rsqrt read
  logic signed [12:0] v7_q [3];
  logic [19:0]        k7;
  tvr_ram_1r1w #(.Depth(512), .Width(20)) u_rsqrt (
    .clk_i,
    .we_i (lut_wr_i.we && lut_wr_i.sel == tvr_pkg::LutRsqrt && lut_wr_i.idx < 10'd384),
    .waddr_i (lut_wr_i.idx[8:0]), .wdata_i (lut_wr_i.data[19:0]),
    .re_i (en_i), .raddr_i (idx6_q), .rdata_o (k7)
  );
  always_ff @(posedge clk_i) begin
    if (en_i) for (int c = 0; c < 3; c++) v7_q[c] <= v6_q[c];
  end

  // ---------------------------------------------------------------- 8, 9: v * rsqrt, rounding
  logic signed [33:0] prod8_q [3];
  logic signed [33:0] rounded [3];
  tvr_pkg::normal_t   out_q;
  always_ff @(posedge clk_i) begin
    if (en_i)
      for (int c = 0; c < 3; c++) prod8_q[c] <= 34'(v7_q[c]) * $signed({14'd0, k7});
  end
  always_comb begin
    for (int c = 0; c < 3; c++) rounded[c] = prod8_q[c] + 34'sd32768;
  end
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      out_q.a <= rounded[0][31:16];
      out_q.b <= rounded[1][31:16];
      out_q.k <= rounded[2][31:16];
    end
  end
  assign out_vec_o = out_q;

  logic unused;
  assign unused = ^{lut_wr_i.data[31:20], lut_wr_i.idx[9], r[14:0], rounded[0][33:32], rounded[0][15:0],
                    rounded[1][33:32], rounded[1][15:0], rounded[2][33:32], rounded[2][15:0]};
endmodule
