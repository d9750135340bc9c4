// tvr_vol_addr_map: the core's volume requests (bank p, word w = (x >> log2 P) + SY y + SZ z,
//   SZ = SY ny; ref/README.md section 6) turned into brick-cache requests (brick number, word
//   in the brick's line), per bank, in a 3-stage pipeline that stalls as a whole:
//     1: q = w div SY = (w m_sy) >> ShiftSy          (q = y + ny z)
//     2: xw = w - q SY; z = (q m_ny) >> ShiftNy; y = q - z ny
//     3: brick = bx + nbx (by + nby bz), word = xw mod (B/P) + (B/P) (y mod B) + (B^2/P) (z mod B)
//   with bx = xw div (B/P), by = y div B, bz = z div B; the bank is unchanged, since B is a
//   multiple of P. m_sy, m_ny: tvr_vol_geometry (exact quotients for every w of the volume).
//   req_ready_o = the pipeline moves (its last stage empty or taken by the cache), so it
//   never depends on req_valid_i.
//   Twin: board_brick_of() in ref/src/host/board_image.cpp.
module tvr_vol_addr_map #(
  parameter int unsigned Lanes      = 4,
  parameter int unsigned BrickLog2  = 3,
  parameter int unsigned MaxDimLog2 = 8,
  parameter int unsigned MemAddrW   = 22,
  localparam int unsigned LaneW     = $clog2(Lanes),
  localparam int unsigned ShiftSy   = 4 * MaxDimLog2 - 2 * LaneW,
  localparam int unsigned ShiftNy   = 3 * MaxDimLog2,
  localparam int unsigned BrickW    = 3 * MaxDimLog2 - 3 * BrickLog2,
  localparam int unsigned WordW     = 3 * BrickLog2 - LaneW
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  logic [MaxDimLog2:0]       sy_i,
  input  logic [MaxDimLog2:0]       ny_i,
  input  logic [ShiftSy:0]          m_sy_i,
  input  logic [ShiftNy:0]          m_ny_i,
  input  logic [MaxDimLog2:0]       nbx_i,
  input  logic [MaxDimLog2:0]       nby_i,
  // the core's side
  input  logic [Lanes-1:0]          req_valid_i,
  output logic [Lanes-1:0]          req_ready_o,
  input  logic [Lanes*MemAddrW-1:0] req_addr_i,
  // the cache's side
  output logic [Lanes-1:0]          out_valid_o,
  input  logic [Lanes-1:0]          out_ready_i,
  output logic [Lanes*BrickW-1:0]   out_brick_o,
  output logic [Lanes*WordW-1:0]    out_word_o
);
  localparam int unsigned QW = 2 * MaxDimLog2;          // q = y + ny z < 2^(2 MaxDimLog2)
  localparam int unsigned XW = MaxDimLog2 - LaneW + 1;  // xw < SY
  localparam int unsigned Bp = BrickLog2 - LaneW;       // log2 words per brick row

  for (genvar p = 0; p < Lanes; p++) begin : g_lane
    logic                en;
    logic [2:0]          valid_q;
    logic [MemAddrW-1:0] w0, w1_q;
    logic [QW-1:0]       q1, q1_q;
    logic [XW-1:0]       xw2;
    logic [MaxDimLog2-1:0] y2, z2, y2_q, z2_q;
    logic [XW-1:0]       xw2_q;
    logic [BrickW-1:0]   brick_q;
    logic [WordW-1:0]    word_q;

    assign en = !valid_q[2] || out_ready_i[p];
    assign w0 = req_addr_i[p*MemAddrW +: MemAddrW];

    // Stage 1: the quotient by SY.
    logic [MemAddrW+ShiftSy:0] prod1;
    assign prod1 = (MemAddrW + ShiftSy + 1)'(w0) * (MemAddrW + ShiftSy + 1)'(m_sy_i);
    assign q1 = QW'(prod1 >> ShiftSy);

    // Stage 2: the remainder (x word), then the quotient by ny and its remainder.
    logic [QW+ShiftNy:0] prod2;
    logic [MemAddrW-1:0] qsy;
    logic [QW-1:0]       zny;
    logic [MaxDimLog2-1:0] z2w;
    assign qsy  = MemAddrW'(MemAddrW'(q1_q) * MemAddrW'(sy_i));
    assign xw2  = XW'(w1_q - qsy);
    assign prod2 = (QW + ShiftNy + 1)'(q1_q) * (QW + ShiftNy + 1)'(m_ny_i);
    assign z2w  = MaxDimLog2'(prod2 >> ShiftNy);
    assign zny  = QW'(QW'(z2w) * QW'(ny_i));
    assign z2   = z2w;
    assign y2   = MaxDimLog2'(q1_q - zny);

    // Stage 3: brick number and word in the line.
    logic [BrickW-1:0] bx, by, bz, brick3;
    logic [WordW-1:0]  word3;
    assign bx = BrickW'(XW'(xw2_q >> Bp));
    assign by = BrickW'(MaxDimLog2'(y2_q >> BrickLog2));
    assign bz = BrickW'(MaxDimLog2'(z2_q >> BrickLog2));
    assign brick3 = BrickW'(bx + BrickW'(nbx_i) * BrickW'(by + BrickW'(nby_i) * bz));
    if (Bp > 0) begin : g_word
      assign word3 = {z2_q[BrickLog2-1:0], y2_q[BrickLog2-1:0], xw2_q[Bp-1:0]};
    end else begin : g_word0
      assign word3 = {z2_q[BrickLog2-1:0], y2_q[BrickLog2-1:0]};
    end

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        valid_q <= '0;
      end else if (en) begin
        valid_q <= {valid_q[1:0], req_valid_i[p]};
      end
    end
    always_ff @(posedge clk_i) begin
      if (en) begin
        w1_q    <= w0;
        q1_q    <= q1;
        xw2_q   <= xw2;
        y2_q    <= y2;
        z2_q    <= z2;
        brick_q <= brick3;
        word_q  <= word3;
      end
    end

    assign req_ready_o[p] = en;
    assign out_valid_o[p] = valid_q[2];
    assign out_brick_o[p*BrickW +: BrickW] = brick_q;
    assign out_word_o[p*WordW +: WordW] = word_q;
  end
endmodule
