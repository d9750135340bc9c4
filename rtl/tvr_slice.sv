// tvr_slice: an oblique slice of the volume, nearest or trilinear (ref/README.md section 10).
//   Twin of tvr::slice_image (ref/include/tvr/slice.h, ref/src/model/slice.cpp).
//   Walks the viewport (tvr_raster_walk) with p = O + x*S + y*T per axis in 48-bit accumulators
//   (exact for any int32 Q15.16 values), issues one tap per cycle (nearest: 1 tap of weight 2^24, trilinear:
//   8 taps) to the P-bank memory client (bank (x+y+z) mod P, address of section 6); taps
//   outside the volume read 0 without a request. A tag FIFO keeps the taps in issue order; per
//   bank response FIFOs (MaxOutstanding deep, the in-flight bound) take the in-order answers.
//   Throughput: 1 pixel per cycle (nearest), 1 per 8 cycles (trilinear) when memory keeps up.
//   Multipliers: SY*y, SZ*z (address), wx*wy, wxy*wz (weights), w*v (accumulate).
module tvr_slice #(
  parameter int unsigned Lanes = 4,
  parameter int unsigned MemAddrW = 24,
  parameter int unsigned MaxOutstanding = 16
) (
  input  logic                        clk_i,
  input  logic                        rst_ni,
  input  tvr_pkg::cfg_t               cfg_i,
  input  logic                        start_i,
  output logic [Lanes-1:0]            mc_req_valid_o,
  input  logic [Lanes-1:0]            mc_req_ready_i,
  output logic [Lanes*MemAddrW-1:0]   mc_req_addr_o,
  input  logic [Lanes-1:0]            mc_rsp_valid_i,
  input  logic [Lanes*8-1:0]          mc_rsp_data_i,
  output logic                        px_valid_o,
  input  logic                        px_ready_i,
  output logic [47:0]                 px_data_o,   // {depth, a, b, g, r}
  output logic                        px_sof_o,
  output logic                        px_eol_o,
  output logic                        done_o,
  output logic                        fault_rsp_o   // a response found its bank's FIFO full
);
  localparam int unsigned LgP   = $clog2(Lanes);
  localparam int unsigned BankW = (Lanes > 1) ? LgP : 1;
  localparam int unsigned OutW  = $clog2(MaxOutstanding + 1);
  localparam int unsigned TagDepth = MaxOutstanding * Lanes;
  localparam int unsigned TagW  = 6 + BankW + 25;  // {end, eol, sof, first, last, read, bank, weight}

  typedef enum logic {StIdle, StRun} state_e;
  state_e state_q;

  // ---------------------------------------------------------------- walk
  logic signed [47:0] px_q, py_q, pz_q;   // the pixel's p
  logic [3*48-1:0]    coord;
  logic [9:0]         walk_x, walk_y;
  logic [2:0]         tap_q;
  logic               first, last_x, last_px, last_tap, tap_fire;

  tvr_raster_walk #(.Axes(3), .AccW(48)) u_walk (
    .clk_i, .rst_ni, .out_w_i (cfg_i.out_w), .out_h_i (cfg_i.out_h),
    .origin_i ({cfg_i.slice_oz, cfg_i.slice_oy, cfg_i.slice_ox}),
    .dx_i ({cfg_i.slice_sz, cfg_i.slice_sy, cfg_i.slice_sx}),
    .dy_i ({cfg_i.slice_tz, cfg_i.slice_ty, cfg_i.slice_tx}),
    .load_i (state_q == StIdle && start_i), .step_i (tap_fire && last_tap),
    .coord_o (coord), .x_o (walk_x), .y_o (walk_y), .first_o (first), .last_x_o (last_x), .last_o (last_px)
  );
  assign px_q = coord[0 +: 48];
  assign py_q = coord[48 +: 48];
  assign pz_q = coord[96 +: 48];
  assign last_tap = !cfg_i.trilinear || (tap_q == 3'd7);

  // Tap coordinates: nearest rounds, trilinear floors and adds the tap's corner bit.
  logic signed [47:0] rx, ry, rz;
  logic signed [31:0] qx, qy, qz;
  logic [7:0] fx, fy, fz;
  logic       tap_in;
  assign rx = px_q + 48'sd32768;
  assign ry = py_q + 48'sd32768;
  assign rz = pz_q + 48'sd32768;
  assign fx = px_q[15:8];
  assign fy = py_q[15:8];
  assign fz = pz_q[15:8];
  always_comb begin
    if (cfg_i.trilinear) begin
      qx = px_q[47:16] + {31'd0, tap_q[0]};
      qy = py_q[47:16] + {31'd0, tap_q[1]};
      qz = pz_q[47:16] + {31'd0, tap_q[2]};
    end else begin
      qx = rx[47:16];
      qy = ry[47:16];
      qz = rz[47:16];
    end
  end
  assign tap_in = (qx >= 0) && (qx <= $signed({24'd0, cfg_i.nx_m1})) &&
                  (qy >= 0) && (qy <= $signed({24'd0, cfg_i.ny_m1})) &&
                  (qz >= 0) && (qz <= $signed({24'd0, cfg_i.nz_m1}));

  // Weight: product of (256-f) or f per axis; nearest: 2^24.
  logic [8:0]  wx, wy, wz;
  logic [17:0] wxy;
  logic [26:0] wxyz;
  logic [24:0] weight;
  assign wx = tap_q[0] ? {1'b0, fx} : 9'd256 - {1'b0, fx};
  assign wy = tap_q[1] ? {1'b0, fy} : 9'd256 - {1'b0, fy};
  assign wz = tap_q[2] ? {1'b0, fz} : 9'd256 - {1'b0, fz};
  assign wxy  = wx * wy;
  assign wxyz = wxy * wz;
  assign weight = cfg_i.trilinear ? wxyz[24:0] : 25'h100_0000;

  // Bank and word address (ref/README.md section 6).
  logic [7:0]          vx, vy, vz;
  logic [9:0]          xyz_sum;
  logic [BankW-1:0]    bank;
  logic [41:0]         addr_full;
  assign vx = qx[7:0];
  assign vy = qy[7:0];
  assign vz = qz[7:0];
  assign xyz_sum = {2'd0, vx} + {2'd0, vy} + {2'd0, vz};
  assign bank = (Lanes > 1) ? xyz_sum[BankW-1:0] : '0;
  logic [7:0] vx_word;
  assign vx_word = vx >> LgP;
  assign addr_full = 42'(vx_word) + 42'(cfg_i.stride_y) * 42'(vy) + 42'(cfg_i.stride_z) * 42'(vz);

  // ---------------------------------------------------------------- issue
  logic [OutW-1:0]  outst_q [Lanes];
  logic [Lanes-1:0] bank_room, rsp_pop;
  logic             tag_ready, req_ok;
  logic [TagW-1:0]  tag_in;

  always_comb begin
    for (int b = 0; b < Lanes; b++) bank_room[b] = (32'(outst_q[b]) < MaxOutstanding);
  end
  assign req_ok   = !tap_in || (mc_req_ready_i[bank] && bank_room[bank]);
  assign tap_fire = (state_q == StRun) && tag_ready && req_ok;
  always_comb begin
    for (int b = 0; b < Lanes; b++) begin
      mc_req_valid_o[b] = (state_q == StRun) && tag_ready && tap_in && bank_room[b] &&
                          (bank == BankW'(b));
      mc_req_addr_o[b*MemAddrW +: MemAddrW] = addr_full[MemAddrW-1:0];
    end
  end
  assign tag_in = {last_px, last_x, first,
                   !cfg_i.trilinear || (tap_q == 3'd0), last_tap, tap_in, bank, weight};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      for (int b = 0; b < Lanes; b++) outst_q[b] <= '0;
    end else begin
      for (int b = 0; b < Lanes; b++)
        outst_q[b] <= outst_q[b] + OutW'(mc_req_valid_o[b] && mc_req_ready_i[b]) - OutW'(rsp_pop[b]);
    end
  end

  // ---------------------------------------------------------------- tags and responses
  logic            tag_valid, tag_pop;
  logic [TagW-1:0] tag;
  logic [$clog2(TagDepth+1)-1:0] tag_count;
  logic            tag_full, tag_empty;

  tvr_fifo #(.Depth(TagDepth), .Width(TagW)) u_tag_fifo (
    .clk_i, .rst_ni,
    .in_valid_i (tap_fire), .in_ready_o (tag_ready), .in_data_i (tag_in),
    .out_valid_o (tag_valid), .out_ready_i (tag_pop), .out_data_o (tag),
    .count_o (tag_count), .full_o (tag_full), .empty_o (tag_empty)
  );

  logic [Lanes-1:0]   rsp_valid, rsp_in_ready, rsp_full, rsp_empty;
  logic [Lanes*8-1:0] rsp_data;
  logic [$clog2(MaxOutstanding+1)-1:0] rsp_count [Lanes];
  for (genvar b = 0; b < Lanes; b++) begin : g_bank
    tvr_fifo #(.Depth(MaxOutstanding), .Width(8)) u_rsp_fifo (
      .clk_i, .rst_ni,
      .in_valid_i (mc_rsp_valid_i[b]), .in_ready_o (rsp_in_ready[b]), .in_data_i (mc_rsp_data_i[b*8 +: 8]),
      .out_valid_o (rsp_valid[b]), .out_ready_i (rsp_pop[b]), .out_data_o (rsp_data[b*8 +: 8]),
      .count_o (rsp_count[b]), .full_o (rsp_full[b]), .empty_o (rsp_empty[b])
    );
  end

  // ---------------------------------------------------------------- collect
  logic             t_end, t_eol, t_sof, t_first, t_last, t_read;
  logic [BankW-1:0] t_bank;
  logic [24:0]      t_weight;
  logic [7:0]       t_value;
  logic             t_have, out_ready;
  logic [31:0]      acc_q, acc_d, acc_round;
  logic [50:0]      out_word;

  assign {t_end, t_eol, t_sof, t_first, t_last, t_read, t_bank, t_weight} = tag;
  assign t_have  = !t_read || rsp_valid[t_bank];
  assign t_value = t_read ? rsp_data[32'(t_bank)*8 +: 8] : 8'd0;
  assign tag_pop = tag_valid && t_have && (!t_last || out_ready);
  always_comb begin
    for (int b = 0; b < Lanes; b++) rsp_pop[b] = tag_pop && t_read && (t_bank == BankW'(b));
  end

  assign acc_d     = (t_first ? 32'd0 : acc_q) + t_weight * t_value;
  assign acc_round = acc_d + 32'h80_0000;
  assign out_word  = {t_end, t_eol, t_sof, 16'hFFFF, 8'd255, {3{acc_round[31:24]}}};

  always_ff @(posedge clk_i) begin
    if (tag_pop) acc_q <= acc_d;
  end

  logic        ofifo_valid;
  logic [50:0] ofifo_data;
  logic [1:0]  ofifo_count;
  logic        ofifo_full, ofifo_empty;
  tvr_fifo #(.Depth(2), .Width(51)) u_out_fifo (
    .clk_i, .rst_ni,
    .in_valid_i (tag_pop && t_last), .in_ready_o (out_ready), .in_data_i (out_word),
    .out_valid_o (ofifo_valid), .out_ready_i (px_ready_i), .out_data_o (ofifo_data),
    .count_o (ofifo_count), .full_o (ofifo_full), .empty_o (ofifo_empty)
  );
  assign px_valid_o = ofifo_valid;
  assign px_data_o  = ofifo_data[47:0];
  assign px_sof_o   = ofifo_data[48];
  assign px_eol_o   = ofifo_data[49];

  // ---------------------------------------------------------------- control
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StIdle;
      tap_q   <= '0;
      done_o  <= 1'b0;
    end else begin
      done_o <= ofifo_valid && px_ready_i && ofifo_data[50];
      unique case (state_q)
        StIdle: begin
          if (start_i) begin
            state_q <= StRun;
            tap_q   <= '0;
          end
        end
        StRun: begin
          if (tap_fire) begin
            tap_q <= last_tap ? 3'd0 : tap_q + 3'd1;
            if (last_tap && last_px) state_q <= StIdle;
          end
        end
        default: state_q <= StIdle;
      endcase
    end
  end

  // The outstanding counts keep a response FIFO from filling: a response that finds it full
  // is a fault.
  assign fault_rsp_o = |(mc_rsp_valid_i & rsp_full);
  `TVR_ASSERT(RspFifoRoom, !fault_rsp_o)

  // Unused: the other configuration fields, cell status outputs (credits bound every FIFO).
  logic unused;
  assign unused = ^{cfg_i, walk_x, walk_y, xyz_sum, rx[15:0], ry[15:0], rz[15:0], qx[31:8], qy[31:8], qz[31:8], wxyz[26:25],
                    addr_full, tag_count, tag_full, tag_empty, rsp_in_ready, rsp_empty,
                    ofifo_count, ofifo_full, ofifo_empty, acc_round[23:0]};
  logic [OutW*Lanes-1:0] unused_cnt;
  always_comb begin
    for (int b = 0; b < Lanes; b++) unused_cnt[b*OutW +: OutW] = rsp_count[b];
  end
  logic unused_c;
  assign unused_c = ^unused_cnt;
endmodule
