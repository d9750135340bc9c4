// tvr_shade_gradient: the central-difference gradient of each hit pixel's voxel
//   (ref/README.md section 8, "Gradient normal"). Part of tvr::Shade::normals (ref/src/model/shade.cpp).
//   in : base-plane pixels, raster order, valid/ready
//   out: the pixel, N = (-g_a * sc'_a, -g_b * sc'_b, -g_k * sc'_k) (0 without a hit), whether
//        N = 0 and whether the pixel has a hit; valid/ready, in order
//   Issue: a hit pixel's 6 taps (a-1, a+1, b-1, b+1, k-1, k+1) go to the memory banks one per
//   cycle (a tap outside the volume reads 0 without a request); then the pixel waits in a
//   FIFO (PixDepth) with its taps' banks. Collect: the head pixel's 6 values, one per cycle, from
//   per-bank response FIFOs in request order; then N. About 7 cycles per hit pixel, 1 per
//   pixel without a hit; memory latency is hidden while PixDepth pixels cover it. A bank takes
//   a request only while fewer than MaxOutstanding of its responses are unconsumed, so the
//   response FIFOs never overflow.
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
  output logic [3*20-1:0]           out_vec_o,    // {k, b, a}, signed 20 bits each
  output logic                      out_zero_o,
  output logic                      out_hit_o,
  output logic [Lanes-1:0]          mc_req_valid_o,
  input  logic [Lanes-1:0]          mc_req_ready_i,
  output logic [Lanes*MemAddrW-1:0] mc_req_addr_o,
  input  logic [Lanes-1:0]          mc_rsp_valid_i,
  input  logic [Lanes*8-1:0]        mc_rsp_data_i,
  output logic                      fault_rsp_o   // a response found its bank's FIFO full
);
  localparam int unsigned LgP   = $clog2(Lanes);
  localparam int unsigned BankW = (Lanes > 1) ? LgP : 1;
  localparam int unsigned OutW  = $clog2(MaxOutstanding + 1);
  localparam int unsigned PixW  = tvr_pkg::BpPixelW + 6 + 6 * BankW;  // {pixel, read, banks}
  localparam int unsigned CntW  = $clog2(PixDepth + 1);

  // ---------------------------------------------------------------- issue
  logic               busy_q;            // a hit pixel's taps are going out
  logic [2:0]         t_q;               // tap: axis t/2 (a, b, k), t[0] = +1
  tvr_pkg::bp_pixel_t ip_q;
  logic signed [9:0]  hx_q, hy_q, hz_q;  // the hit voxel (x, y, z)
  logic [41:0]        ay_q, az_q;        // SY * y, SZ * z
  logic [5:0]         read_q;
  logic [BankW-1:0]   bank_q [6];
  logic               pf_push, pf_full, pf_valid, pf_pop;
  logic [PixW-1:0]    pf_in, pf_out;
  logic               in_hit;
  logic signed [9:0]  hx, hy, hz;

  assign in_hit     = (in_pixel_i.depth != 16'hFFFF);
  assign in_ready_o = !busy_q && !pf_full;
  always_comb begin
    unique case (cfg_i.k_axis)
      2'd0:    begin hx = {1'b0, in_pixel_i.hit_k}; hy = {1'b0, in_pixel_i.hit_a}; hz = {1'b0, in_pixel_i.hit_b}; end
      2'd1:    begin hx = {1'b0, in_pixel_i.hit_b}; hy = {1'b0, in_pixel_i.hit_k}; hz = {1'b0, in_pixel_i.hit_a}; end
      default: begin hx = {1'b0, in_pixel_i.hit_a}; hy = {1'b0, in_pixel_i.hit_b}; hz = {1'b0, in_pixel_i.hit_k}; end
    endcase
  end

  // The tap of this cycle: its volume axis (a = (k+1)%3, b = (k+2)%3, k), coordinates, bank
  // (x+y+z) mod P and word address (x >> log2 P) + SY*y + SZ*z.
  logic [1:0]        g_axis;
  logic signed [9:0] tx, ty, tz;
  logic              g_in, g_fire, g_last;
  logic [9:0]        xyz_sum;
  logic [BankW-1:0]  g_bank;
  logic [41:0]       g_addr, ay_t, az_t;
  always_comb begin
    unique case (t_q[2:1])
      2'd0:    g_axis = (cfg_i.k_axis == 2'd2) ? 2'd0 : cfg_i.k_axis + 2'd1;
      2'd1:    g_axis = (cfg_i.k_axis == 2'd0) ? 2'd2 : cfg_i.k_axis - 2'd1;
      default: g_axis = cfg_i.k_axis;
    endcase
    tx   = hx_q;
    ty   = hy_q;
    tz   = hz_q;
    ay_t = ay_q;
    az_t = az_q;
    unique case (g_axis)
      2'd0:    tx = t_q[0] ? hx_q + 10'sd1 : hx_q - 10'sd1;
      2'd1: begin
        ty   = t_q[0] ? hy_q + 10'sd1 : hy_q - 10'sd1;
        ay_t = t_q[0] ? ay_q + 42'(cfg_i.stride_y) : ay_q - 42'(cfg_i.stride_y);
      end
      default: begin
        tz   = t_q[0] ? hz_q + 10'sd1 : hz_q - 10'sd1;
        az_t = t_q[0] ? az_q + 42'(cfg_i.stride_z) : az_q - 42'(cfg_i.stride_z);
      end
    endcase
  end
  assign g_in = (tx >= 0) && (tx <= $signed({2'd0, cfg_i.nx_m1})) && (ty >= 0) &&
                (ty <= $signed({2'd0, cfg_i.ny_m1})) && (tz >= 0) && (tz <= $signed({2'd0, cfg_i.nz_m1}));
  assign xyz_sum = {2'd0, tx[7:0]} + {2'd0, ty[7:0]} + {2'd0, tz[7:0]};
  assign g_bank  = (Lanes > 1) ? xyz_sum[BankW-1:0] : '0;
  assign g_addr  = (42'(tx[7:0]) >> LgP) + ay_t + az_t;

  logic [OutW-1:0]    outst_q [Lanes];
  logic [Lanes-1:0]   room, rsp_pop, rsp_valid;
  logic [Lanes*8-1:0] rsp_data;
  always_comb begin
    for (int b = 0; b < Lanes; b++) room[b] = (32'(outst_q[b]) < MaxOutstanding);
  end
  assign g_fire = busy_q && (!g_in || (mc_req_ready_i[g_bank] && room[g_bank]));
  assign g_last = (t_q == 3'd5);
  always_comb begin
    for (int b = 0; b < Lanes; b++) begin
      mc_req_valid_o[b] = busy_q && g_in && room[b] && (g_bank == BankW'(b));
      mc_req_addr_o[b*MemAddrW +: MemAddrW] = g_addr[MemAddrW-1:0];
    end
  end

  // A pixel without a hit goes to the FIFO at once; a hit pixel after its last tap.
  always_comb begin
    pf_push = g_fire && g_last;
    pf_in[PixW-1 -: tvr_pkg::BpPixelW] = ip_q;
    pf_in[6*BankW +: 6] = read_q;
    for (int t = 0; t < 6; t++) pf_in[t*BankW +: BankW] = bank_q[t];
    pf_in[5*BankW +: BankW] = g_bank;    // the last tap's, registered only now
    pf_in[6*BankW + 5]      = g_in;
    if (in_valid_i && in_ready_o && !in_hit) begin
      pf_push = 1'b1;
      pf_in[PixW-1 -: tvr_pkg::BpPixelW] = in_pixel_i;
      pf_in[6*BankW +: 6] = 6'd0;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q <= 1'b0;
      t_q    <= '0;
      for (int b = 0; b < Lanes; b++) outst_q[b] <= '0;
    end else begin
      if (in_valid_i && in_ready_o && in_hit) begin
        busy_q <= 1'b1;
        t_q    <= '0;
      end else if (g_fire) begin
        t_q <= t_q + 3'd1;
        if (g_last) busy_q <= 1'b0;
      end
      for (int b = 0; b < Lanes; b++)
        outst_q[b] <= outst_q[b] + OutW'(mc_req_valid_o[b] && mc_req_ready_i[b]) - OutW'(rsp_pop[b]);
    end
  end
  always_ff @(posedge clk_i) begin
    if (in_valid_i && in_ready_o) begin
      ip_q <= in_pixel_i;
      hx_q <= hx;
      hy_q <= hy;
      hz_q <= hz;
      ay_q <= 42'(cfg_i.stride_y) * 42'(hy[8:0]);
      az_q <= 42'(cfg_i.stride_z) * 42'(hz[8:0]);
    end
    if (g_fire) begin
      read_q[t_q]  <= g_in;
      bank_q[t_q]  <= g_bank;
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
  tvr_pkg::bp_pixel_t hp;
  logic [5:0]         h_read;
  logic [BankW-1:0]   c_bank;
  logic [2:0]         ct_q;              // tap being collected; 6: all in
  logic [2:0]         ctc;               // ct_q as an index (0 when all in)
  logic [7:0]         val_q [6];
  logic               h_hit, collecting, c_have, out_load;
  assign hp     = pf_out[PixW-1 -: tvr_pkg::BpPixelW];
  assign h_read = pf_out[6*BankW +: 6];
  assign ctc    = (ct_q == 3'd6) ? 3'd0 : ct_q;
  assign c_bank = pf_out[32'(ctc)*BankW +: BankW];
  assign h_hit  = (hp.depth != 16'hFFFF);
  assign collecting = pf_valid && h_hit && (ct_q != 3'd6);
  assign c_have = !h_read[ctc] || rsp_valid[c_bank];
  always_comb begin
    for (int b = 0; b < Lanes; b++)
      rsp_pop[b] = collecting && h_read[ctc] && (c_bank == BankW'(b)) && rsp_valid[b];
  end
  assign out_load = pf_valid && (!h_hit || ct_q == 3'd6) && (!out_valid_o || out_ready_i);
  assign pf_pop   = out_load;

  // N = -(v(+1) - v(-1)) * sc' per axis.
  logic signed [9:0]  gd [3];
  logic signed [19:0] gn [3];
  assign gd[0] = $signed({2'd0, val_q[1]}) - $signed({2'd0, val_q[0]});
  assign gd[1] = $signed({2'd0, val_q[3]}) - $signed({2'd0, val_q[2]});
  assign gd[2] = $signed({2'd0, val_q[5]}) - $signed({2'd0, val_q[4]});
  assign gn[0] = -(gd[0] * $signed({1'b0, cfg_i.gsc_a}));
  assign gn[1] = -(gd[1] * $signed({1'b0, cfg_i.gsc_b}));
  assign gn[2] = -(gd[2] * $signed({1'b0, cfg_i.gsc_k}));

  logic out_valid_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      ct_q        <= '0;
      out_valid_q <= 1'b0;
    end else begin
      if (collecting && c_have) ct_q <= ct_q + 3'd1;
      else if (out_load) ct_q <= '0;
      if (out_load) out_valid_q <= 1'b1;
      else if (out_ready_i) out_valid_q <= 1'b0;
    end
  end
  always_ff @(posedge clk_i) begin
    if (collecting && c_have) val_q[ctc] <= h_read[ctc] ? rsp_data[32'(c_bank)*8 +: 8] : 8'd0;
    if (out_load) begin
      out_pixel_o <= hp;
      out_hit_o   <= h_hit;
      out_zero_o  <= !h_hit || (gn[0] == 0 && gn[1] == 0 && gn[2] == 0);
      out_vec_o   <= h_hit ? {gn[2], gn[1], gn[0]} : '0;
    end
  end
  assign out_valid_o = out_valid_q;

  logic unused;
  // The outstanding counts keep a response FIFO from filling: a response that finds it full
  // is a fault.
  assign fault_rsp_o = |(mc_rsp_valid_i & rsp_full);
  `TVR_ASSERT(RspFifoRoom, !fault_rsp_o)

  assign unused = ^{cfg_i, rsp_in_ready, rsp_empty, rsp_count, pf_count, pf_in_ready, pf_empty,
                    g_addr, xyz_sum, tx[9:8], ty[9:8], tz[9:8], hy[9], hz[9]};
endmodule
