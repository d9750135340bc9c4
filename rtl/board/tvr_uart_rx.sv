// tvr_uart_rx: 8N1 UART receiver. The line is synchronised by two flops; a start bit is
//   confirmed at its middle, then every bit is sampled at its middle, LSB first.
//   out: one byte per frame as a one-cycle valid pulse (a UART cannot be held off);
//        frame_err_o pulses when the stop bit reads 0 (the byte is dropped).
//   ClksPerBit = clock frequency / baud rate, at least 4.
//   Twin: the byte-level UART model in tests/rtl/test_uart_bridge.cpp and scripts/tvr_host.py.
module tvr_uart_rx #(
  parameter int unsigned ClksPerBit = 16
) (
  input  logic       clk_i,
  input  logic       rst_ni,
  input  logic       rx_i,         // serial line, idle high
  output logic       valid_o,      // pulse: data_o holds a received byte
  output logic [7:0] data_o,
  output logic       frame_err_o   // pulse: stop bit was 0
);
  localparam int unsigned CntW = $clog2(ClksPerBit + 1);
  localparam logic [CntW-1:0] FullBit = CntW'(ClksPerBit - 1);
  localparam logic [CntW-1:0] HalfBit = CntW'(ClksPerBit / 2 - 1);

  logic rx_meta_q, rx_sync_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rx_meta_q <= 1'b1;
      rx_sync_q <= 1'b1;
    end else begin
      rx_meta_q <= rx_i;
      rx_sync_q <= rx_meta_q;
    end
  end

  // busy_q: inside a frame; bit_q counts 0 (start) .. 9 (stop).
  logic            busy_q;
  logic [3:0]      bit_q;
  logic [CntW-1:0] cnt_q;
  logic [7:0]      shift_q;
  logic            valid_q, frame_err_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q      <= 1'b0;
      bit_q       <= 4'd0;
      cnt_q       <= '0;
      valid_q     <= 1'b0;
      frame_err_q <= 1'b0;
    end else begin
      valid_q     <= 1'b0;
      frame_err_q <= 1'b0;
      if (!busy_q) begin
        if (!rx_sync_q) begin
          busy_q <= 1'b1;
          bit_q  <= 4'd0;
          cnt_q  <= HalfBit;
        end
      end else if (cnt_q != '0) begin
        cnt_q <= cnt_q - 1'b1;
      end else begin
        cnt_q <= FullBit;
        bit_q <= bit_q + 4'd1;
        if (bit_q == 4'd0) begin
          if (rx_sync_q) busy_q <= 1'b0;  // glitch, not a start bit
        end else if (bit_q == 4'd9) begin
          busy_q      <= 1'b0;
          valid_q     <= rx_sync_q;
          frame_err_q <= !rx_sync_q;
        end
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (busy_q && cnt_q == '0 && bit_q != 4'd0 && bit_q != 4'd9) begin
      shift_q <= {rx_sync_q, shift_q[7:1]};
    end
  end

  assign valid_o     = valid_q;
  assign data_o      = shift_q;
  assign frame_err_o = frame_err_q;
endmodule
