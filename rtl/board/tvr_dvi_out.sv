// tvr_dvi_out: a DVI transmitter: 640x480 at 60 Hz raster (tvr_video_timing), three TMDS
//   encoders and the serializer. The pixel source is asked for each active pixel and answers
//   PixelLatency cycles later (1: a block RAM read), so the syncs are delayed to match.
//   out: px_x_o, px_y_o, px_de_o: the pixel wanted (valid while px_de_o); frame_o: one cycle
//        at the first pixel of each frame (x = 0, y = 0), e.g. to swap frame buffers
//   in : px_rgb_i = {r, g, b}, PixelLatency cycles after the request (read only while it was
//        active)
//   out: tmds_o = {clock, red, green, blue} lane pins (tvr_tmds_serializer; Ecp5 selects the
//        ODDRX1F pins or the simulation model)
//   Channel 0 (blue) carries {C1, C0} = {vsync, hsync} in blanking, channels 1 and 2 send
//   {0, 0}. From the request to the pins: PixelLatency + 2 (encoder) + 1 (word register)
//   pixel cycles, then about 3 shift cycles.
//   Twin: the DVI capture of tests/rtl/test_dvi_out.cpp (tb/tmds.h decodes the pins).
module tvr_dvi_out #(
  parameter int unsigned PixelLatency = 1,
  parameter bit          Ecp5 = 1'b0
) (
  input  logic        clk_pixel_i,
  input  logic        clk_shift_i,
  input  logic        rst_ni,
  output logic [9:0]  px_x_o,
  output logic [9:0]  px_y_o,
  output logic        px_de_o,
  output logic        frame_o,
  input  logic [23:0] px_rgb_i,
  output logic [3:0]  tmds_o
);
  logic de, hsync, vsync;
  tvr_video_timing u_timing (
    .clk_i(clk_pixel_i), .rst_ni, .x_o(px_x_o), .y_o(px_y_o), .de_o(de),
    .hsync_o(hsync), .vsync_o(vsync), .frame_o
  );
  assign px_de_o = de;

  // The syncs and de wait for the pixel: {de, hsync, vsync} per stage (PixelLatency >= 1).
  logic [3*PixelLatency-1:0] pipe_q;
  logic [3*PixelLatency+2:0] pipe_d;
  assign pipe_d = {pipe_q, de, hsync, vsync};
  always_ff @(posedge clk_pixel_i or negedge rst_ni) begin
    if (!rst_ni) pipe_q <= {PixelLatency{3'b011}};
    else         pipe_q <= pipe_d[3*PixelLatency-1:0];
  end
  logic px_de, px_hs, px_vs;
  assign {px_de, px_hs, px_vs} = pipe_d[3*PixelLatency+2 -: 3];

  logic [9:0] q_blue, q_green, q_red;
  tvr_tmds_encoder u_enc_blue (
    .clk_i(clk_pixel_i), .rst_ni, .de_i(px_de), .data_i(px_rgb_i[7:0]),
    .ctrl_i({px_vs, px_hs}), .q_o(q_blue)
  );
  tvr_tmds_encoder u_enc_green (
    .clk_i(clk_pixel_i), .rst_ni, .de_i(px_de), .data_i(px_rgb_i[15:8]),
    .ctrl_i(2'b00), .q_o(q_green)
  );
  tvr_tmds_encoder u_enc_red (
    .clk_i(clk_pixel_i), .rst_ni, .de_i(px_de), .data_i(px_rgb_i[23:16]),
    .ctrl_i(2'b00), .q_o(q_red)
  );

  tvr_tmds_serializer #(.Ecp5(Ecp5)) u_serializer (
    .clk_pixel_i, .clk_shift_i, .rst_ni, .words_i({q_red, q_green, q_blue}), .tmds_o
  );
endmodule
