// tvr_shade_gradient: the gradient of each hit pixel's voxel from the volume, central
//   differences or the 3x3x3 Sobel operator (ref/README.md section 8, "Gradient normal",
//   "Sobel normal"). Part of tvr::Shade::normals (ref/src/model/shade.cpp).
//   in : base-plane pixels, raster order, valid/ready
//   out: the pixel, N = (-g_a * sc'_a, -g_b * sc'_b, -g_k * sc'_k) (0 without a hit), whether
//        N = 0 and whether the pixel has a hit; valid/ready, in order
//   Taps: t = 0..26 is the offset (t % 3 - 1, t / 3 % 3 - 1, t / 9 - 1) along (a, b, k);
//   gradient reads the 6 on the axes, sobel the 26 around the centre. A tap's bank is
//   (x + y + z) mod P, the centre's bank plus the tap's class (o_a + o_b + o_k) mod P, so in
//   one pixel every class has its own bank. Issue: each cycle every class sends its next tap
//   to its bank (a tap outside the volume reads 0 without a request); when all are out the
//   pixel waits in a FIFO (PixDepth) with the taps it read. Collect: every class takes its
//   next value from its bank's response FIFO (in request order) and adds it times the tap's
//   weights (0, +-1, +-2, +-4: shifts) to g. Cycles per hit pixel: 1 + the largest class,
//   gradient 7 (P = 1, 2) or 4 (P = 4, 8), sobel 27 (P = 1), 15 (2), 8 (4), 7 (8), if memory
//   keeps up; 1 per pixel without a hit; memory latency is hidden while PixDepth pixels cover
//   it. A bank takes a request only while fewer than MaxOutstanding of its responses are
//   unconsumed, so the response FIFOs never overflow.
module tvr_shade_gradient #(
  parameter int unsigned Lanes = 4,
  parameter int unsigned MemAddrW = 24,
  parameter int unsigned MaxOutstanding = 16,
  parameter int unsigned PixDepth = 8
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  tvr_pkg::cfg_t             cfg_i,
  input  logic                      in_valid_i,
  output logic                      in_ready_o,
  input  tvr_pkg::bp_pixel_t        in_pixel_i,
  output logic                      out_valid_o,
  input  logic                      out_ready_i,
  output tvr_pkg::bp_pixel_t        out_pixel_o,
  output logic [3*32-1:0]           out_vec_o,    // {k, b, a}, signed 32 bits each
  output logic                      out_zero_o,
  output logic                      out_hit_o,
  output logic [Lanes-1:0]          mc_req_valid_o,
  input  logic [Lanes-1:0]          mc_req_ready_i,
  output logic [Lanes*MemAddrW-1:0] mc_req_addr_o,
  input  logic [Lanes-1:0]          mc_rsp_valid_i,
  input  logic [Lanes*8-1:0]        mc_rsp_data_i,
  output logic                      fault_rsp_o   // a response found its bank's FIFO full
);
  localparam int unsigned Taps  = 27;
  localparam int unsigned LgP   = $clog2(Lanes);
  localparam int unsigned BankW = (Lanes > 1) ? LgP : 1;
  localparam int unsigned TapW  = 5;
  localparam int unsigned OutW  = $clog2(MaxOutstanding + 1);
  localparam int unsigned PixW  = tvr_pkg::BpPixelW + Taps + BankW;  // {pixel, read, centre bank}
  localparam int unsigned CntW  = $clog2(PixDepth + 1);

  // ---------------------------------------------------------------- taps of the mode, classes
  logic [Taps-1:0] active;               // the mode's taps
  logic [Taps-1:0] cls_mask [Lanes];     // the taps of class r
  always_comb begin
    for (int t = 0; t < Taps; t++) begin
      active[t] = cfg_i.sobel ? (t != 13) : (t == 4 || t == 10 || t == 12 || t == 14 || t == 16 || t == 22);
      for (int r = 0; r < Lanes; r++) cls_mask[r][t] = ((t % 3 + t / 3 % 3 + t / 9 + 5) % Lanes == r);
    end
  end

  // Offset of tap t along a, b, k, signed 2 bits each.
  logic signed [1:0] off_a [Taps], off_b [Taps], off_k [Taps];
  always_comb begin
    for (int t = 0; t < Taps; t++) begin
      off_a[t] = 2'(t % 3) - 2'sd1;
      off_b[t] = 2'(t / 3 % 3) - 2'sd1;
      off_k[t] = 2'(t / 9) - 2'sd1;
    end
  end

  // ---------------------------------------------------------------- issue
  logic               busy_q;            // a hit pixel's taps are going out
  logic [Taps-1:0]    pend_q;            // its taps not sent yet
  logic [Taps-1:0]    read_q;            // its taps sent to memory (inside the volume)
  tvr_pkg::bp_pixel_t ip_q;
  logic signed [9:0]  hx_q, hy_q, hz_q;  // the hit voxel (x, y, z)
  logic [BankW-1:0]   base_q;            // its bank
  logic [MemAddrW-1:0] ay_q, az_q;       // SY * y, SZ * z (word addresses wrap at 2^MemAddrW)
  logic               pf_push, pf_full, pf_valid, pf_pop;
  logic [PixW-1:0]    pf_in, pf_out;
  logic               in_hit;
  logic signed [9:0]  hx, hy, hz;
  logic [9:0]         h_sum;

  assign in_hit     = (in_pixel_i.depth != 16'hFFFF);
  assign in_ready_o = !busy_q && !pf_full;
  always_comb begin
    unique case (cfg_i.k_axis)
      2'd0:    begin hx = {1'b0, in_pixel_i.hit_k}; hy = {1'b0, in_pixel_i.hit_a}; hz = {1'b0, in_pixel_i.hit_b}; end
      2'd1:    begin hx = {1'b0, in_pixel_i.hit_b}; hy = {1'b0, in_pixel_i.hit_k}; hz = {1'b0, in_pixel_i.hit_a}; end
      default: begin hx = {1'b0, in_pixel_i.hit_a}; hy = {1'b0, in_pixel_i.hit_b}; hz = {1'b0, in_pixel_i.hit_k}; end
    endcase
  end
  assign h_sum = {2'd0, hx[7:0]} + {2'd0, hy[7:0]} + {2'd0, hz[7:0]};

  // Per class r: its next tap, the tap's voxel (x, y, z) through the axis permutation, whether
  // it is inside, its bank and word address (x >> log2 P) + SY*y + SZ*z.
  logic [TapW-1:0]    i_tap [Lanes];
  logic [Lanes-1:0]   i_have, i_in, i_fire;
  logic [BankW-1:0]   i_bank [Lanes];
  logic [MemAddrW-1:0] i_addr [Lanes];
  logic [Taps-1:0]    i_sent;
  logic signed [1:0]  ox, oy, oz;
  logic signed [9:0]  tx, ty, tz;
  logic [MemAddrW-1:0] ay_t, az_t;
  logic [Lanes-1:0]   room;
  logic [OutW-1:0]    outst_q [Lanes];
  always_comb begin
    for (int b = 0; b < Lanes; b++) room[b] = (32'(outst_q[b]) < MaxOutstanding);
  end
  always_comb begin
    i_sent = '0;
    ox = '0;
    oy = '0;
    oz = '0;
    tx = '0;
    ty = '0;
    tz = '0;
    ay_t = '0;
    az_t = '0;
    for (int r = 0; r < Lanes; r++) begin
      i_tap[r]  = '0;
      i_have[r] = 1'b0;
      for (int t = Taps - 1; t >= 0; t--)
        if (pend_q[t] && cls_mask[r][t]) begin
          i_tap[r]  = TapW'(t);
          i_have[r] = 1'b1;
        end
      unique case (cfg_i.k_axis)
        2'd0:    begin ox = off_k[i_tap[r]]; oy = off_a[i_tap[r]]; oz = off_b[i_tap[r]]; end
        2'd1:    begin ox = off_b[i_tap[r]]; oy = off_k[i_tap[r]]; oz = off_a[i_tap[r]]; end
        default: begin ox = off_a[i_tap[r]]; oy = off_b[i_tap[r]]; oz = off_k[i_tap[r]]; end
      endcase
      tx = hx_q + 10'(ox);
      ty = hy_q + 10'(oy);
      tz = hz_q + 10'(oz);
      ay_t = (oy == 2'sd0) ? ay_q : (oy == 2'sd1) ? ay_q + MemAddrW'(cfg_i.stride_y) : ay_q - MemAddrW'(cfg_i.stride_y);
      az_t = (oz == 2'sd0) ? az_q : (oz == 2'sd1) ? az_q + MemAddrW'(cfg_i.stride_z) : az_q - MemAddrW'(cfg_i.stride_z);
      i_in[r]   = (tx >= 0) && (tx <= $signed({2'd0, cfg_i.nx_m1})) && (ty >= 0) &&
                  (ty <= $signed({2'd0, cfg_i.ny_m1})) && (tz >= 0) && (tz <= $signed({2'd0, cfg_i.nz_m1}));
      i_bank[r] = BankW'(base_q + BankW'(r));
      i_addr[r] = (MemAddrW'(tx[7:0]) >> LgP) + ay_t + az_t;
      i_fire[r] = busy_q && i_have[r] && (!i_in[r] || (mc_req_ready_i[i_bank[r]] && room[i_bank[r]]));
      if (i_fire[r]) i_sent[i_tap[r]] = 1'b1;
    end
  end
  // Bank b serves class (b - centre bank) mod P.
  logic [BankW-1:0] b_cls [Lanes];
  always_comb begin
    for (int b = 0; b < Lanes; b++) begin
      b_cls[b] = (Lanes > 1) ? BankW'(BankW'(b) - base_q) : '0;
      mc_req_valid_o[b] = busy_q && i_have[b_cls[b]] && i_in[b_cls[b]] && room[b];
      mc_req_addr_o[b*MemAddrW +: MemAddrW] = i_addr[b_cls[b]];
    end
  end

  // A pixel without a hit goes to the FIFO at once; a hit pixel with its last taps.
  logic [Taps-1:0] read_now;
  logic            i_last;
  always_comb begin
    read_now = read_q;
    for (int r = 0; r < Lanes; r++) if (i_fire[r] && i_in[r]) read_now[i_tap[r]] = 1'b1;
    i_last  = busy_q && ((pend_q & ~i_sent) == '0);
    pf_push = i_last;
    pf_in   = {ip_q, read_now, base_q};
    if (in_valid_i && in_ready_o && !in_hit) begin
      pf_push = 1'b1;
      pf_in   = {in_pixel_i, {Taps{1'b0}}, BankW'(0)};
    end
  end

  logic [Lanes-1:0] rsp_pop, rsp_valid;
  logic [Lanes*8-1:0] rsp_data;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q <= 1'b0;
      for (int b = 0; b < Lanes; b++) outst_q[b] <= '0;
    end else begin
      if (in_valid_i && in_ready_o && in_hit) busy_q <= 1'b1;
      else if (i_last) busy_q <= 1'b0;
      for (int b = 0; b < Lanes; b++)
        outst_q[b] <= outst_q[b] + OutW'(mc_req_valid_o[b] && mc_req_ready_i[b]) - OutW'(rsp_pop[b]);
    end
  end
  always_ff @(posedge clk_i) begin
    if (in_valid_i && in_ready_o) begin
      ip_q   <= in_pixel_i;
      hx_q   <= hx;
      hy_q   <= hy;
      hz_q   <= hz;
      base_q <= (Lanes > 1) ? h_sum[BankW-1:0] : '0;
      ay_q   <= MemAddrW'(cfg_i.stride_y) * MemAddrW'(hy[8:0]);
      az_q   <= MemAddrW'(cfg_i.stride_z) * MemAddrW'(hz[8:0]);
      pend_q <= active;
      read_q <= '0;
    end else begin
      pend_q <= pend_q & ~i_sent;
      read_q <= read_now;
    end
  end

  logic [CntW-1:0] pf_count;
  logic            pf_in_ready, pf_empty;
  tvr_fifo #(.Depth(PixDepth), .Width(PixW)) u_pix_fifo (
    .clk_i, .rst_ni,
    .in_valid_i (pf_push), .in_ready_o (pf_in_ready), .in_data_i (pf_in),
    .out_valid_o (pf_valid), .out_ready_i (pf_pop), .out_data_o (pf_out),
    .count_o (pf_count), .full_o (pf_full), .empty_o (pf_empty)
  );

  logic [Lanes-1:0]      rsp_in_ready, rsp_full, rsp_empty;
  logic [OutW*Lanes-1:0] rsp_count;
  for (genvar b = 0; b < Lanes; b++) begin : g_bank_fifo
    tvr_fifo #(.Depth(MaxOutstanding), .Width(8)) u_rsp_fifo (
      .clk_i, .rst_ni,
      .in_valid_i (mc_rsp_valid_i[b]), .in_ready_o (rsp_in_ready[b]), .in_data_i (mc_rsp_data_i[b*8 +: 8]),
      .out_valid_o (rsp_valid[b]), .out_ready_i (rsp_pop[b]), .out_data_o (rsp_data[b*8 +: 8]),
      .count_o (rsp_count[b*OutW +: OutW]), .full_o (rsp_full[b]), .empty_o (rsp_empty[b])
    );
  end

  // ---------------------------------------------------------------- collect
  // Every class takes its next tap's value (0 for a tap outside the volume) and adds it times
  // the tap's weights: gradient o_c, sobel o_c (2 - o_u^2)(2 - o_w^2).
  tvr_pkg::bp_pixel_t hp;
  logic [Taps-1:0]    h_read, coll_q, c_left, c_took;
  logic [BankW-1:0]   h_base;
  logic               h_hit, h_done, out_load;
  logic [TapW-1:0]    c_tap [Lanes];
  logic [Lanes-1:0]   c_have, c_ok;
  logic [BankW-1:0]   c_bank [Lanes];
  logic [7:0]         c_val [Lanes];
  logic signed [12:0] acc_q [3];
  logic signed [12:0] acc_add [3];
  logic signed [1:0]  co [3];            // the tap's offset along a, b, k
  logic signed [12:0] term;
  logic [1:0]         flat;              // how many of the two other offsets are 0
  assign hp     = pf_out[PixW-1 -: tvr_pkg::BpPixelW];
  assign h_read = pf_out[BankW +: Taps];
  assign h_base = pf_out[BankW-1:0];
  assign h_hit  = (hp.depth != 16'hFFFF);
  assign c_left = (pf_valid && h_hit) ? (active & ~coll_q) : '0;
  assign h_done = pf_valid && (c_left == '0);
  always_comb begin
    c_took = '0;
    co[0] = '0;
    co[1] = '0;
    co[2] = '0;
    term = '0;
    flat = '0;
    for (int d = 0; d < 3; d++) acc_add[d] = acc_q[d];
    for (int r = 0; r < Lanes; r++) begin
      c_tap[r]  = '0;
      c_have[r] = 1'b0;
      for (int t = Taps - 1; t >= 0; t--)
        if (c_left[t] && cls_mask[r][t]) begin
          c_tap[r]  = TapW'(t);
          c_have[r] = 1'b1;
        end
      c_bank[r] = BankW'(h_base + BankW'(r));
      c_ok[r]   = c_have[r] && (!h_read[c_tap[r]] || rsp_valid[c_bank[r]]);
      c_val[r]  = h_read[c_tap[r]] ? rsp_data[32'(c_bank[r])*8 +: 8] : 8'd0;
      if (c_ok[r]) c_took[c_tap[r]] = 1'b1;
      co[0] = off_a[c_tap[r]];
      co[1] = off_b[c_tap[r]];
      co[2] = off_k[c_tap[r]];
      for (int d = 0; d < 3; d++) begin
        flat = 2'((co[(d + 1) % 3] == 2'sd0)) + 2'((co[(d + 2) % 3] == 2'sd0));
        term = $signed({5'd0, c_val[r]});
        if (cfg_i.sobel) term = term <<< flat;
        if (c_ok[r] && co[d] == 2'sd1)  acc_add[d] = acc_add[d] + term;
        if (c_ok[r] && co[d] == -2'sd1) acc_add[d] = acc_add[d] - term;
      end
    end
  end
  // Bank b answers the head pixel's class (b - its centre bank) mod P.
  logic [BankW-1:0] hb_cls [Lanes];
  always_comb begin
    for (int b = 0; b < Lanes; b++) begin
      hb_cls[b]  = (Lanes > 1) ? BankW'(BankW'(b) - h_base) : '0;
      rsp_pop[b] = c_ok[hb_cls[b]] && h_read[c_tap[hb_cls[b]]] && rsp_valid[b];
    end
  end
  assign out_load = h_done && (!out_valid_o || out_ready_i);
  assign pf_pop   = out_load;

  // N = -g * sc' per axis.
  logic signed [21:0] gn [3];
  assign gn[0] = -(acc_q[0] * $signed({1'b0, cfg_i.gsc_a}));
  assign gn[1] = -(acc_q[1] * $signed({1'b0, cfg_i.gsc_b}));
  assign gn[2] = -(acc_q[2] * $signed({1'b0, cfg_i.gsc_k}));

  logic out_valid_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      coll_q      <= '0;
      out_valid_q <= 1'b0;
    end else begin
      if (out_load) coll_q <= '0;
      else          coll_q <= coll_q | c_took;
      if (out_load) out_valid_q <= 1'b1;
      else if (out_ready_i) out_valid_q <= 1'b0;
    end
  end
  always_ff @(posedge clk_i) begin
    if (out_load) for (int d = 0; d < 3; d++) acc_q[d] <= '0;
    else          for (int d = 0; d < 3; d++) acc_q[d] <= acc_add[d];
    if (out_load) begin
      out_pixel_o <= hp;
      out_hit_o   <= h_hit;
      out_zero_o  <= !h_hit || (gn[0] == 0 && gn[1] == 0 && gn[2] == 0);
      out_vec_o   <= h_hit ? {32'(gn[2]), 32'(gn[1]), 32'(gn[0])} : '0;
    end
  end
  assign out_valid_o = out_valid_q;

  logic unused;
  // The outstanding counts keep a response FIFO from filling: a response that finds it full
  // is a fault.
  assign fault_rsp_o = |(mc_rsp_valid_i & rsp_full);
  `TVR_ASSERT(RspFifoRoom, !fault_rsp_o)

  assign unused = ^{cfg_i, rsp_in_ready, rsp_empty, rsp_count, pf_count, pf_in_ready, pf_empty,
                    h_sum, tx[9:8], ty[9:8], tz[9:8], hy[9], hz[9]};
endmodule
