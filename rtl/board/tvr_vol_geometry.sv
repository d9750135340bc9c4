// tvr_vol_geometry: the volume's geometry for the board's SDRAM layout, taken from the core's
//   own registers as the host writes them (a snoop on the AXI4-Lite write channel: VOL_DIMS,
//   VOL_SY, OUT_SIZE), and the two reciprocals tvr_vol_addr_map divides by:
//   m_sy = ceil(2^ShiftSy / SY) and m_ny = ceil(2^ShiftNy / ny), computed by a restoring
//   divider after each write of VOL_SY or VOL_DIMS (ShiftSy + 2 cycles each; ready_o low
//   meanwhile). Bricks (8^3 for BrickLog2 = 3) are numbered x fastest over
//   nbx = ceil(ceil(nx / P) / (B / P)) by nby = ceil(ny / B) by nbz = ceil(nz / B).
//   Twin: board_brick_layout() in ref/src/host/board_image.cpp (the memory image's order).
module tvr_vol_geometry #(
  parameter int unsigned Lanes      = 4,
  parameter int unsigned BrickLog2  = 3,
  parameter int unsigned MaxDimLog2 = 8,
  localparam int unsigned LaneW     = $clog2(Lanes),
  localparam int unsigned ShiftSy   = 4 * MaxDimLog2 - 2 * LaneW,  // exact for w < SY * 2^(2 MaxDimLog2)
  localparam int unsigned ShiftNy   = 3 * MaxDimLog2               // exact for q < ny * 2^MaxDimLog2
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  // the write channel between the bridge and the core, observed only
  input  logic                 aw_take_i,     // awvalid && awready
  input  logic [11:0]          awaddr_i,
  input  logic                 w_take_i,      // wvalid && wready
  input  logic [31:0]          wdata_i,
  output logic [MaxDimLog2:0]  sy_o,          // SY (= ceil(nx / P))
  output logic [MaxDimLog2:0]  ny_o,
  output logic [ShiftSy:0]     m_sy_o,
  output logic [ShiftNy:0]     m_ny_o,
  output logic [MaxDimLog2:0]  nbx_o,         // bricks along x and y
  output logic [MaxDimLog2:0]  nby_o,
  output logic [10:0]          out_w_o,       // OUT_SIZE (viewport)
  output logic [10:0]          out_h_o,
  output logic                 ready_o
);
  localparam int unsigned DW = MaxDimLog2 + 1;
  localparam int unsigned Bp = BrickLog2 - LaneW;   // log2 of the words per brick row

  logic [11:0] addr_q;
  logic        addr_valid_q;
  logic [DW-1:0] sy_q, ny_q, nbx_q, nby_q;
  logic [10:0]   out_w_q, out_h_q;
  logic          start_sy, start_ny;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      addr_q <= '0; addr_valid_q <= 1'b0;
      sy_q <= DW'(1); ny_q <= DW'(1); nbx_q <= DW'(1); nby_q <= DW'(1);
      out_w_q <= 11'd1; out_h_q <= 11'd1;
      start_sy <= 1'b1; start_ny <= 1'b1;
    end else begin
      start_sy <= 1'b0;
      start_ny <= 1'b0;
      if (aw_take_i) begin
        addr_q <= awaddr_i;
        addr_valid_q <= 1'b1;
      end
      if (w_take_i && (addr_valid_q || aw_take_i)) begin
        addr_valid_q <= 1'b0;
        unique case (aw_take_i ? awaddr_i : addr_q)
          12'h014: begin  // VOL_DIMS: nx-1, ny-1, nz-1 in bytes 0..2
            ny_q  <= DW'(wdata_i[15:8]) + DW'(1);
            nby_q <= DW'((({1'b0, wdata_i[15:8]}) >> BrickLog2) + 9'd1);
            start_ny <= 1'b1;
          end
          12'h018: begin  // VOL_SY
            sy_q  <= DW'(wdata_i);
            nbx_q <= DW'((wdata_i[DW-1:0] + DW'((1 << Bp) - 1)) >> Bp);
            start_sy <= 1'b1;
          end
          12'h098: begin  // OUT_SIZE: w in 15:0, h in 31:16
            out_w_q <= wdata_i[10:0];
            out_h_q <= wdata_i[26:16];
          end
          default: ;
        endcase
      end
    end
  end

  // Two restoring dividers of 2^Shift by the divisor, one quotient bit per cycle.
  logic busy_sy, busy_ny;
  tvr_recip #(.Shift(ShiftSy), .DivW(DW)) u_recip_sy (
    .clk_i, .rst_ni, .start_i(start_sy), .div_i(sy_q), .busy_o(busy_sy), .recip_o(m_sy_o)
  );
  tvr_recip #(.Shift(ShiftNy), .DivW(DW)) u_recip_ny (
    .clk_i, .rst_ni, .start_i(start_ny), .div_i(ny_q), .busy_o(busy_ny), .recip_o(m_ny_o)
  );

  assign sy_o = sy_q;
  assign ny_o = ny_q;
  assign nbx_o = nbx_q;
  assign nby_o = nby_q;
  assign out_w_o = out_w_q;
  assign out_h_o = out_h_q;
  assign ready_o = !busy_sy && !busy_ny && !start_sy && !start_ny;

  logic unused;
  assign unused = ^{wdata_i[31:27], wdata_i[23:16]};
endmodule
