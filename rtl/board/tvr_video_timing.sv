// tvr_video_timing: raster timing, by default VESA/CEA 640x480 at 60 Hz (pixel clock 25.175 MHz
//   nominal; 25 MHz gives 59.5 Hz, which DVI monitors take).
//   out: x_o, y_o, de_o (active pixel), hsync_o, vsync_o (at their polarities: the 640x480 mode
//        has both negative, low during the pulse), frame_o (one cycle at x = 0, y = 0), all
//        decoded from the two counters in the same cycle.
//   A line: HActive, HFront, HSync, HBack pixels (640 + 16 + 96 + 48 = 800); a frame: VActive,
//   VFront, VSync, VBack lines (480 + 10 + 2 + 33 = 525). vsync changes at the start of a line.
//   Twin: the frame checks of tests/rtl/test_dvi_out.cpp.
module tvr_video_timing #(
  parameter int unsigned HActive = 640,
  parameter int unsigned HFront  = 16,
  parameter int unsigned HSync   = 96,
  parameter int unsigned HBack   = 48,
  parameter int unsigned VActive = 480,
  parameter int unsigned VFront  = 10,
  parameter int unsigned VSync   = 2,
  parameter int unsigned VBack   = 33,
  parameter bit          HSyncPol = 1'b0,   // level of hsync_o during the pulse
  parameter bit          VSyncPol = 1'b0,
  localparam int unsigned HTotal = HActive + HFront + HSync + HBack,
  localparam int unsigned VTotal = VActive + VFront + VSync + VBack,
  localparam int unsigned XW = $clog2(HTotal),
  localparam int unsigned YW = $clog2(VTotal)
) (
  input  logic          clk_i,
  input  logic          rst_ni,
  output logic [XW-1:0] x_o,
  output logic [YW-1:0] y_o,
  output logic          de_o,
  output logic          hsync_o,
  output logic          vsync_o,
  output logic          frame_o
);
  localparam logic [XW-1:0] XLast      = XW'(HTotal - 1);
  localparam logic [YW-1:0] YLast      = YW'(VTotal - 1);
  localparam logic [XW-1:0] HSyncStart = XW'(HActive + HFront);
  localparam logic [XW-1:0] HSyncEnd   = XW'(HActive + HFront + HSync);
  localparam logic [YW-1:0] VSyncStart = YW'(VActive + VFront);
  localparam logic [YW-1:0] VSyncEnd   = YW'(VActive + VFront + VSync);

  logic [XW-1:0] x_q;
  logic [YW-1:0] y_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      x_q <= '0;
      y_q <= '0;
    end else if (x_q == XLast) begin
      x_q <= '0;
      y_q <= (y_q == YLast) ? '0 : y_q + 1'b1;
    end else begin
      x_q <= x_q + 1'b1;
    end
  end

  assign x_o     = x_q;
  assign y_o     = y_q;
  assign de_o    = (x_q < XW'(HActive)) && (y_q < YW'(VActive));
  assign hsync_o = ((x_q >= HSyncStart) && (x_q < HSyncEnd)) ? HSyncPol : !HSyncPol;
  assign vsync_o = ((y_q >= VSyncStart) && (y_q < VSyncEnd)) ? VSyncPol : !VSyncPol;
  assign frame_o = (x_q == '0) && (y_q == '0);
endmodule
