// tvr_raster_walk: the viewport walk of the warp and the slice unit: pixels (x, y) in raster
//   order, out_w x out_h, and per axis the affine coordinate c = origin + x * dx + y * dy,
//   exact in AccW-bit accumulators (one adder per axis: the next pixel's c + dx or, at the
//   end of a row, the next row's start + dy). No ref twin: the reference loops over (x, y).
//   load_i (idle, with start) loads the origin; step_i moves to the next pixel. The flags
//   first_o (pixel (0, 0)), last_x_o (x = out_w - 1), last_o (the frame's last pixel) and the
//   coordinates come from registers. Expects 1 <= out_w, out_h <= 1024.
module tvr_raster_walk #(
  parameter int unsigned Axes = 2,
  parameter int unsigned AccW = 42
) (
  input  logic                   clk_i,
  input  logic                   rst_ni,
  input  logic [15:0]            out_w_i,
  input  logic [15:0]            out_h_i,
  input  logic [Axes*32-1:0]     origin_i,   // axis i at 32 i, signed
  input  logic [Axes*32-1:0]     dx_i,
  input  logic [Axes*32-1:0]     dy_i,
  input  logic                   load_i,
  input  logic                   step_i,
  output logic [Axes*AccW-1:0]   coord_o,    // axis i at AccW i, signed
  output logic [9:0]             x_o,
  output logic [9:0]             y_o,
  output logic                   first_o,
  output logic                   last_x_o,
  output logic                   last_o
);
  logic [9:0]  x_q, y_q, x_next;
  logic [10:0] x_next2, y_next;
  logic        last_x_q, first_q, one_col, last_y;

  assign x_next  = x_q + 10'd1;
  assign x_next2 = {1'b0, x_q} + 11'd2;
  assign y_next  = {1'b0, y_q} + 11'd1;
  assign one_col = (out_w_i[10:0] == 11'd1);
  assign last_y  = (y_next == out_h_i[10:0]);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      x_q      <= '0;
      y_q      <= '0;
      last_x_q <= 1'b0;
      first_q  <= 1'b0;
    end else if (load_i) begin
      x_q      <= '0;
      y_q      <= '0;
      last_x_q <= one_col;
      first_q  <= 1'b1;
    end else if (step_i) begin
      first_q <= 1'b0;
      if (last_x_q) begin
        x_q      <= '0;
        y_q      <= y_next[9:0];
        last_x_q <= one_col;
      end else begin
        x_q      <= x_next;
        last_x_q <= (x_next2 == out_w_i[10:0]);
      end
    end
  end

  // c of the current pixel and of the current row's start. The frame's first pixel loads the
  // origin into both (a mux in front of each register, so that it packs with its flip-flop in
  // one iCE40 logic cell).
  for (genvar i = 0; i < Axes; i++) begin : g_axis
    logic signed [AccW-1:0] c_q, cr_q, c_base, c_next, c_load;
    logic signed [31:0]     c_inc;
    assign c_base = last_x_q ? cr_q : c_q;
    assign c_inc  = last_x_q ? dy_i[32*i +: 32] : dx_i[32*i +: 32];
    assign c_next = c_base + AccW'(c_inc);
    assign c_load = AccW'($signed(origin_i[32*i +: 32]));
    always_ff @(posedge clk_i) begin
      if (load_i || step_i) c_q <= load_i ? c_load : c_next;
      // The same values as load ? c_load : c_next, selected by another signal, so that
      // synthesis keeps one mux per register instead of sharing one between c_q and cr_q.
      if (load_i || (step_i && last_x_q)) cr_q <= (last_x_q && !load_i) ? c_next : c_load;
    end
    assign coord_o[AccW*i +: AccW] = c_q;
  end

  assign x_o      = x_q;
  assign y_o      = y_q;
  assign first_o  = first_q;
  assign last_x_o = last_x_q;
  assign last_o   = last_x_q && last_y;

  logic unused;
  assign unused = ^{out_w_i[15:11], out_h_i[15:11]};
endmodule
