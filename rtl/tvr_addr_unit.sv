// tvr_addr_unit: turns SAMPLE beats into P bank requests and gathers the voxels back into lane
//   order (ref/README.md section 6). Lane l of a beat is voxel (a + l, b, k), permuted to
//   (x, y, z) by cfg k_axis (xyz_i = 1: the beat holds x, y, z already, for tvr_brick_scan);
//   bank = (x + y + z) mod P, word = (x >> log2 P) + SY*y + SZ*z. The P lanes of a beat fall in
//   P distinct banks: lane l uses bank (bank0 + l) mod P.
//   Requests: each bank request is issued as soon as that bank is ready and has a credit (at
//   most MaxOutstanding requests per bank between issue and consumption of the response); a
//   beat is taken when all its requests are out. Every beat (also LEAP and END) waits in order
//   in a meta FIFO; responses wait in one FIFO per bank (Depth MaxOutstanding, never full);
//   both are tvr_fifo_ram (block RAM, registered heads), so MaxOutstanding can cover a long
//   memory latency (MaxOutstanding >= latency + 3 keeps one beat per cycle).
//   out: the head beat with voxels (0 for lanes not in the mask) once all its voxels are in.
//   Throughput one beat per cycle; latency 1 cycle + memory latency. Mirrors tvr::AddrUnit.
module tvr_addr_unit #(
  parameter int unsigned Lanes          = 4,
  parameter int unsigned MemAddrW       = 24,
  parameter int unsigned MaxOutstanding = 16
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  tvr_pkg::cfg_t             cfg_i,
  input  logic                      xyz_i,
  // beats in
  input  logic                      in_valid_i,
  output logic                      in_ready_o,
  input  tvr_pkg::ray_beat_t        in_beat_i,
  input  logic [Lanes-1:0]          in_mask_i,
  input  logic [Lanes-1:0]          in_alive_i,
  // memory banks
  output logic [Lanes-1:0]          mc_req_valid_o,
  input  logic [Lanes-1:0]          mc_req_ready_i,
  output logic [Lanes*MemAddrW-1:0] mc_req_addr_o,
  input  logic [Lanes-1:0]          mc_rsp_valid_i,
  input  logic [Lanes*8-1:0]        mc_rsp_data_i,
  // beats out, with voxels in lane order
  output logic                      out_valid_o,
  input  logic                      out_ready_i,
  output tvr_pkg::ray_beat_t        out_beat_o,
  output logic [Lanes-1:0]          out_mask_o,
  output logic [Lanes-1:0]          out_alive_o,
  output logic [Lanes*8-1:0]        out_voxels_o,
  // events
  output logic [$clog2(Lanes+1)-1:0] evt_samples_o,   // voxel requests this cycle, 0..P
  output logic                      evt_stall_req_o,
  output logic                      evt_stall_rsp_o,
  output logic                      fault_rsp_o   // a response found its bank's FIFO full
);
  localparam int unsigned BankW     = (Lanes > 1) ? $clog2(Lanes) : 1;
  localparam int unsigned LanesLog2 = $clog2(Lanes);
  localparam int unsigned CreditW   = $clog2(MaxOutstanding + 1);
  localparam int unsigned MetaDepth = MaxOutstanding + 2;
  localparam int unsigned BeatW     = tvr_pkg::RayBeatW;
  localparam int unsigned MetaW     = BeatW + 2 * Lanes + BankW;
  localparam logic [CreditW-1:0] MaxCredit = CreditW'(MaxOutstanding);

  // Lane index l -> bank (base + l) mod P, and bank p -> lane (p - base) mod P.
  function automatic logic [BankW-1:0] mod_lanes(input logic [BankW-1:0] v);
    if (Lanes == 1) mod_lanes = '0;
    else mod_lanes = v;   // P is a power of two: the low bits
  endfunction

  // ---------------------------------------------------------------- addresses
  logic [8:0]          x_l [Lanes];
  logic [MemAddrW-1:0] y_c, z_c;     // lane 0's y, z (may be negative: modulo 2^MemAddrW)
  logic [MemAddrW-1:0] word_l [Lanes];
  logic [BankW-1:0]    bank0;
  logic                is_sample;
  assign is_sample = (in_beat_i.kind == tvr_pkg::BeatSample);

  always_comb begin
    logic [8:0] a_l, b_c, k_c, x_word;
    logic [MemAddrW-1:0] yz_word, lane_stride;
    b_c = in_beat_i.b;
    k_c = in_beat_i.k;
    // x, y, z of lane 0; lanes differ along a only
    for (int unsigned l = 0; l < Lanes; l++) begin
      a_l = 9'(in_beat_i.a + $signed(11'(l)));
      if (xyz_i) x_l[l] = a_l;
      else begin
        unique case (cfg_i.k_axis)
          2'd0:    x_l[l] = k_c;
          2'd1:    x_l[l] = b_c;
          default: x_l[l] = a_l;
        endcase
      end
    end
    if (xyz_i) begin
      y_c = MemAddrW'(b_c); z_c = MemAddrW'(k_c);
    end else begin
      unique case (cfg_i.k_axis)
        2'd0:    begin y_c = MemAddrW'(in_beat_i.a); z_c = MemAddrW'(b_c); end
        2'd1:    begin y_c = MemAddrW'(k_c);         z_c = MemAddrW'(in_beat_i.a); end
        default: begin y_c = MemAddrW'(b_c);         z_c = MemAddrW'(k_c); end
      endcase
    end
    // the coordinate that carries a moves with the lane: y (k_axis 0) or z (k_axis 1)
    bank0 = mod_lanes(BankW'(x_l[0]) + BankW'(y_c) + BankW'(z_c));
    yz_word = MemAddrW'(cfg_i.stride_y) * y_c + MemAddrW'(cfg_i.stride_z) * z_c;
    // a runs along x (scan, k_axis 2), y (k_axis 0) or z (k_axis 1)
    if (xyz_i || cfg_i.k_axis == 2'd2) lane_stride = '0;
    else if (cfg_i.k_axis == 2'd0)     lane_stride = MemAddrW'(cfg_i.stride_y);
    else                               lane_stride = MemAddrW'(cfg_i.stride_z);
    for (int unsigned l = 0; l < Lanes; l++) begin
      x_word = x_l[l] >> LanesLog2;
      word_l[l] = MemAddrW'(x_word) + yz_word + MemAddrW'(l) * lane_stride;
    end
  end

  // ---------------------------------------------------------------- requests
  logic [CreditW-1:0] credit_q [Lanes];
  logic [Lanes-1:0]   sent_q, needed, credit_ok, fire, rsp_pop;
  logic               meta_ready, accept;

  always_comb begin
    for (int unsigned p = 0; p < Lanes; p++) begin
      logic [BankW-1:0] lane;
      lane = mod_lanes(BankW'(p) - bank0);
      needed[p]    = is_sample && in_mask_i[lane];
      credit_ok[p] = credit_q[p] < MaxCredit;
      mc_req_valid_o[p] = in_valid_i && needed[p] && !sent_q[p] && credit_ok[p] && meta_ready;
      mc_req_addr_o[p*MemAddrW +: MemAddrW] = word_l[lane];
      fire[p] = mc_req_valid_o[p] && mc_req_ready_i[p];
    end
    in_ready_o = meta_ready;
    for (int unsigned p = 0; p < Lanes; p++) begin
      if (needed[p] && !sent_q[p] && !(credit_ok[p] && mc_req_ready_i[p])) in_ready_o = 1'b0;
    end
  end
  assign accept = in_valid_i && in_ready_o;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sent_q <= '0;
      for (int unsigned p = 0; p < Lanes; p++) credit_q[p] <= '0;
    end else begin
      sent_q <= accept ? '0 : (sent_q | fire);
      for (int unsigned p = 0; p < Lanes; p++) begin
        if (fire[p] && !rsp_pop[p]) credit_q[p] <= credit_q[p] + 1'b1;
        else if (!fire[p] && rsp_pop[p]) credit_q[p] <= credit_q[p] - 1'b1;
      end
    end
  end

  // ---------------------------------------------------------------- in-order return
  logic             meta_valid, out_fire;
  logic [MetaW-1:0] meta_head;
  logic [BankW-1:0] head_bank0;
  logic [Lanes-1:0] rsp_valid;
  logic [7:0]       rsp_head [Lanes];

  tvr_fifo_ram #(.Depth(MetaDepth), .Width(MetaW)) u_meta (
    .clk_i, .rst_ni, .clear_i (1'b0),
    .in_valid_i  (accept),
    .in_ready_o  (meta_ready),
    .in_data_i   ({in_beat_i, in_mask_i, in_alive_i, bank0}),
    .out_valid_o (meta_valid),
    .out_ready_i (out_fire),
    .out_data_o  (meta_head),
    .count_o     (meta_count),
    .full_o      (meta_full),
    .empty_o     (meta_empty)
  );
  assign {out_beat_o, out_mask_o, out_alive_o, head_bank0} = meta_head;

  logic [$clog2(MetaDepth+1)-1:0] meta_count;
  logic meta_full, meta_empty;
  logic [Lanes-1:0] rsp_ready, rsp_full, rsp_empty;
  logic [Lanes*$clog2(MaxOutstanding+1)-1:0] rsp_count;  // FIFO status: the credits bound it
  for (genvar p = 0; p < Lanes; p++) begin : g_bank
    tvr_fifo_ram #(.Depth(MaxOutstanding), .Width(8)) u_rsp (
      .clk_i, .rst_ni, .clear_i (1'b0),
      .in_valid_i  (mc_rsp_valid_i[p]),
      .in_ready_o  (rsp_ready[p]),
      .in_data_i   (mc_rsp_data_i[p*8 +: 8]),
      .out_valid_o (rsp_valid[p]),
      .out_ready_i (rsp_pop[p]),
      .out_data_o  (rsp_head[p]),
      .count_o     (rsp_count[p*$clog2(MaxOutstanding+1) +: $clog2(MaxOutstanding+1)]),
      .full_o      (rsp_full[p]),
      .empty_o     (rsp_empty[p])
    );
  end

  logic head_sample, have_all;
  assign head_sample = (out_beat_o.kind == tvr_pkg::BeatSample);
  always_comb begin
    have_all = 1'b1;
    for (int unsigned l = 0; l < Lanes; l++) begin
      logic [BankW-1:0] bank;
      bank = mod_lanes(head_bank0 + BankW'(l));
      out_voxels_o[l*8 +: 8] = out_mask_o[l] ? rsp_head[bank] : 8'd0;
      if (out_mask_o[l] && !rsp_valid[bank]) have_all = 1'b0;
    end
    for (int unsigned p = 0; p < Lanes; p++) begin
      logic [BankW-1:0] lane;
      lane = mod_lanes(BankW'(p) - head_bank0);
      rsp_pop[p] = out_fire && head_sample && out_mask_o[lane];
    end
  end
  assign out_valid_o = meta_valid && (!head_sample || have_all);
  assign out_fire    = out_valid_o && out_ready_i;

  // ---------------------------------------------------------------- events
  always_comb begin
    evt_samples_o = '0;
    for (int unsigned p = 0; p < Lanes; p++) evt_samples_o = evt_samples_o + $bits(evt_samples_o)'(fire[p]);
  end
  assign evt_stall_req_o = in_valid_i && !in_ready_o;
  assign evt_stall_rsp_o = meta_valid && head_sample && !have_all;

  // The credits keep a response FIFO from filling: a response that finds it full is a fault.
  assign fault_rsp_o = |(mc_rsp_valid_i & rsp_full);
  `TVR_ASSERT(RspFifoRoom, !fault_rsp_o)

  logic unused;
  assign unused = ^{cfg_i, meta_count, meta_full, meta_empty, rsp_ready, rsp_empty,
                    rsp_count};
endmodule
