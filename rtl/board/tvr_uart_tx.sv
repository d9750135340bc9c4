// tvr_uart_tx: 8N1 UART transmitter.
//   in : bytes, valid/ready (ready while idle; a byte is taken and sent as start, 8 data bits
//        LSB first, stop).
//   ClksPerBit = clock frequency / baud rate.
//   Twin: the byte-level UART model in tests/rtl/test_uart_bridge.cpp and scripts/tvr_host.py.
module tvr_uart_tx #(
  parameter int unsigned ClksPerBit = 16
) (
  input  logic       clk_i,
  input  logic       rst_ni,
  input  logic       valid_i,
  output logic       ready_o,
  input  logic [7:0] data_i,
  output logic       tx_o       // serial line, idle high
);
  localparam int unsigned CntW = $clog2(ClksPerBit + 1);
  localparam logic [CntW-1:0] FullBit = CntW'(ClksPerBit - 1);

  logic            busy_q;
  logic [3:0]      bit_q;      // bits left to send after the current one
  logic [CntW-1:0] cnt_q;
  logic [8:0]      shift_q;    // {stop, data}; bit 0 of the frame is on the line
  logic            tx_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      busy_q  <= 1'b0;
      bit_q   <= 4'd0;
      cnt_q   <= '0;
      shift_q <= 9'h1FF;
      tx_q    <= 1'b1;
    end else if (!busy_q) begin
      if (valid_i) begin
        busy_q  <= 1'b1;
        bit_q   <= 4'd9;
        cnt_q   <= FullBit;
        shift_q <= {1'b1, data_i};
        tx_q    <= 1'b0;  // start bit
      end
    end else if (cnt_q != '0) begin
      cnt_q <= cnt_q - 1'b1;
    end else if (bit_q == 4'd0) begin
      busy_q <= 1'b0;    // stop bit done
    end else begin
      cnt_q   <= FullBit;
      bit_q   <= bit_q - 4'd1;
      tx_q    <= shift_q[0];
      shift_q <= {1'b1, shift_q[8:1]};
    end
  end

  assign ready_o = !busy_q;
  assign tx_o    = tx_q;
endmodule
