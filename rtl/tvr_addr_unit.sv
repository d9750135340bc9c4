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
//   Throughput one beat per cycle; latency 3 cycles + memory latency (two address stages, no
//   path from a beat to a memory port without a register). Mirrors tvr::AddrUnit.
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
  // Two register stages between the beat and the memory ports, each a valid/ready register
  // that passes one beat per cycle: a1 holds lane 0's strided products SY*y and SZ*z (one
  // multiplier each), the lanes' x words and offsets; a2 holds each bank's word address.
  logic [8:0]          x_l [Lanes];
  logic [MemAddrW-1:0] y_c, z_c;     // lane 0's y, z (may be negative: modulo 2^MemAddrW)
  logic [MemAddrW-1:0] lane_stride;
  logic [BankW-1:0]    bank0;

  always_comb begin
    logic [8:0] a_l, b_c, k_c;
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
    // a runs along x (scan, k_axis 2), y (k_axis 0) or z (k_axis 1)
    if (xyz_i || cfg_i.k_axis == 2'd2) lane_stride = '0;
    else if (cfg_i.k_axis == 2'd0)     lane_stride = MemAddrW'(cfg_i.stride_y);
    else                               lane_stride = MemAddrW'(cfg_i.stride_z);
  end

  // a1: products, x words and lane offsets
  logic                a1_valid_q, a1_ready;
  tvr_pkg::ray_beat_t  a1_beat_q;
  logic [Lanes-1:0]    a1_mask_q, a1_alive_q;
  logic [BankW-1:0]    a1_bank0_q;
  logic [MemAddrW-1:0] a1_py_q, a1_pz_q;
  logic [MemAddrW-1:0] a1_off_q [Lanes];   // x >> log2 P + l * lane stride
  assign in_ready_o = !a1_valid_q || a1_ready;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) a1_valid_q <= 1'b0;
    else if (in_ready_o) a1_valid_q <= in_valid_i;
  end
  always_ff @(posedge clk_i) begin
    if (in_valid_i && in_ready_o) begin
      a1_beat_q  <= in_beat_i;
      a1_mask_q  <= in_mask_i;
      a1_alive_q <= in_alive_i;
      a1_bank0_q <= bank0;
      a1_py_q    <= MemAddrW'(cfg_i.stride_y) * y_c;
      a1_pz_q    <= MemAddrW'(cfg_i.stride_z) * z_c;
      for (int unsigned l = 0; l < Lanes; l++)
        a1_off_q[l] <= MemAddrW'(9'(x_l[l] >> LanesLog2)) + MemAddrW'(l) * lane_stride;
    end
  end

  // a2: each bank's word address and whether the beat needs that bank
  logic                a2_valid_q, a2_ready;
  tvr_pkg::ray_beat_t  a2_beat_q;
  logic [Lanes-1:0]    a2_mask_q, a2_alive_q, a2_needed_q;
  logic [BankW-1:0]    a2_bank0_q;
  logic [MemAddrW-1:0] a2_addr_q [Lanes];
  assign a1_ready = !a2_valid_q || a2_ready;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) a2_valid_q <= 1'b0;
    else if (a1_ready) a2_valid_q <= a1_valid_q;
  end
  always_ff @(posedge clk_i) begin
    if (a1_valid_q && a1_ready) begin
      a2_beat_q  <= a1_beat_q;
      a2_mask_q  <= a1_mask_q;
      a2_alive_q <= a1_alive_q;
      a2_bank0_q <= a1_bank0_q;
      for (int unsigned p = 0; p < Lanes; p++) begin
        logic [BankW-1:0] lane;
        lane = mod_lanes(BankW'(p) - a1_bank0_q);
        a2_addr_q[p]   <= a1_py_q + a1_pz_q + a1_off_q[lane];
        a2_needed_q[p] <= a1_beat_q.kind == tvr_pkg::BeatSample && a1_mask_q[lane];
      end
    end
  end

  // ---------------------------------------------------------------- requests
  // From a2: each bank request goes out as soon as that bank is ready and has a credit.
  logic [CreditW-1:0] credit_q [Lanes];
  logic [Lanes-1:0]   sent_q, credit_ok, fire, rsp_pop;
  logic               meta_ready, accept;

  always_comb begin
    for (int unsigned p = 0; p < Lanes; p++) begin
      credit_ok[p] = credit_q[p] < MaxCredit;
      mc_req_valid_o[p] = a2_valid_q && a2_needed_q[p] && !sent_q[p] && credit_ok[p] && meta_ready;
      mc_req_addr_o[p*MemAddrW +: MemAddrW] = a2_addr_q[p];
      fire[p] = mc_req_valid_o[p] && mc_req_ready_i[p];
    end
    a2_ready = meta_ready;
    for (int unsigned p = 0; p < Lanes; p++) begin
      if (a2_needed_q[p] && !sent_q[p] && !(credit_ok[p] && mc_req_ready_i[p])) a2_ready = 1'b0;
    end
  end
  assign accept = a2_valid_q && a2_ready;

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
    .in_data_i   ({a2_beat_q, a2_mask_q, a2_alive_q, a2_bank0_q}),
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
  assign evt_stall_req_o = a2_valid_q && !a2_ready;
  assign evt_stall_rsp_o = meta_valid && head_sample && !have_all;

  // The credits keep a response FIFO from filling: a response that finds it full is a fault.
  assign fault_rsp_o = |(mc_rsp_valid_i & rsp_full);
  `TVR_ASSERT(RspFifoRoom, !fault_rsp_o)

  logic unused;
  assign unused = ^{cfg_i, meta_count, meta_full, meta_empty, rsp_ready, rsp_empty,
                    rsp_count};
endmodule
