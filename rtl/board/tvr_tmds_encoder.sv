// tvr_tmds_encoder: one DVI 1.0 TMDS channel, 8b/10b (DVI 1.0 section 3.2.2).
//   in : de_i, data_i (a pixel byte while de_i), ctrl_i ({C1, C0}, while !de_i), one per clock
//   out: q_o, the 10-bit symbol, 2 cycles later (bit 0 is sent first)
//   Stage 1 minimises transitions (XOR or XNOR chain, q_m[8] says which); stage 2 keeps the DC
//   balance: the running disparity cnt (ones minus zeros sent since the last control period,
//   always even, within -8..+8) picks whether q_m[7:0] goes out inverted (q[9] = 1).
//   A control period sends one of the four tokens and resets cnt to 0.
//   Twin: tmds_encode() in tb/tmds.h.
module tvr_tmds_encoder (
  input  logic       clk_i,
  input  logic       rst_ni,
  input  logic       de_i,
  input  logic [7:0] data_i,
  input  logic [1:0] ctrl_i,
  output logic [9:0] q_o
);
  // Stage 1: transition minimising.
  logic [3:0] n1_d;
  logic       use_xnor;
  logic [8:0] qm_d;
  always_comb begin
    n1_d = '0;
    for (int i = 0; i < 8; i++) n1_d = n1_d + {3'd0, data_i[i]};
    use_xnor = (n1_d > 4'd4) || (n1_d == 4'd4 && !data_i[0]);
    // q_m[i] = q_m[i-1] XOR / XNOR data[i]: the parity of data[i:0], inverted at odd i for XNOR
    for (int i = 0; i < 8; i++)
      qm_d[i] = (^(data_i & 8'((9'd1 << (i + 1)) - 9'd1))) ^ (use_xnor && (i % 2 == 1));
    qm_d[8] = !use_xnor;
  end

  logic       de_q;
  logic [1:0] ctrl_q;
  logic [8:0] qm_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) de_q <= 1'b0;
    else         de_q <= de_i;
  end
  always_ff @(posedge clk_i) begin
    ctrl_q <= ctrl_i;
    qm_q   <= qm_d;
  end

  // Stage 2: DC balance. disp = N1(q_m[7:0]) - N0(q_m[7:0]), in -8..+8 (even).
  logic signed [4:0] cnt_q, cnt_d;
  logic signed [4:0] disp;
  logic [3:0]        n1_qm;
  logic [9:0]        q_d;
  always_comb begin
    n1_qm = '0;
    for (int i = 0; i < 8; i++) n1_qm = n1_qm + {3'd0, qm_q[i]};
    disp = $signed({1'b0, n1_qm}) - 5'sd4;
    disp = disp + disp;                       // N1 - N0 = 2 * N1 - 8
    if (!de_q) begin
      unique case (ctrl_q)
        2'b00:   q_d = 10'b1101010100;
        2'b01:   q_d = 10'b0010101011;
        2'b10:   q_d = 10'b0101010100;
        default: q_d = 10'b1010101011;
      endcase
      cnt_d = '0;
    end else if (cnt_q == '0 || disp == '0) begin
      q_d   = {!qm_q[8], qm_q[8], qm_q[8] ? qm_q[7:0] : ~qm_q[7:0]};
      cnt_d = qm_q[8] ? cnt_q + disp : cnt_q - disp;
    end else if ((!cnt_q[4] && !disp[4]) || (cnt_q[4] && disp[4])) begin
      // same sign as the running disparity: invert
      q_d   = {1'b1, qm_q[8], ~qm_q[7:0]};
      cnt_d = cnt_q + (qm_q[8] ? 5'sd2 : 5'sd0) - disp;
    end else begin
      q_d   = {1'b0, qm_q[8], qm_q[7:0]};
      cnt_d = cnt_q - (qm_q[8] ? 5'sd0 : 5'sd2) + disp;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) cnt_q <= '0;
    else         cnt_q <= cnt_d;
  end
  always_ff @(posedge clk_i) q_o <= q_d;
endmodule
