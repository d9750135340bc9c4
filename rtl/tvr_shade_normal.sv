// tvr_shade_normal: unit normals of the base-plane pixels, five-polygon or gradient
//   (ref/README.md section 8, "Neighbours", "Five-polygon normal", "Gradient normal").
//   Twin of tvr::Shade::normals (ref/src/model/shade.cpp).
//   in : base-plane pixels, raster order (bp_pixel_t)
//   out: {pixel, n_k, n_b, n_a} (75 + 3*16 bits), raster order; n = 0 for a pixel without a hit
//   Line buffer: a ring of 4 rows x 2^clog2(MaxBpW) pixels (one RAM, 1 write + 1 read port).
//   Pixel (c, r) starts once pixel (c+1, r+1) (clamped to the image) has arrived. Polygon:
//   5 reads, 4 cross products (one per cycle, products registered, then summed); the quad term equals the sum of the four
//   triangles, so with all four neighbours valid the sum is doubled. Gradient: 6 voxel reads
//   (all issued, then collected; per-bank in-order FIFOs, at most MaxOutstanding per bank).
//   Then the shared normaliser. About 15 cycles per hit pixel (polygon), 2 per empty pixel.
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
  output logic [122:0]              out_data_o,
  output logic [Lanes-1:0]          mc_req_valid_o,
  input  logic [Lanes-1:0]          mc_req_ready_i,
  output logic [Lanes*MemAddrW-1:0] mc_req_addr_o,
  input  logic [Lanes-1:0]          mc_rsp_valid_i,
  input  logic [Lanes*8-1:0]        mc_rsp_data_i
);
  localparam int unsigned ColW  = (MaxBpW > 1) ? $clog2(MaxBpW) : 1;
  localparam int unsigned LgP   = $clog2(Lanes);
  localparam int unsigned BankW = (Lanes > 1) ? LgP : 1;
  localparam int unsigned OutW  = $clog2(MaxOutstanding + 1);

  typedef enum logic [3:0] {
    StIdle, StWait, StP, StNb, StCross, StAcc, StSum, StNorm, StNormWait, StGIssue, StGCollect, StGrad, StOut
  } state_e;
  state_e state_q;

  // ---------------------------------------------------------------- line buffer (4 rows)
  logic [74:0]       lb_q [4 << ColW];
  logic [ColW+1:0]   rd_addr;
  logic [74:0]       rd_q;
  logic [15:0]       wr_c_q, wr_r_q;   // next pixel to arrive
  logic              all_in;
  logic [15:0]       pc_q, pr_q;       // pixel being processed
  logic              wr_en;

  assign all_in     = (wr_r_q == cfg_i.bp_h);
  // Row wr_r overwrites row wr_r - 4; pixel pr needs rows pr-1 .. pr+1.
  assign in_ready_o = (state_q != StIdle) && !all_in && (wr_r_q <= pr_q + 16'd2);
  assign wr_en      = in_valid_i && in_ready_o;
  always_ff @(posedge clk_i) begin
    if (wr_en) lb_q[{wr_r_q[1:0], wr_c_q[ColW-1:0]}] <= in_pixel_i;
    rd_q <= lb_q[rd_addr];
  end

  logic [15:0] need_c, need_r;
  logic        avail, last_c, last_r;
  assign last_c = (pc_q == cfg_i.bp_w - 16'd1);
  assign last_r = (pr_q == cfg_i.bp_h - 16'd1);
  assign need_c = last_c ? pc_q : pc_q + 16'd1;
  assign need_r = last_r ? pr_q : pr_q + 16'd1;
  assign avail  = all_in || (wr_r_q > need_r) || (wr_r_q == need_r && wr_c_q > need_c);

  // ---------------------------------------------------------------- neighbours E, N, W, S
  logic [1:0]  nb_q;                 // neighbour whose read is in flight
  logic        nb_in_q;              // ... and whether it is inside the base plane
  logic signed [16:0] nbc, nbr;      // its column, row
  logic        nb_in;
  logic [1:0]  nb_sel;               // neighbour to read this cycle
  always_comb begin
    nbc = $signed({1'b0, pc_q});
    nbr = $signed({1'b0, pr_q});
    unique case (nb_sel)
      2'd0: nbc = nbc + 17'sd1;
      2'd1: nbr = nbr + 17'sd1;
      2'd2: nbc = nbc - 17'sd1;
      default: nbr = nbr - 17'sd1;
    endcase
  end
  assign nb_in = (nbc >= 0) && (nbr >= 0) && (nbc < $signed({1'b0, cfg_i.bp_w})) &&
                 (nbr < $signed({1'b0, cfg_i.bp_h}));

  tvr_pkg::bp_pixel_t p_q, q_px;
  assign q_px = rd_q;

  // Neighbour validity and scaled differences D' (|D'| < 2^17).
  logic signed [9:0]  dif [3];
  logic signed [19:0] dsc [3];
  logic [15:0]        ddepth;
  logic               q_ok;
  assign dif[0] = $signed({1'b0, q_px.hit_a}) - $signed({1'b0, p_q.hit_a});
  assign dif[1] = $signed({1'b0, q_px.hit_b}) - $signed({1'b0, p_q.hit_b});
  assign dif[2] = $signed({1'b0, q_px.hit_k}) - $signed({1'b0, p_q.hit_k});
  assign dsc[0] = dif[0] * $signed({1'b0, cfg_i.nsc_a});
  assign dsc[1] = dif[1] * $signed({1'b0, cfg_i.nsc_b});
  assign dsc[2] = dif[2] * $signed({1'b0, cfg_i.nsc_k});
  assign ddepth = (q_px.depth > p_q.depth) ? q_px.depth - p_q.depth : p_q.depth - q_px.depth;
  assign q_ok   = nb_in_q && (q_px.depth != 16'hFFFF) && (ddepth <= {12'd0, cfg_i.max_jump});

  logic signed [19:0] d_q [12];   // neighbour q, component i at 3*q + i
  logic [3:0]         ok_q;

  // One cross product per cycle: D[q] x D[q+1], in two stages for fmax: StCross registers
  // the six products of pair cq (prod_q, pv_q: both neighbours valid), the next cycle adds
  // their differences to sum_q (the last pair's in StAcc).
  logic [1:0]         cq_q, cq_n;
  assign cq_n = cq_q + 2'd1;
  logic signed [19:0] ca [3], cb [3];
  logic signed [39:0] prod_q [6];     // a1*b2, a2*b1, a2*b0, a0*b2, a0*b1, a1*b0
  logic               pv_q;
  logic signed [41:0] cr [3];
  logic signed [41:0] sum_q [3];
  always_comb begin
    for (int i = 0; i < 3; i++) begin
      ca[i] = d_q[3*32'(cq_q) + i];
      cb[i] = d_q[3*32'(cq_n) + i];
    end
    cr[0] = 42'(prod_q[0]) - 42'(prod_q[1]);
    cr[1] = 42'(prod_q[2]) - 42'(prod_q[3]);
    cr[2] = 42'(prod_q[4]) - 42'(prod_q[5]);
  end

  // ---------------------------------------------------------------- gradient taps
  logic [2:0]         gt_q;           // tap: axis gt/2 (a, b, k), gt[0] = +1
  logic signed [9:0]  hx, hy, hz;     // hit in (x, y, z)
  logic signed [9:0]  tx, ty, tz;
  logic [1:0]         g_axis;         // volume axis of the tap
  logic               g_in;
  logic [7:0]         vx, vy, vz, vx_word;
  logic [9:0]         xyz_sum;
  logic [BankW-1:0]   g_bank;
  logic [41:0]        g_addr;
  always_comb begin
    unique case (cfg_i.k_axis)
      2'd0:    begin hx = {1'b0, p_q.hit_k}; hy = {1'b0, p_q.hit_a}; hz = {1'b0, p_q.hit_b}; end
      2'd1:    begin hx = {1'b0, p_q.hit_b}; hy = {1'b0, p_q.hit_k}; hz = {1'b0, p_q.hit_a}; end
      default: begin hx = {1'b0, p_q.hit_a}; hy = {1'b0, p_q.hit_b}; hz = {1'b0, p_q.hit_k}; end
    endcase
    // Axis of a = (k+1)%3, b = (k+2)%3, k.
    unique case (gt_q[2:1])
      2'd0:    g_axis = (cfg_i.k_axis == 2'd2) ? 2'd0 : cfg_i.k_axis + 2'd1;
      2'd1:    g_axis = (cfg_i.k_axis == 2'd0) ? 2'd2 : cfg_i.k_axis - 2'd1;
      default: g_axis = cfg_i.k_axis;
    endcase
    tx = hx;
    ty = hy;
    tz = hz;
    unique case (g_axis)
      2'd0:    tx = gt_q[0] ? hx + 10'sd1 : hx - 10'sd1;
      2'd1:    ty = gt_q[0] ? hy + 10'sd1 : hy - 10'sd1;
      default: tz = gt_q[0] ? hz + 10'sd1 : hz - 10'sd1;
    endcase
  end
  assign g_in = (tx >= 0) && (tx <= $signed({2'd0, cfg_i.nx_m1})) && (ty >= 0) &&
                (ty <= $signed({2'd0, cfg_i.ny_m1})) && (tz >= 0) && (tz <= $signed({2'd0, cfg_i.nz_m1}));
  assign vx = tx[7:0];
  assign vy = ty[7:0];
  assign vz = tz[7:0];
  assign vx_word = vx >> LgP;
  assign xyz_sum = {2'd0, vx} + {2'd0, vy} + {2'd0, vz};
  assign g_bank  = (Lanes > 1) ? xyz_sum[BankW-1:0] : '0;
  assign g_addr  = 42'(vx_word) + 42'(cfg_i.stride_y) * 42'(vy) + 42'(cfg_i.stride_z) * 42'(vz);

  logic [OutW-1:0]  outst_q [Lanes];
  logic [Lanes-1:0] room, rsp_pop, rsp_valid;
  logic [Lanes*8-1:0] rsp_data;
  logic [5:0]       g_read_q;
  logic [BankW-1:0] g_bank_q [6];
  logic [7:0]       g_val_q [6];
  logic             g_fire, g_have;
  logic [BankW-1:0] c_bank;
  always_comb begin
    for (int b = 0; b < Lanes; b++) room[b] = (32'(outst_q[b]) < MaxOutstanding);
  end
  assign g_fire = (state_q == StGIssue) && (!g_in || (mc_req_ready_i[g_bank] && room[g_bank]));
  always_comb begin
    for (int b = 0; b < Lanes; b++) begin
      mc_req_valid_o[b] = (state_q == StGIssue) && g_in && room[b] && (g_bank == BankW'(b));
      mc_req_addr_o[b*MemAddrW +: MemAddrW] = g_addr[MemAddrW-1:0];
    end
  end
  assign c_bank = g_bank_q[gt_q];
  assign g_have = !g_read_q[gt_q] || rsp_valid[c_bank];
  always_comb begin
    for (int b = 0; b < Lanes; b++)
      rsp_pop[b] = (state_q == StGCollect) && g_read_q[gt_q] && (c_bank == BankW'(b)) && rsp_valid[b];
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      for (int b = 0; b < Lanes; b++) outst_q[b] <= '0;
    end else begin
      for (int b = 0; b < Lanes; b++)
        outst_q[b] <= outst_q[b] + OutW'(mc_req_valid_o[b] && mc_req_ready_i[b]) - OutW'(rsp_pop[b]);
    end
  end
  logic [Lanes-1:0] rsp_in_ready, rsp_full, rsp_empty;
  logic [OutW*Lanes-1:0] rsp_count;
  for (genvar b = 0; b < Lanes; b++) begin : g_bank_fifo
    tvr_fifo #(.Depth(MaxOutstanding), .Width(8)) u_rsp_fifo (
      .clk_i, .rst_ni,
      .in_valid_i (mc_rsp_valid_i[b]), .in_ready_o (rsp_in_ready[b]), .in_data_i (mc_rsp_data_i[b*8 +: 8]),
      .out_valid_o (rsp_valid[b]), .out_ready_i (rsp_pop[b]), .out_data_o (rsp_data[b*8 +: 8]),
      .count_o (rsp_count[b*OutW +: OutW]), .full_o (rsp_full[b]), .empty_o (rsp_empty[b])
    );
  end

  // Gradient normal: N = -(v(+1) - v(-1)) * sc' per axis.
  logic signed [9:0]  gd [3];
  logic signed [19:0] gn [3];
  assign gd[0] = $signed({2'd0, g_val_q[1]}) - $signed({2'd0, g_val_q[0]});
  assign gd[1] = $signed({2'd0, g_val_q[3]}) - $signed({2'd0, g_val_q[2]});
  assign gd[2] = $signed({2'd0, g_val_q[5]}) - $signed({2'd0, g_val_q[4]});
  assign gn[0] = -(gd[0] * $signed({1'b0, cfg_i.gsc_a}));
  assign gn[1] = -(gd[1] * $signed({1'b0, cfg_i.gsc_b}));
  assign gn[2] = -(gd[2] * $signed({1'b0, cfg_i.gsc_k}));

  // ---------------------------------------------------------------- normaliser
  logic signed [31:0] nv_q [3];        // vector to normalise (int32 as the reference)
  logic               nz;              // it is zero
  logic               norm_in_ready, norm_out_valid;
  logic [47:0]        norm_out;
  logic [47:0]        n_q;
  assign nz = (nv_q[0] == 0) && (nv_q[1] == 0) && (nv_q[2] == 0);
  tvr_normalize #(.InW(32)) u_normalize (
    .clk_i, .rst_ni, .lut_wr_i,
    .in_valid_i (state_q == StNorm && !nz), .in_ready_o (norm_in_ready),
    .in_vec_i ({nv_q[2], nv_q[1], nv_q[0]}),
    .out_valid_o (norm_out_valid), .out_ready_i (state_q == StNormWait), .out_vec_o (norm_out)
  );

  // Polygon sum: doubled when all four neighbours are valid, negated when V_k < 0.
  logic signed [41:0] psum [3];
  always_comb begin
    for (int i = 0; i < 3; i++) begin
      psum[i] = (ok_q == 4'hF) ? sum_q[i] <<< 1 : sum_q[i];
      if (cfg_i.view_k < 0) psum[i] = -psum[i];
    end
  end

  // ---------------------------------------------------------------- read address
  always_comb begin
    nb_sel = 2'd0;
    if (state_q == StNb) nb_sel = nb_q + 2'd1;
    rd_addr = {pr_q[1:0], pc_q[ColW-1:0]};
    if (state_q == StP || state_q == StNb) rd_addr = {nbr[1:0], nbc[ColW-1:0]};
  end

  assign out_valid_o = (state_q == StOut);
  assign out_data_o  = {p_q, n_q};

  // ---------------------------------------------------------------- control
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StIdle;
      wr_c_q  <= '0;
      wr_r_q  <= '0;
      pc_q    <= '0;
      pr_q    <= '0;
    end else begin
      if (start_i) begin
        state_q <= StWait;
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
          StWait:  if (avail) state_q <= StP;
          StP:     state_q <= (q_px.depth == 16'hFFFF) ? StOut : (cfg_i.gradient ? StGIssue : StNb);
          StNb:    if (nb_q == 2'd3) state_q <= StCross;
          StCross: if (cq_q == 2'd3) state_q <= StAcc;
          StAcc:   state_q <= StSum;
          StSum:   state_q <= StNorm;
          StNorm:  if (nz) state_q <= StOut; else if (norm_in_ready) state_q <= StNormWait;
          StNormWait: if (norm_out_valid) state_q <= StOut;
          StGIssue: if (g_fire && gt_q == 3'd5) state_q <= StGCollect;
          StGCollect: if (g_have && gt_q == 3'd5) state_q <= StGrad;
          StGrad:  state_q <= StNorm;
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
  end

  always_ff @(posedge clk_i) begin
    unique case (state_q)
      StWait: begin
        nb_q    <= 2'd3;   // the read issued in StP is neighbour 0 (E)
        nb_in_q <= nb_in;
        cq_q    <= 2'd0;
        pv_q    <= 1'b0;
        gt_q    <= 3'd0;
        ok_q    <= '0;
        for (int i = 0; i < 3; i++) sum_q[i] <= '0;
      end
      StP: begin
        p_q     <= q_px;
        n_q     <= '0;
        nb_q    <= 2'd0;
        nb_in_q <= nb_in;
      end
      StNb: begin
        // Data of neighbour nb_q; the read of nb_q + 1 goes out.
        ok_q[nb_q] <= q_ok;
        for (int i = 0; i < 3; i++) d_q[3*32'(nb_q) + i] <= dsc[i];
        nb_q    <= nb_q + 2'd1;
        nb_in_q <= nb_in;
      end
      StCross: begin
        prod_q[0] <= ca[1] * cb[2];
        prod_q[1] <= ca[2] * cb[1];
        prod_q[2] <= ca[2] * cb[0];
        prod_q[3] <= ca[0] * cb[2];
        prod_q[4] <= ca[0] * cb[1];
        prod_q[5] <= ca[1] * cb[0];
        pv_q <= ok_q[cq_q] && ok_q[cq_n];
        if (pv_q) for (int i = 0; i < 3; i++) sum_q[i] <= sum_q[i] + cr[i];
        cq_q <= cq_q + 2'd1;
      end
      StAcc: if (pv_q) for (int i = 0; i < 3; i++) sum_q[i] <= sum_q[i] + cr[i];
      StSum: for (int i = 0; i < 3; i++) nv_q[i] <= psum[i][31:0];
      StGIssue: begin
        if (g_fire) begin
          g_read_q[gt_q] <= g_in;
          g_bank_q[gt_q] <= g_bank;
          gt_q <= (gt_q == 3'd5) ? 3'd0 : gt_q + 3'd1;
        end
      end
      StGCollect: begin
        if (g_have) begin
          g_val_q[gt_q] <= g_read_q[gt_q] ? rsp_data[32'(c_bank)*8 +: 8] : 8'd0;
          gt_q <= gt_q + 3'd1;
        end
      end
      StGrad: for (int i = 0; i < 3; i++) nv_q[i] <= 32'(gn[i]);
      StNorm: if (nz) n_q <= {cfg_i.view_k, cfg_i.view_b, cfg_i.view_a};
      StNormWait: if (norm_out_valid) n_q <= norm_out;
      default: ;
    endcase
  end

  logic unused;
  assign unused = ^{cfg_i, rsp_in_ready, rsp_full, rsp_empty, rsp_count, g_addr, xyz_sum, gd[0], gd[1], gd[2]};
endmodule
