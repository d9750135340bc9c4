// tvr_frame_buffer: two frame buffers between the core's pixel stream (core clock) and the
//   DVI transmitter's pixel requests (pixel clock), so the screen never shows half a frame.
//   The core writes the back buffer (rgb of each pixel; alpha and depth are not shown); after
//   the frame's last pixel (out_w x out_h of them, counted from tuser) it asks for a swap and
//   holds the stream (px_tready_o low) until the display has taken the new buffer. The display
//   swaps only at the first blanking line (y = 480, x = 0), between two whole frames, so
//   every frame on screen is one rendered frame. Nothing is shown (black) before the first.
//   The viewport is centred on the 640x480 screen: x0 = (640 - w) / 2, y0 = (480 - h) / 2;
//   outside it black.
//   Clock crossing: a swap request toggle (core -> pixel) and an acknowledge toggle (pixel ->
//   core), each through 2 flops; the viewport size is held stable from the request until the
//   acknowledge, so the pixel side samples it at the swap.
//   RAM: 2 x MaxW x MaxH words of 24 bits, one write port (core clock), one read port (pixel
//   clock); the pixel answers PixelLatency = 2 cycles after its request.
//   Twin: the displayed frame decoded by tb/tvr_sim_ulx3s.cpp and compared with the reference.
module tvr_frame_buffer #(
  parameter int unsigned MaxW = 256,
  parameter int unsigned MaxH = 256,
  localparam int unsigned Half  = MaxW * MaxH,
  localparam int unsigned AddrW = $clog2(2 * Half)
) (
  // core clock
  input  logic        clk_core_i,
  input  logic        rst_core_ni,
  input  logic [10:0] out_w_i,
  input  logic [10:0] out_h_i,
  input  logic        px_tvalid_i,
  output logic        px_tready_o,
  input  logic [47:0] px_tdata_i,    // {depth16, a, b, g, r}
  input  logic        px_tuser_i,
  output logic        frames_o,      // one core cycle per frame handed to the display
  output logic        too_big_o,     // sticky: a viewport larger than MaxW x MaxH (not shown)
  // pixel clock
  input  logic        clk_pixel_i,
  input  logic        rst_pixel_ni,
  input  logic [9:0]  px_x_i,
  input  logic [9:0]  px_y_i,
  input  logic        px_de_i,
  output logic [23:0] px_rgb_o,
  output logic        swap_o          // one pixel cycle at each swap
);
  localparam int unsigned HalfW = $clog2(Half + 1);

  // ---- core side ----
  logic             back_q;          // the buffer being written
  logic             wait_q;          // a full buffer waits for the swap
  logic [HalfW-1:0] count_q;
  logic             req_tgl_q, ack_s1_q, ack_s2_q, ack_seen_q;
  logic [10:0]      vp_w_q, vp_h_q;  // the viewport of the frame asked to be shown
  logic [HalfW-1:0] frame_px;
  logic             fits, take, last;

  assign frame_px = HalfW'(out_w_i * out_h_i);
  assign fits = out_w_i <= 11'(MaxW) && out_h_i <= 11'(MaxH) && out_w_i != 0 && out_h_i != 0;
  assign px_tready_o = !wait_q;
  assign take = px_tvalid_i && !wait_q;
  assign last = (px_tuser_i ? HalfW'(1) : count_q + HalfW'(1)) == frame_px;

  always_ff @(posedge clk_core_i or negedge rst_core_ni) begin
    if (!rst_core_ni) begin
      back_q <= 1'b0; wait_q <= 1'b0; count_q <= '0; req_tgl_q <= 1'b0;
      ack_s1_q <= 1'b0; ack_s2_q <= 1'b0; ack_seen_q <= 1'b0;
      vp_w_q <= 11'd1; vp_h_q <= 11'd1; frames_o <= 1'b0; too_big_o <= 1'b0;
    end else begin
      ack_s1_q <= ack_tgl_q;
      ack_s2_q <= ack_s1_q;
      frames_o <= 1'b0;
      if (take) begin
        count_q <= px_tuser_i ? HalfW'(1) : count_q + HalfW'(1);
        if (!fits) too_big_o <= 1'b1;
        if (last && fits) begin
          wait_q    <= 1'b1;
          req_tgl_q <= !req_tgl_q;
          vp_w_q    <= out_w_i;
          vp_h_q    <= out_h_i;
          frames_o  <= 1'b1;
        end
      end
      if (wait_q && ack_s2_q != ack_seen_q) begin
        ack_seen_q <= ack_s2_q;
        wait_q     <= 1'b0;
        back_q     <= !back_q;
      end
    end
  end

  logic [AddrW-1:0] wr_addr;
  assign wr_addr = AddrW'(back_q ? Half : 0) + AddrW'(px_tuser_i ? HalfW'(0) : count_q);

  logic [23:0] ram_q [2 * Half];
  always_ff @(posedge clk_core_i) begin
    if (take && fits && (px_tuser_i || count_q < frame_px))
      ram_q[wr_addr] <= {px_tdata_i[7:0], px_tdata_i[15:8], px_tdata_i[23:16]};
  end

  // ---- pixel side ----
  logic        req_s1_q, req_s2_q, req_seen_q, ack_tgl_q;
  logic        front_q, shown_q;     // the buffer on screen, and whether there is one
  logic [10:0] w_q, h_q;
  logic [9:0]  x0, y0;
  logic        in_x, in_y, inside_q;
  logic [HalfW-1:0] row_base_q;
  logic [AddrW-1:0] rd_addr_q;
  logic [23:0] rd_q;
  logic        inside2_q;

  assign x0 = 10'((11'd640 - w_q) >> 1);
  assign y0 = 10'((11'd480 - h_q) >> 1);
  assign in_x = px_x_i >= x0 && {1'b0, px_x_i} < 11'(x0) + w_q;
  assign in_y = px_y_i >= y0 && {1'b0, px_y_i} < 11'(y0) + h_q;
  assign swap_o = px_x_i == 10'd0 && px_y_i == 10'd480 && req_s2_q != req_seen_q;

  always_ff @(posedge clk_pixel_i or negedge rst_pixel_ni) begin
    if (!rst_pixel_ni) begin
      req_s1_q <= 1'b0; req_s2_q <= 1'b0; req_seen_q <= 1'b0; ack_tgl_q <= 1'b0;
      front_q <= 1'b0; shown_q <= 1'b0; w_q <= 11'd1; h_q <= 11'd1;
      row_base_q <= '0; inside_q <= 1'b0; inside2_q <= 1'b0; rd_addr_q <= '0;
    end else begin
      req_s1_q <= req_tgl_q;
      req_s2_q <= req_s1_q;
      if (swap_o) begin
        req_seen_q <= req_s2_q;
        ack_tgl_q  <= !ack_tgl_q;
        front_q    <= back_q;       // stable: the core waits for the acknowledge
        shown_q    <= 1'b1;
        w_q        <= vp_w_q;
        h_q        <= vp_h_q;
      end
      // Row base: 0 on the viewport's first line, + w after each of its lines.
      if (px_x_i == 10'd0) begin
        if (px_y_i == y0) row_base_q <= '0;
      end else if (px_x_i == 10'd799 && in_y) begin
        row_base_q <= row_base_q + HalfW'(w_q);
      end
      inside_q  <= px_de_i && in_x && in_y && shown_q;
      rd_addr_q <= AddrW'(front_q ? Half : 0) + AddrW'(row_base_q) + AddrW'(10'(px_x_i - x0));
      inside2_q <= inside_q;
    end
  end
  always_ff @(posedge clk_pixel_i) rd_q <= ram_q[rd_addr_q];
  assign px_rgb_o = inside2_q ? rd_q : 24'd0;

  logic unused;
  assign unused = ^px_tdata_i[47:24];
endmodule
