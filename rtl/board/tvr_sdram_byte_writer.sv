// tvr_sdram_byte_writer: single bytes (the memory image the UART bridge loads, byte address
//   = SDRAM byte address) written to the SDRAM, one masked burst of 8 words per byte (the
//   controller's burst; the other 15 bytes masked off). Bytes wait in a FIFO of Depth;
//   overflow_o is sticky when one arrives with the FIFO full (the byte is lost).
//   out: tvr_sdram_ctrl's request interface (writes only; through tvr_sdram_arbiter).
//   Twin: the memory image read back by tests/rtl/test_board_ulx3s.cpp.
module tvr_sdram_byte_writer #(
  parameter int unsigned Depth = 16
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  input  logic        wr_valid_i,
  input  logic [24:0] wr_addr_i,     // byte address in the 32 MB
  input  logic [7:0]  wr_data_i,
  output logic        overflow_o,
  output logic        busy_o,        // a byte is queued or being written
  output logic        sd_req_valid_o,
  input  logic        sd_req_ready_i,
  output logic [20:0] sd_req_addr_o,
  output logic [15:0] sd_wdata_o,
  output logic [1:0]  sd_wmask_o,
  input  logic        sd_wdata_ready_i
);
  logic        head_valid, pop, in_ready, q_full, q_empty;
  logic [$clog2(Depth+1)-1:0] q_count;
  logic [32:0] head;

  tvr_fifo #(.Depth(Depth), .Width(33)) u_queue (
    .clk_i, .rst_ni, .in_valid_i(wr_valid_i), .in_ready_o(in_ready),
    .in_data_i({wr_addr_i, wr_data_i}), .out_valid_o(head_valid), .out_ready_i(pop),
    .out_data_o(head), .count_o(q_count), .full_o(q_full), .empty_o(q_empty)
  );

  logic       req_q, data_q;     // the request is offered / its words are being taken
  logic [2:0] beat_q;
  logic [24:0] addr;
  assign addr = head[32:8];

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      req_q <= 1'b0; data_q <= 1'b0; beat_q <= '0; overflow_o <= 1'b0;
    end else begin
      if (wr_valid_i && !in_ready) overflow_o <= 1'b1;
      if (!req_q && !data_q && head_valid) req_q <= 1'b1;
      if (req_q && sd_req_ready_i) begin
        req_q <= 1'b0;
        data_q <= 1'b1;
        beat_q <= '0;
      end
      if (data_q && sd_wdata_ready_i) begin
        beat_q <= beat_q + 3'd1;
        if (beat_q == 3'd7) data_q <= 1'b0;
      end
    end
  end
  assign pop = data_q && sd_wdata_ready_i && beat_q == 3'd7;

  assign sd_req_valid_o = req_q;
  assign sd_req_addr_o = addr[24:4];
  assign sd_wdata_o = {head[7:0], head[7:0]};
  // word (addr >> 1) & 7 of the burst; byte addr & 1 of the word (little endian: low byte first)
  assign sd_wmask_o = (beat_q == addr[3:1]) ? (addr[0] ? 2'b10 : 2'b01) : 2'b00;
  assign busy_o = head_valid || req_q || data_q;

  logic unused;
  assign unused = ^{q_count, q_full, q_empty};
endmodule
