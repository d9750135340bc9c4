// tb_sdram_arbiter: bench top of tests/rtl/test_sdram.cpp: three clients through
//   tvr_sdram_arbiter onto tvr_sdram_ctrl (100 MHz, CAS latency 2), whose pins the C++ SDRAM
//   model serves.
module tb_sdram_arbiter (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic [2:0]  req_valid_i,
  output logic [2:0]  req_ready_o,
  input  logic [2:0]  req_write_i,
  input  logic [62:0] req_addr_i,
  input  logic [17:0] req_len_i,
  input  logic [47:0] wdata_i,
  input  logic [5:0]  wmask_i,
  output logic [2:0]  wdata_ready_o,
  output logic [2:0]  rdata_valid_o,
  output logic [15:0] rdata_o,
  output logic        init_done_o,
  output logic        sdram_cke_o,
  output logic        sdram_cs_n_o,
  output logic        sdram_ras_n_o,
  output logic        sdram_cas_n_o,
  output logic        sdram_we_n_o,
  output logic [1:0]  sdram_ba_o,
  output logic [12:0] sdram_a_o,
  output logic [1:0]  sdram_dqm_o,
  output logic [15:0] sdram_dq_o,
  output logic        sdram_dq_oe_o,
  input  logic [15:0] sdram_dq_i
);
  logic        sd_req_valid, sd_req_ready, sd_req_write, sd_wdata_ready, sd_rdata_valid;
  logic [20:0] sd_req_addr;
  logic [5:0]  sd_req_len;
  logic [15:0] sd_wdata, sd_rdata;
  logic [1:0]  sd_wmask;

  tvr_sdram_arbiter #(.Clients(3)) u_arbiter (
    .clk_i, .rst_ni, .req_valid_i, .req_ready_o, .req_write_i, .req_addr_i, .req_len_i,
    .wdata_i, .wmask_i, .wdata_ready_o, .rdata_valid_o, .rdata_o,
    .sd_req_valid_o(sd_req_valid), .sd_req_ready_i(sd_req_ready), .sd_req_write_o(sd_req_write),
    .sd_req_addr_o(sd_req_addr), .sd_req_len_o(sd_req_len), .sd_wdata_o(sd_wdata),
    .sd_wmask_o(sd_wmask), .sd_wdata_ready_i(sd_wdata_ready), .sd_rdata_valid_i(sd_rdata_valid),
    .sd_rdata_i(sd_rdata)
  );

  tvr_sdram_ctrl u_sdram (
    .clk_i, .rst_ni, .init_done_o, .req_valid_i(sd_req_valid), .req_ready_o(sd_req_ready),
    .req_write_i(sd_req_write), .req_addr_i(sd_req_addr), .req_len_i(sd_req_len),
    .wdata_i(sd_wdata), .wmask_i(sd_wmask), .wdata_ready_o(sd_wdata_ready),
    .rdata_valid_o(sd_rdata_valid), .rdata_o(sd_rdata), .sdram_cke_o, .sdram_cs_n_o,
    .sdram_ras_n_o, .sdram_cas_n_o, .sdram_we_n_o, .sdram_ba_o, .sdram_a_o, .sdram_dqm_o,
    .sdram_dq_o, .sdram_dq_oe_o, .sdram_dq_i
  );
endmodule
