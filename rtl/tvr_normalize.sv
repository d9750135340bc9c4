// tvr_normalize: a non-zero integer vector -> unit normal, Q1.14 (ref/README.md section 8,
//   "Normalise"). Twin of tvr::normalize_q14 (ref/src/model/shade.cpp).
//   Shift all components by one amount so that 2^11 <= max|N_c| < 2^12; r = N.N; when
//   r >= 2^24 halve once more (arithmetic) and recompute r; idx = clamp((r >> 15) - 128, 0, 383);
//   n_c = (N_c * rsqrt_lut[idx] + 2^15) >> 16. The rsqrt LUT (384 x 20 bits) is written through
//   lut_wr_i (sel = LutRsqrt). Multi-cycle: 6 or 7 cycles per vector, one vector at a time;
//   in_ready_o is high only when idle. A zero input gives zero (the callers never send one).
//   Stages: idle (take the input), msb (msb(|N_c|) per component, registered), shift (their max,
//   then the shift), square (halve?), lut (synchronous rsqrt read), mul, out.
module tvr_normalize #(
  parameter int unsigned InW = 32   // signed input component width
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  tvr_pkg::lut_wr_t     lut_wr_i,
  input  logic                 in_valid_i,
  output logic                 in_ready_o,
  input  logic [3*InW-1:0]     in_vec_i,    // {k, b, a}, each signed InW
  output logic                 out_valid_o,
  input  logic                 out_ready_i,
  output logic [47:0]          out_vec_o    // {k, b, a}, each signed 16 (Q1.14)
);
  typedef enum logic [2:0] {StIdle, StMsb, StShift, StSquare, StLut, StMul, StOut} state_e;
  state_e state_q;

  // rsqrt table.
  logic [19:0] lut_q [384];
  logic [8:0]  lut_idx;
  logic [19:0] lut_rd_q;
  always_ff @(posedge clk_i) begin
    if (lut_wr_i.we && lut_wr_i.sel == tvr_pkg::LutRsqrt && lut_wr_i.idx < 10'd384)
      lut_q[lut_wr_i.idx[8:0]] <= lut_wr_i.data[19:0];
    lut_rd_q <= lut_q[lut_idx];
  end

  // Input and the msb of its largest magnitude: msb(max_c |N_c|) = max_c msb(|N_c|), since msb
  // does not decrease with the value (so no wide compare). msb(|N_c|) registered per component.
  logic signed [InW-1:0] in_q [3];
  logic [InW:0]          mag [3];
  logic [5:0]            msb_c [3];
  logic [5:0]            msb_c_q [3];
  logic [5:0]            msb;
  always_comb begin
    for (int c = 0; c < 3; c++) begin
      mag[c] = in_q[c][InW-1] ? -{in_q[c][InW-1], in_q[c]} : {1'b0, in_q[c]};
      msb_c[c] = '0;
      for (int i = 0; i <= InW; i++) if (mag[c][i]) msb_c[c] = 6'(i);
    end
    msb = msb_c_q[0];
    if (msb_c_q[1] > msb) msb = msb_c_q[1];
    if (msb_c_q[2] > msb) msb = msb_c_q[2];
  end

  // Shifted vector: |v_c| < 2^12 (14-bit signed is enough).
  logic signed [13:0] v_q [3];
  logic signed [InW-1:0] shifted [3];
  always_comb begin
    for (int c = 0; c < 3; c++) begin
      if (msb < 6'd11) shifted[c] = in_q[c] <<< (6'd11 - msb);
      else             shifted[c] = in_q[c] >>> (msb - 6'd11);
    end
  end

  logic [27:0] r;
  logic [27:0] sq [3];
  always_comb begin
    for (int c = 0; c < 3; c++) sq[c] = 28'($signed(v_q[c]) * $signed(v_q[c]));
    r = sq[0] + sq[1] + sq[2];
  end
  logic [27:0] r_q;
  logic [12:0] r_hi;
  assign r_hi = r_q[27:15];
  always_comb begin
    if (r_hi < 13'd128)      lut_idx = 9'd0;
    else if (r_hi > 13'd511) lut_idx = 9'd383;
    else                     lut_idx = 9'(r_hi - 13'd128);
  end

  logic signed [35:0] prod [3];
  logic signed [15:0] out_q [3];
  always_comb begin
    for (int c = 0; c < 3; c++) prod[c] = 36'(v_q[c]) * $signed({16'd0, lut_rd_q}) + 36'sd32768;
  end

  assign in_ready_o  = (state_q == StIdle);
  assign out_valid_o = (state_q == StOut);
  assign out_vec_o   = {out_q[2], out_q[1], out_q[0]};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) state_q <= StIdle;
    else begin
      unique case (state_q)
        StIdle:   if (in_valid_i) state_q <= StMsb;
        StMsb:    state_q <= StShift;
        StShift:  state_q <= StSquare;
        StSquare: if (r < 28'h100_0000) state_q <= StLut;
        StLut:    state_q <= StMul;
        StMul:    state_q <= StOut;
        StOut:    if (out_ready_i) state_q <= StIdle;
        default:  state_q <= StIdle;
      endcase
    end
  end

  always_ff @(posedge clk_i) begin
    unique case (state_q)
      StIdle: begin
        if (in_valid_i)
          for (int c = 0; c < 3; c++) in_q[c] <= in_vec_i[c*InW +: InW];
      end
      StMsb:   for (int c = 0; c < 3; c++) msb_c_q[c] <= msb_c[c];
      StShift: for (int c = 0; c < 3; c++) v_q[c] <= shifted[c][13:0];
      StSquare: begin
        r_q <= r;
        if (r >= 28'h100_0000) for (int c = 0; c < 3; c++) v_q[c] <= v_q[c] >>> 1;
      end
      StMul: for (int c = 0; c < 3; c++) out_q[c] <= prod[c][31:16];
      default: ;
    endcase
  end

  logic unused;
  assign unused = ^{r_q[14:0], lut_wr_i.data[31:20], lut_wr_i.idx[9], prod[0][35:32], prod[0][15:0],
                    prod[1][35:32], prod[1][15:0], prod[2][35:32], prod[2][15:0]};
endmodule
