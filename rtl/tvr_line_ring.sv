// tvr_line_ring: the line-buffer ring of the shading stages: a (2 Half + 1)^2 window moving
//   over an image that arrives in raster order, one pixel per cycle (ref/README.md section 8:
//   the neighbours of the five-polygon normal, the smoothing kernel).
//   in : bp_w x bp_h records of Width bits, raster order (rows bottom-up when up_i), valid/ready
//   out: per image pixel (in the input's order) the records of its window, tap (dr, dc) at
//        ((dr + Half) * K + dc + Half) * Width, and which taps lie inside the image; valid/ready.
//        Rows bottom-up: the window is flipped back, so tap (dr, dc) is still image row + dr
//   A walker visits (bp_w + Half) x (bp_h + Half) positions: a position inside the image takes
//   an input record, one outside takes none (its taps are marked outside); the window of
//   position (c, r) is centred at (c - Half, r - Half), so each row costs Half cycles more and
//   the frame Half rows more. K = 2 Half + 1 rows of 2^clog2(MaxBpW) records, one tvr_ram_1r1w
//   each: the input row is written into one while the K - 1 rows above are read from the
//   others at the same column; the slots rotate at each row's end.
//   Throughput one position per cycle; an input record is in the window 2 cycles after it is
//   accepted. ready never depends on in_valid_i; it follows out_ready_i combinationally.
//   No ref twin: the reference indexes the image directly.
module tvr_line_ring #(
  parameter int unsigned Width  = 8,
  parameter int unsigned Half   = 1,    // window radius
  parameter int unsigned MaxBpW = 512
) (
  input  logic                          clk_i,
  input  logic                          rst_ni,
  input  logic                          start_i,
  input  logic [15:0]                   bp_w_i,    // 1 .. MaxBpW, stable while running
  input  logic [15:0]                   bp_h_i,
  input  logic                          up_i,      // rows arrive bottom-up; stable while running
  input  logic                          in_valid_i,
  output logic                          in_ready_o,
  input  logic [Width-1:0]              in_data_i,
  output logic                          out_valid_o,
  input  logic                          out_ready_i,
  output logic [(2*Half+1)*(2*Half+1)*Width-1:0] out_win_o,
  output logic [(2*Half+1)*(2*Half+1)-1:0]       out_in_o
);
  localparam int unsigned K    = 2 * Half + 1;
  localparam int unsigned ColW = (MaxBpW > 1) ? $clog2(MaxBpW) : 1;
  localparam int unsigned SlotW = $clog2(K);

  // ---------------------------------------------------------------- walker
  logic        active_q, en, fire, want_in;
  logic [15:0] c_q, r_q, last_c_q, last_r_q;   // position; the last column / row (+ Half)
  logic        in_c_q, in_r_q;                 // c < bp_w, r < bp_h
  logic [SlotW-1:0] ws_q;                      // slot of row r

  assign en         = !out_valid_o || out_ready_i;
  assign want_in    = in_c_q && in_r_q;
  assign fire       = active_q && en && (!want_in || in_valid_i);
  assign in_ready_o = active_q && en && want_in;

  always_ff @(posedge clk_i) begin
    last_c_q <= bp_w_i - 16'd1 + 16'(Half);
    last_r_q <= bp_h_i - 16'd1 + 16'(Half);
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      active_q <= 1'b0;
      c_q      <= '0;
      r_q      <= '0;
      in_c_q   <= 1'b0;
      in_r_q   <= 1'b0;
      ws_q     <= '0;
    end else if (start_i) begin
      active_q <= 1'b1;
      c_q      <= '0;
      r_q      <= '0;
      in_c_q   <= 1'b1;
      in_r_q   <= 1'b1;
      ws_q     <= '0;
    end else if (fire) begin
      if (c_q == last_c_q) begin
        c_q    <= '0;
        in_c_q <= 1'b1;
        r_q    <= r_q + 16'd1;
        in_r_q <= (r_q + 16'd1 < bp_h_i);
        ws_q   <= (ws_q == SlotW'(K - 1)) ? '0 : ws_q + 1'b1;
        if (r_q == last_r_q) active_q <= 1'b0;
      end else begin
        c_q    <= c_q + 16'd1;
        in_c_q <= (c_q + 16'd1 < bp_w_i);
      end
    end
  end

  // ---------------------------------------------------------------- ring: K slots
  logic [Width-1:0] slot_rd [K];
  for (genvar s = 0; s < K; s++) begin : g_slot
    tvr_ram_1r1w #(.Depth(1 << ColW), .Width(Width)) u_row (
      .clk_i,
      .we_i (fire && want_in && ws_q == SlotW'(s)), .waddr_i (c_q[ColW-1:0]), .wdata_i (in_data_i),
      .re_i (fire), .raddr_i (c_q[ColW-1:0]), .rdata_o (slot_rd[s])
    );
  end

  // ---------------------------------------------------------------- stage 1: the column
  // Window row j (0 .. K-1) of position (c, r) is image row r - 2 Half + j.
  logic             s1_valid_q, s1_emit_q, s1_colin_q;
  logic [K-1:0]     s1_rowin_q;
  logic [SlotW-1:0] s1_ws_q;
  logic [Width-1:0] s1_data_q;
  logic [K-1:0]     rowin;
  always_comb begin
    for (int j = 0; j < K; j++)
      rowin[j] = (32'(r_q) + 32'(j) >= 2 * Half) && (32'(r_q) + 32'(j) < 32'(bp_h_i) + 2 * Half);
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)      s1_valid_q <= 1'b0;
    else if (start_i) s1_valid_q <= 1'b0;
    else if (en)      s1_valid_q <= fire;
  end
  always_ff @(posedge clk_i) begin
    if (fire) begin
      s1_emit_q  <= (32'(c_q) >= Half) && (32'(r_q) >= Half);
      s1_colin_q <= in_c_q;
      s1_rowin_q <= rowin;
      s1_ws_q    <= ws_q;
      s1_data_q  <= in_data_i;
    end
  end

  // The column entering the window: rows r - 1 - i from the slots behind the write slot.
  logic [Width-1:0] col [K];
  always_comb begin
    col[K-1] = s1_data_q;
    for (int i = 0; i < K - 1; i++) begin
      col[K-2-i] = slot_rd[0];
      for (int s = 0; s < K; s++)
        if ((32'(s1_ws_q) + K - 1 - 32'(i)) % K == 32'(s)) col[K-2-i] = slot_rd[s];
    end
  end

  // ---------------------------------------------------------------- stage 2: the window
  // win_q[i * K + j]: window column i (0: the newest, c; K-1: c - 2 Half), row j.
  logic [Width-1:0] win_q [K*K];
  logic [K-1:0]     colin_q, rowin_q;
  logic             valid_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni)      valid_q <= 1'b0;
    else if (start_i) valid_q <= 1'b0;
    else if (en)      valid_q <= s1_valid_q && s1_emit_q;
  end
  always_ff @(posedge clk_i) begin
    if (en && s1_valid_q) begin
      for (int j = 0; j < K; j++) win_q[j] <= col[j];
      for (int i = 1; i < K; i++)
        for (int j = 0; j < K; j++) win_q[i*K + j] <= win_q[(i-1)*K + j];
      colin_q <= {colin_q[K-2:0], s1_colin_q};
      rowin_q <= s1_rowin_q;
    end
  end

  // Tap (dr, dc): row j = dr + Half (rows bottom-up: Half - dr), column i = Half - dc.
  assign out_valid_o = valid_q;
  always_comb begin
    for (int dr = 0; dr < K; dr++)
      for (int dc = 0; dc < K; dc++) begin
        out_win_o[(dr*K + dc)*Width +: Width] = up_i ? win_q[(K-1-dc)*K + K-1-dr] : win_q[(K-1-dc)*K + dr];
        out_in_o[dr*K + dc] = (up_i ? rowin_q[K-1-dr] : rowin_q[dr]) && colin_q[K-1-dc];
      end
  end
endmodule
