// tb_brick_sdram: bench top of tests/rtl/test_brick_cache.cpp: tvr_brick_cache (P = 4) filled
//   through tvr_sdram_ctrl (100 MHz, CAS latency 2), whose pins the C++ SDRAM model serves.
module tb_brick_sdram #(
  parameter int unsigned Lanes  = 4,
  parameter int unsigned IndexW = 4,
  parameter int unsigned BrickW = 9,
  localparam int unsigned WordW = 9 - $clog2(Lanes)
) (
  input  logic                    clk_i,
  input  logic                    rst_ni,
  input  logic [20:0]             fill_base_i,
  input  logic [Lanes-1:0]        req_valid_i,
  output logic [Lanes-1:0]        req_ready_o,
  input  logic [Lanes*BrickW-1:0] req_brick_i,
  input  logic [Lanes*WordW-1:0]  req_word_i,
  output logic [Lanes-1:0]        rsp_valid_o,
  output logic [Lanes*8-1:0]      rsp_data_o,
  output logic                    fill_o,
  output logic                    init_done_o,
  output logic                    sdram_cke_o,
  output logic                    sdram_cs_n_o,
  output logic                    sdram_ras_n_o,
  output logic                    sdram_cas_n_o,
  output logic                    sdram_we_n_o,
  output logic [1:0]              sdram_ba_o,
  output logic [12:0]             sdram_a_o,
  output logic [1:0]              sdram_dqm_o,
  output logic [15:0]             sdram_dq_o,
  output logic                    sdram_dq_oe_o,
  input  logic [15:0]             sdram_dq_i
);
  logic        sd_req_valid, sd_req_ready, sd_rdata_valid, wdata_ready;
  logic [20:0] sd_req_addr;
  logic [5:0]  sd_req_len;
  logic [15:0] sd_rdata;

  tvr_brick_cache #(.Lanes(Lanes), .IndexW(IndexW), .BrickW(BrickW)) u_cache (
    .clk_i, .rst_ni, .invalidate_i(1'b0), .fill_base_i, .req_valid_i, .req_ready_o,
    .req_brick_i, .req_word_i, .rsp_valid_o, .rsp_data_o, .sd_req_valid_o(sd_req_valid),
    .sd_req_ready_i(sd_req_ready), .sd_req_addr_o(sd_req_addr), .sd_req_len_o(sd_req_len),
    .sd_rdata_valid_i(sd_rdata_valid), .sd_rdata_i(sd_rdata), .fill_o
  );

  tvr_sdram_ctrl u_sdram (
    .clk_i, .rst_ni, .init_done_o, .req_valid_i(sd_req_valid), .req_ready_o(sd_req_ready),
    .req_write_i(1'b0), .req_addr_i(sd_req_addr), .req_len_i(sd_req_len), .wdata_i(16'd0),
    .wmask_i(2'b00), .wdata_ready_o(wdata_ready), .rdata_valid_o(sd_rdata_valid),
    .rdata_o(sd_rdata), .sdram_cke_o, .sdram_cs_n_o, .sdram_ras_n_o, .sdram_cas_n_o,
    .sdram_we_n_o, .sdram_ba_o, .sdram_a_o, .sdram_dqm_o, .sdram_dq_o, .sdram_dq_oe_o,
    .sdram_dq_i
  );

  logic unused_wdata_ready;
  assign unused_wdata_ready = wdata_ready;
endmodule
