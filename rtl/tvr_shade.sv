// tvr_shade: the shading pipeline on the base-plane image (ref/README.md section 8).
//   Twin of tvr::Shade (ref/include/tvr/shade.h, ref/src/model/shade.cpp).
//   in -> skid -> tvr_shade_normal (3x3 window, polygon-sum or polygon-mean normals, or
//   gradient or sobel normals through the memory port; tvr_normalize) -> skid -> tvr_shade_smooth (5x5 window, KxK smoothing,
//   tvr_normalize; smooth_k = 0: a wire) -> skid -> tvr_shade_phong (Phong, spec LUT) -> out.
//   Same pixel count and order out as in. Shading is on when cfg.shade and the mode is
//   firsthit or composite; otherwise in is wired to out (no state, no memory requests).
//   Every stage takes one pixel per cycle (volume normals: 1 + the largest bank class of the
//   taps per hit pixel, see tvr_shade_gradient);
//   the skid registers cut the ready chain between the stages. A frame costs about
//   (bp_w + 2) x (bp_h + 2) cycles; the first pixel leaves about 2 rows + 50 cycles after it
//   entered (see rtl/README.md).
module tvr_shade #(
  parameter int unsigned Lanes = 4,
  parameter int unsigned MemAddrW = 24,
  parameter int unsigned MaxBpW = 512,
  parameter int unsigned MaxOutstanding = 16
) (
  input  logic                      clk_i,
  input  logic                      rst_ni,
  input  tvr_pkg::cfg_t             cfg_i,
  input  tvr_pkg::lut_wr_t          lut_wr_i,
  input  logic                      start_i,
  input  logic                      in_valid_i,
  output logic                      in_ready_o,
  input  tvr_pkg::bp_pixel_t        in_pixel_i,
  output logic                      out_valid_o,
  input  logic                      out_ready_i,
  output tvr_pkg::bp_pixel_t        out_pixel_o,
  output logic [Lanes-1:0]          mc_req_valid_o,
  input  logic [Lanes-1:0]          mc_req_ready_i,
  output logic [Lanes*MemAddrW-1:0] mc_req_addr_o,
  input  logic [Lanes-1:0]          mc_rsp_valid_i,
  input  logic [Lanes*8-1:0]        mc_rsp_data_i,
  output logic                      fault_rsp_o   // a response found its bank's FIFO full
);
  logic active;
  assign active = cfg_i.shade &&
                  (cfg_i.mode == tvr_pkg::ModeFirstHit || cfg_i.mode == tvr_pkg::ModeComposite);

  logic                i_valid, i_ready, n_in_valid, n_in_ready, n_out_valid, n_out_ready;
  logic                s_in_valid, s_in_ready, s_out_valid, s_out_ready;
  logic                p_in_valid, p_in_ready, p_out_valid, in_skid_ready;
  tvr_pkg::bp_pixel_t  i_pixel, p_out;
  tvr_pkg::shade_rec_t n_out, s_in, s_out, p_in;
  logic [Lanes-1:0]    req_valid;

  assign i_valid = active && in_valid_i;
  tvr_skid #(.Width(tvr_pkg::BpPixelW)) u_in_skid (
    .clk_i, .rst_ni,
    .in_valid_i (i_valid), .in_ready_o (in_skid_ready), .in_data_i (in_pixel_i),
    .out_valid_o (n_in_valid), .out_ready_i (n_in_ready), .out_data_o (i_pixel)
  );
  assign i_ready = in_skid_ready;

  tvr_shade_normal #(
    .Lanes (Lanes), .MemAddrW (MemAddrW), .MaxBpW (MaxBpW), .MaxOutstanding (MaxOutstanding)
  ) u_normal (
    .clk_i, .rst_ni, .cfg_i, .lut_wr_i, .start_i (start_i && active),
    .in_valid_i (n_in_valid), .in_ready_o (n_in_ready), .in_pixel_i (i_pixel),
    .out_valid_o (n_out_valid), .out_ready_i (n_out_ready), .out_rec_o (n_out),
    .mc_req_valid_o (req_valid), .mc_req_ready_i, .mc_req_addr_o,
    .mc_rsp_valid_i, .mc_rsp_data_i, .fault_rsp_o
  );

  tvr_skid #(.Width(tvr_pkg::ShadeRecW)) u_ns_skid (
    .clk_i, .rst_ni,
    .in_valid_i (n_out_valid), .in_ready_o (n_out_ready), .in_data_i (n_out),
    .out_valid_o (s_in_valid), .out_ready_i (s_in_ready), .out_data_o (s_in)
  );

  tvr_shade_smooth #(.MaxBpW (MaxBpW)) u_smooth (
    .clk_i, .rst_ni, .cfg_i, .lut_wr_i, .start_i (start_i && active),
    .in_valid_i (s_in_valid), .in_ready_o (s_in_ready), .in_rec_i (s_in),
    .out_valid_o (s_out_valid), .out_ready_i (s_out_ready), .out_rec_o (s_out)
  );

  tvr_skid #(.Width(tvr_pkg::ShadeRecW)) u_sp_skid (
    .clk_i, .rst_ni,
    .in_valid_i (s_out_valid), .in_ready_o (s_out_ready), .in_data_i (s_out),
    .out_valid_o (p_in_valid), .out_ready_i (p_in_ready), .out_data_o (p_in)
  );

  tvr_shade_phong u_phong (
    .clk_i, .rst_ni, .cfg_i, .lut_wr_i,
    .in_valid_i (p_in_valid), .in_ready_o (p_in_ready), .in_rec_i (p_in),
    .out_valid_o (p_out_valid), .out_ready_i (active && out_ready_i), .out_pixel_o (p_out)
  );

  assign mc_req_valid_o = active ? req_valid : '0;
  assign in_ready_o     = active ? i_ready : out_ready_i;
  assign out_valid_o    = active ? p_out_valid : in_valid_i;
  assign out_pixel_o    = active ? p_out : in_pixel_i;
endmodule
