// tvr_uart_bridge: a byte protocol over the UART that drives the core.
//   Host -> board commands (multi-byte fields little endian):
//     'W' 0x57 addr16 data32          AXI4-Lite write          reply: status
//     'R' 0x52 addr16                 AXI4-Lite read           reply: status, data32
//     'V' 0x56 index32 count32 bytes  volume bytes to the flat indices index .. index+count-1
//                                     (tvr_bram_volume: flat = word * P + bank)  reply: status
//     'P' 0x50 count32                read count pixels of the pixel stream, 6 bytes each
//                                     (r, g, b, a, depth lo, depth hi)  reply: pixels, status
//     'I' 0x49                        ping                     reply: status
//     any other byte                  reply 0xEE (lets the host resynchronise)
//   status = 0xA0 | bit 3: a received byte was lost (framing error or overrun) since the last
//   status | bit 2 ('P'): tuser was not set on exactly the first pixel | bits 1:0: AXI resp.
//   Pixels are streamed, not buffered: px_tready_o is high only while the UART can take a
//   pixel, so the core waits on its own pixel stream (the frame runs at the UART's pace).
//   The host may send 'W' and 'V' back to back; it waits for the reply of 'R' and 'P'.
//   Twin: scripts/tvr_host.py (the host side) and the UART model in test_uart_bridge.cpp.
module tvr_uart_bridge (
  input  logic        clk_i,
  input  logic        rst_ni,
  // UART bytes
  input  logic        rx_valid_i,
  input  logic [7:0]  rx_data_i,
  input  logic        rx_err_i,
  output logic        tx_valid_o,
  input  logic        tx_ready_i,
  output logic [7:0]  tx_data_o,
  // AXI4-Lite master to the core's register block
  output logic [11:0] m_axil_awaddr,
  output logic        m_axil_awvalid,
  input  logic        m_axil_awready,
  output logic [31:0] m_axil_wdata,
  output logic [3:0]  m_axil_wstrb,
  output logic        m_axil_wvalid,
  input  logic        m_axil_wready,
  input  logic [1:0]  m_axil_bresp,
  input  logic        m_axil_bvalid,
  output logic        m_axil_bready,
  output logic [11:0] m_axil_araddr,
  output logic        m_axil_arvalid,
  input  logic        m_axil_arready,
  input  logic [31:0] m_axil_rdata,
  input  logic [1:0]  m_axil_rresp,
  input  logic        m_axil_rvalid,
  output logic        m_axil_rready,
  // volume loader
  output logic        vol_wr_valid_o,
  output logic [31:0] vol_wr_index_o,
  output logic [7:0]  vol_wr_data_o,
  // the core's pixel stream
  input  logic        px_tvalid_i,
  output logic        px_tready_o,
  input  logic [47:0] px_tdata_i,
  input  logic        px_tuser_i,
  input  logic        px_tlast_i
);
  localparam logic [7:0] OpWrite = 8'h57, OpRead = 8'h52, OpVolume = 8'h56, OpPixels = 8'h50,
                         OpPing = 8'h49, ReplyBadOp = 8'hEE, StatusBase = 8'hA0;

  typedef enum logic [3:0] {
    StOp, StArgs, StAxiW, StAxiB, StAxiAr, StAxiR, StVolume, StPixels, StEmit
  } state_e;

  state_e state_q, ret_q;     // ret_q: where StEmit goes when its bytes are queued
  logic [7:0]  op_q;
  logic [63:0] arg_q;
  logic [3:0]  arg_n_q;       // argument bytes still to come
  logic [3:0]  arg_i_q;
  logic [31:0] count_q, index_q;
  logic        aw_done_q, w_done_q;
  logic [47:0] emit_q;        // bytes to queue, LSB first
  logic [2:0]  emit_n_q;
  logic        lost_q, sync_err_q, first_px_q;
  logic        rx_pend_q;
  logic [7:0]  rx_byte_q;

  // One-byte holding register: the FSM may be busy for a few cycles when a byte lands.
  logic rx_take;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rx_pend_q <= 1'b0;
      rx_byte_q <= 8'd0;
    end else begin
      if (rx_take) rx_pend_q <= 1'b0;
      if (rx_valid_i) begin
        rx_pend_q <= 1'b1;
        rx_byte_q <= rx_data_i;
      end
    end
  end

  // TX queue, 2 bytes: the transmitter takes a byte per 10 bit times, so a deeper queue
  // would only hold bytes that wait anyway.
  logic [7:0] txq_mem [2];
  logic       txq_wr_q, txq_rd_q;
  logic [1:0] txq_count_q;
  logic       txq_push, txq_pop;
  logic [7:0] txq_in;
  assign txq_pop    = tx_valid_o && tx_ready_i;
  assign tx_valid_o = txq_count_q != 2'd0;
  assign tx_data_o  = txq_mem[txq_rd_q];
  always_ff @(posedge clk_i) begin
    if (txq_push) txq_mem[txq_wr_q] <= txq_in;
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      txq_wr_q    <= '0;
      txq_rd_q    <= '0;
      txq_count_q <= '0;
    end else begin
      if (txq_push) txq_wr_q <= !txq_wr_q;
      if (txq_pop)  txq_rd_q <= !txq_rd_q;
      txq_count_q <= txq_count_q + 2'(txq_push) - 2'(txq_pop);
    end
  end
  assign txq_push = state_q == StEmit && emit_n_q != 3'd0 && txq_count_q != 2'd2;
  assign txq_in   = emit_q[7:0];

  assign rx_take = rx_pend_q && (state_q == StOp || state_q == StArgs || state_q == StVolume);

  logic [7:0] status;
  assign status = StatusBase | {4'd0, lost_q, 3'd0};

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q    <= StOp;
      ret_q      <= StOp;
      op_q       <= 8'd0;
      arg_q      <= '0;
      arg_n_q    <= '0;
      arg_i_q    <= '0;
      count_q    <= '0;
      index_q    <= '0;
      aw_done_q  <= 1'b0;
      w_done_q   <= 1'b0;
      emit_q     <= '0;
      emit_n_q   <= '0;
      lost_q     <= 1'b0;
      sync_err_q <= 1'b0;
      first_px_q <= 1'b0;
    end else begin
      if (rx_err_i || (rx_valid_i && rx_pend_q && !rx_take)) lost_q <= 1'b1;
      unique case (state_q)
        StOp: if (rx_take) begin
          op_q    <= rx_byte_q;
          arg_q   <= '0;
          arg_i_q <= '0;
          ret_q   <= StOp;
          unique case (rx_byte_q)
            OpWrite:  begin arg_n_q <= 4'd6; state_q <= StArgs; end
            OpRead:   begin arg_n_q <= 4'd2; state_q <= StArgs; end
            OpVolume: begin arg_n_q <= 4'd8; state_q <= StArgs; end
            OpPixels: begin arg_n_q <= 4'd4; state_q <= StArgs; end
            OpPing:   begin emit_q <= {40'd0, status}; emit_n_q <= 3'd1; lost_q <= 1'b0;
                            state_q <= StEmit; end
            default:  begin emit_q <= {40'd0, ReplyBadOp}; emit_n_q <= 3'd1; state_q <= StEmit; end
          endcase
        end
        StArgs: if (rx_take) begin
          arg_q[{arg_i_q[2:0], 3'b000} +: 8] <= rx_byte_q;
          arg_i_q <= arg_i_q + 4'd1;
          arg_n_q <= arg_n_q - 4'd1;
          if (arg_n_q == 4'd1) begin
            unique case (op_q)
              OpWrite:  begin aw_done_q <= 1'b0; w_done_q <= 1'b0; state_q <= StAxiW; end
              OpRead:   state_q <= StAxiAr;
              OpVolume: begin
                index_q <= arg_q[31:0];
                count_q <= {rx_byte_q, arg_q[55:32]};
                state_q <= StVolume;
              end
              default:  begin  // OpPixels
                count_q    <= {rx_byte_q, arg_q[23:0]};
                sync_err_q <= 1'b0;
                first_px_q <= 1'b1;
                state_q    <= StPixels;
              end
            endcase
          end
        end
        StAxiW: begin
          if (m_axil_awready) aw_done_q <= 1'b1;
          if (m_axil_wready)  w_done_q  <= 1'b1;
          if ((aw_done_q || m_axil_awready) && (w_done_q || m_axil_wready)) state_q <= StAxiB;
        end
        StAxiB: if (m_axil_bvalid) begin
          emit_q   <= {40'd0, status | {6'd0, m_axil_bresp}};
          emit_n_q <= 3'd1;
          lost_q   <= 1'b0;
          state_q  <= StEmit;
        end
        StAxiAr: if (m_axil_arready) state_q <= StAxiR;
        StAxiR: if (m_axil_rvalid) begin
          emit_q   <= {8'd0, m_axil_rdata, status | {6'd0, m_axil_rresp}};
          emit_n_q <= 3'd5;
          lost_q   <= 1'b0;
          state_q  <= StEmit;
        end
        StVolume: begin
          if (count_q == 32'd0) begin
            emit_q   <= {40'd0, status};
            emit_n_q <= 3'd1;
            lost_q   <= 1'b0;
            state_q  <= StEmit;
          end else if (rx_take) begin
            index_q <= index_q + 32'd1;
            count_q <= count_q - 32'd1;
          end
        end
        StPixels: begin
          if (count_q == 32'd0) begin
            emit_q   <= {40'd0, status | {5'd0, sync_err_q, 2'd0}};
            emit_n_q <= 3'd1;
            lost_q   <= 1'b0;
            state_q  <= StEmit;
          end else if (px_tvalid_i) begin  // px_tready_o is high here
            if (px_tuser_i != first_px_q) sync_err_q <= 1'b1;
            first_px_q <= 1'b0;
            count_q    <= count_q - 32'd1;
            emit_q     <= px_tdata_i;
            emit_n_q   <= 3'd6;
            ret_q      <= StPixels;
            state_q    <= StEmit;
          end
        end
        StEmit: begin
          if (txq_push) begin
            emit_q   <= {8'd0, emit_q[47:8]};
            emit_n_q <= emit_n_q - 3'd1;
          end
          if (emit_n_q == 3'd0 || (txq_push && emit_n_q == 3'd1)) begin
            state_q <= ret_q;
            ret_q   <= StOp;
          end
        end
        default: state_q <= StOp;
      endcase
    end
  end

  // A pixel is taken in StPixels only; its 6 bytes are queued (StEmit) before the next one.
  assign px_tready_o = state_q == StPixels && count_q != 32'd0;

  assign m_axil_awaddr  = arg_q[11:0];
  assign m_axil_awvalid = state_q == StAxiW && !aw_done_q;
  assign m_axil_wdata   = arg_q[47:16];
  assign m_axil_wstrb   = 4'hF;
  assign m_axil_wvalid  = state_q == StAxiW && !w_done_q;
  assign m_axil_bready  = state_q == StAxiB;
  assign m_axil_araddr  = arg_q[11:0];
  assign m_axil_arvalid = state_q == StAxiAr;
  assign m_axil_rready  = state_q == StAxiR;

  assign vol_wr_valid_o = state_q == StVolume && count_q != 32'd0 && rx_take;
  assign vol_wr_index_o = index_q;
  assign vol_wr_data_o  = rx_byte_q;

  logic unused;
  assign unused = ^{arg_q[63:56], arg_q[15:12], px_tlast_i};

  // ---------------------------------------------------------------- properties
  // (rtl/tvr_assert.svh; proven by formal/uart_bridge.sby.) The byte protocol: every command
  // taken gets exactly its reply (W, V, I, a bad op: 1 byte; R: 5; P count: 6 per pixel + 1)
  // and no byte more, before the next command is taken; the TX byte holds until taken. As an
  // AXI4-Lite master: requests hold until taken, one transaction per W or R command.
  `TVR_ASSERT_HOLD(TxHolds, tx_valid_o, tx_ready_i, tx_data_o)
  `TVR_ASSERT(TxQueueConsistent, txq_count_q != 2'd3 && (txq_wr_q ^ txq_rd_q) == (txq_count_q == 2'd1))
  `TVR_ASSERT_HOLD(AwHolds, m_axil_awvalid, m_axil_awready, m_axil_awaddr)
  `TVR_ASSERT_HOLD(WHolds, m_axil_wvalid, m_axil_wready, {m_axil_wdata, m_axil_wstrb})
  `TVR_ASSERT_HOLD(ArHolds, m_axil_arvalid, m_axil_arready, m_axil_araddr)
`ifdef TVR_CHECKS
  // The slave answers only what it was asked (its B after AW and W, its R after AR).
  logic [1:0] fv_aw_open_q, fv_w_open_q, fv_ar_open_q;
  logic       fv_b_fire, fv_r_fire;
  assign fv_b_fire = m_axil_bvalid && m_axil_bready;
  assign fv_r_fire = m_axil_rvalid && m_axil_rready;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fv_aw_open_q <= '0;
      fv_w_open_q  <= '0;
      fv_ar_open_q <= '0;
    end else begin
      fv_aw_open_q <= fv_aw_open_q + 2'(m_axil_awvalid && m_axil_awready) - 2'(fv_b_fire);
      fv_w_open_q  <= fv_w_open_q + 2'(m_axil_wvalid && m_axil_wready) - 2'(fv_b_fire);
      fv_ar_open_q <= fv_ar_open_q + 2'(m_axil_arvalid && m_axil_arready) - 2'(fv_r_fire);
    end
  end
  `TVR_ASSUME(BOnlyAfterWrite, !m_axil_bvalid || (fv_aw_open_q != '0 && fv_w_open_q != '0))
  `TVR_ASSUME(ROnlyAfterRead, !m_axil_rvalid || fv_ar_open_q != '0)
  `TVR_ASSERT(OneWrite, fv_aw_open_q == 2'(state_q == StAxiB || (state_q == StAxiW && aw_done_q)) &&
                        fv_w_open_q == 2'(state_q == StAxiB || (state_q == StAxiW && w_done_q)))
  `TVR_ASSERT(OneRead, fv_ar_open_q == 2'(state_q == StAxiR))

  // Reply bytes the current command still owes: set when its op byte (or, for P, its count)
  // is taken, one less per byte queued.
  logic [39:0] fv_owed_q;
  logic        fv_op_taken, fv_px_args;
  assign fv_op_taken = state_q == StOp && rx_take;
  assign fv_px_args  = state_q == StArgs && rx_take && arg_n_q == 4'd1 && op_q == OpPixels;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) fv_owed_q <= '0;
    else if (fv_op_taken)
      fv_owed_q <= rx_byte_q == OpRead ? 40'd5 : rx_byte_q == OpPixels ? 40'd0 : 40'd1;
    else if (fv_px_args) fv_owed_q <= 40'({rx_byte_q, arg_q[23:0]}) * 40'd6 + 40'd1;
    else fv_owed_q <= fv_owed_q - 40'(txq_push);
  end
  `TVR_ASSERT(NoByteUnowed, !txq_push || fv_owed_q != '0)
  `TVR_ASSERT(ReplyDoneBeforeNext, state_q != StOp || fv_owed_q == '0)
  // What is owed, by state (the induction's invariant).
  logic [39:0] fv_px_owed;
  assign fv_px_owed = 40'(count_q) * 40'd6 + 40'd1;
  `TVR_ASSERT(OwedByState,
              (state_q == StOp) ? (fv_owed_q == '0 && emit_n_q == '0 && ret_q == StOp) :
              (state_q == StArgs) ? (fv_owed_q == (op_q == OpRead ? 40'd5 : op_q == OpPixels ? 40'd0 : 40'd1)) :
              (state_q == StAxiW || state_q == StAxiB || state_q == StVolume) ? fv_owed_q == 40'd1 :
              (state_q == StAxiAr || state_q == StAxiR) ? fv_owed_q == 40'd5 :
              (state_q == StPixels) ? fv_owed_q == fv_px_owed :
              (state_q == StEmit) ? (emit_n_q <= 3'd6 && (ret_q == StOp || ret_q == StPixels) &&
                                     fv_owed_q == 40'(emit_n_q) + (ret_q == StPixels ? fv_px_owed : 40'd0)) :
              1'b0)
  `TVR_ASSERT(ReturnToOp, state_q == StEmit || ret_q == StOp)
  `TVR_ASSERT(OpsKnown, state_q != StArgs || op_q == OpWrite || op_q == OpRead ||
                        op_q == OpVolume || op_q == OpPixels)
  `TVR_ASSERT(ArgsInRange, state_q != StArgs || (arg_n_q != 4'd0 && 32'(arg_n_q) + 32'(arg_i_q) ==
                           (op_q == OpWrite ? 6 : op_q == OpRead ? 2 : op_q == OpVolume ? 8 : 4)))
  `TVR_COVER(ReadAnswered, state_q == StEmit && emit_n_q == 3'd1 && op_q == OpRead && txq_push)
  `TVR_COVER(TwoPixels, state_q == StPixels && count_q == 32'd0 && op_q == OpPixels &&
                        $past(state_q) == StEmit && fv_owed_q == 40'd1 && arg_q[7:0] == 8'd2)
`endif
endmodule
