// tvr_shade_smooth: KxK normal smoothing, K = 3 or 5 (ref/README.md section 8, "Smoothing").
//   Twin of tvr::Shade::smooth (ref/src/model/shade.cpp).
//   in/out: {pixel (75 bits), n_k, n_b, n_a (Q1.14, 16 bits each)}, raster order.
//   For a pixel with a hit: sum n_q over the KxK pixels q with a hit and
//   ((n_q . n_P) >> 14) >= smooth_thr, normalise the sum (tvr_normalize); a zero sum keeps n_P.
//   Line buffer: a ring of 8 rows x 2^clog2(MaxBpW) records (one RAM, 1 write + 1 read port);
//   pixel (c, r) starts once (c+K/2, r+K/2) (clamped) has arrived. One tap read per cycle:
//   K*K + ~9 cycles per hit pixel, 3 per empty pixel. smooth_k = 0: a wire from in to out.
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
  input  logic [122:0]         in_data_i,
  output logic                 out_valid_o,
  input  logic                 out_ready_i,
  output logic [122:0]         out_data_o
);
  localparam int unsigned ColW = (MaxBpW > 1) ? $clog2(MaxBpW) : 1;

  typedef enum logic [2:0] {StIdle, StWait, StP, StTap, StSum, StNorm, StNormWait, StOut} state_e;
  state_e state_q;

  logic        bypass;
  logic [15:0] half;
  assign bypass = (cfg_i.smooth_k != 4'd3) && (cfg_i.smooth_k != 4'd5);
  assign half   = (cfg_i.smooth_k == 4'd5) ? 16'd2 : 16'd1;

  // ---------------------------------------------------------------- line buffer (8 rows)
  logic [122:0]    lb_q [8 << ColW];
  logic [ColW+2:0] rd_addr;
  logic [122:0]    rd_q;
  logic [15:0]     wr_c_q, wr_r_q, pc_q, pr_q;
  logic            all_in, wr_en, ring_ready;

  assign all_in     = (wr_r_q == cfg_i.bp_h);
  assign ring_ready = (state_q != StIdle) && !all_in && (wr_r_q <= pr_q + half + 16'd1);
  assign wr_en      = !bypass && in_valid_i && ring_ready;
  always_ff @(posedge clk_i) begin
    if (wr_en) lb_q[{wr_r_q[2:0], wr_c_q[ColW-1:0]}] <= in_data_i;
    rd_q <= lb_q[rd_addr];
  end

  logic [15:0] need_c, need_r;
  logic        avail, last_c, last_r;
  assign last_c = (pc_q == cfg_i.bp_w - 16'd1);
  assign last_r = (pr_q == cfg_i.bp_h - 16'd1);
  assign need_c = (pc_q + half > cfg_i.bp_w - 16'd1) ? cfg_i.bp_w - 16'd1 : pc_q + half;
  assign need_r = (pr_q + half > cfg_i.bp_h - 16'd1) ? cfg_i.bp_h - 16'd1 : pr_q + half;
  assign avail  = all_in || (wr_r_q > need_r) || (wr_r_q == need_r && wr_c_q > need_c);

  // ---------------------------------------------------------------- taps
  logic signed [16:0] dr_q, dc_q;     // next tap to read, offsets -half .. half
  logic signed [16:0] tc, tr;
  logic               t_in, t_last, issuing;
  logic               tv_q, tin_q, tlast_q;   // rd_q holds a tap, inside, the last one
  assign tc = $signed({1'b0, pc_q}) + dc_q;
  assign tr = $signed({1'b0, pr_q}) + dr_q;
  assign t_in = (tc >= 0) && (tr >= 0) && (tc < $signed({1'b0, cfg_i.bp_w})) && (tr < $signed({1'b0, cfg_i.bp_h}));
  assign t_last = (dr_q == $signed({1'b0, half})) && (dc_q == $signed({1'b0, half}));
  logic issued_all_q;
  assign issuing = (state_q == StP) || (state_q == StTap && !issued_all_q);

  always_comb begin
    rd_addr = {pr_q[2:0], pc_q[ColW-1:0]};
    if (issuing) rd_addr = {tr[2:0], tc[ColW-1:0]};
  end

  logic [122:0]       p_q;
  logic signed [15:0] np [3], nq [3];
  logic signed [33:0] dot;
  logic signed [23:0] sum_q [3];
  logic               q_hit, take;
  always_comb begin
    for (int i = 0; i < 3; i++) begin
      np[i] = p_q[16*i +: 16];
      nq[i] = rd_q[16*i +: 16];
    end
    dot = 34'(np[0] * nq[0]) + 34'(np[1] * nq[1]) + 34'(np[2] * nq[2]);
  end
  assign q_hit = (rd_q[90:75] != 16'hFFFF);   // the record's depth (pixel bits 42:27, + 48)
  assign take  = tv_q && tin_q && q_hit && ((dot >>> 14) >= 34'(cfg_i.smooth_thr));

  // ---------------------------------------------------------------- normaliser
  logic        nz, norm_in_ready, norm_out_valid;
  logic [47:0] norm_out, n_q;
  assign nz = (sum_q[0] == 0) && (sum_q[1] == 0) && (sum_q[2] == 0);
  tvr_normalize #(.InW(32)) u_normalize (
    .clk_i, .rst_ni, .lut_wr_i,
    .in_valid_i (state_q == StNorm), .in_ready_o (norm_in_ready),
    .in_vec_i ({32'(sum_q[2]), 32'(sum_q[1]), 32'(sum_q[0])}),
    .out_valid_o (norm_out_valid), .out_ready_i (state_q == StNormWait), .out_vec_o (norm_out)
  );

  assign in_ready_o  = bypass ? out_ready_i : ring_ready;
  assign out_valid_o = bypass ? in_valid_i : (state_q == StOut);
  assign out_data_o  = bypass ? in_data_i : {p_q[122:48], n_q};

  // ---------------------------------------------------------------- control
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StIdle;
      wr_c_q  <= '0;
      wr_r_q  <= '0;
      pc_q    <= '0;
      pr_q    <= '0;
    end else if (start_i) begin
      state_q <= bypass ? StIdle : StWait;
      wr_c_q  <= '0;
      wr_r_q  <= '0;
      pc_q    <= '0;
      pr_q    <= '0;
    end else begin
      if (wr_en) begin
        if (wr_c_q == cfg_i.bp_w - 16'd1) begin
          wr_c_q <= '0;
          wr_r_q <= wr_r_q + 16'd1;
        end else begin
          wr_c_q <= wr_c_q + 16'd1;
        end
      end
      unique case (state_q)
        StIdle: ;
        StWait: if (avail) state_q <= StP;
        StP:    state_q <= (rd_q[90:75] == 16'hFFFF) ? StOut : StTap;
        StTap:  if (tv_q && tlast_q) state_q <= StSum;
        StSum:  state_q <= nz ? StOut : StNorm;
        StNorm: if (norm_in_ready) state_q <= StNormWait;
        StNormWait: if (norm_out_valid) state_q <= StOut;
        StOut: begin
          if (out_ready_i) begin
            if (last_c) begin
              pc_q <= '0;
              pr_q <= pr_q + 16'd1;
              state_q <= last_r ? StIdle : StWait;
            end else begin
              pc_q <= pc_q + 16'd1;
              state_q <= StWait;
            end
          end
        end
        default: state_q <= StIdle;
      endcase
    end
  end

  always_ff @(posedge clk_i) begin
    tv_q    <= issuing;
    tin_q   <= t_in;
    tlast_q <= t_last;
    unique case (state_q)
      StWait: begin
        dr_q <= -$signed({1'b0, half});
        dc_q <= -$signed({1'b0, half});
        issued_all_q <= 1'b0;
        for (int i = 0; i < 3; i++) sum_q[i] <= '0;
      end
      StP: begin
        p_q <= rd_q;
        n_q <= rd_q[47:0];
      end
      default: ;
    endcase
    if (issuing) begin
      if (t_last) issued_all_q <= 1'b1;
      if (dc_q == $signed({1'b0, half})) begin
        dc_q <= -$signed({1'b0, half});
        dr_q <= dr_q + 17'sd1;
      end else begin
        dc_q <= dc_q + 17'sd1;
      end
    end
    if (state_q == StTap && take)
      for (int i = 0; i < 3; i++) sum_q[i] <= sum_q[i] + 24'(nq[i]);
    if (state_q == StNormWait && norm_out_valid) n_q <= norm_out;
  end

  logic unused;
  assign unused = ^{cfg_i, rd_q[122:91], rd_q[74:48], dot[13:0]};
endmodule
