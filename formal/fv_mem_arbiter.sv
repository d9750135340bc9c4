// fv_mem_arbiter: proof harness of tvr_mem_arbiter (formal/mem_arbiter.sby), 2 clients, 1 bank,
//   id FIFO of 3. Assumed: each client keeps its request (valid, address) until it is taken,
//   and the memory answers in order, only what it was asked. Checked from the ports: the
//   memory port holds a stalled request; a client is told ready only with its own address at
//   the port; no request while draining unless it was already stalled; and every response goes
//   to exactly the client whose request it answers (a queue of client ids kept here, in the
//   order the memory took the requests).
module fv_mem_arbiter (
  input logic       clk_i,
  input logic       rst_ni,
  input logic [1:0] cl_req_valid_i,
  input logic [7:0] cl_req_addr_i,
  input logic       mem_req_ready_i,
  input logic       mem_rsp_valid_i,
  input logic [7:0] mem_rsp_data_i,
  input logic       drain_i
);
  localparam int unsigned Depth = 3;
  logic [1:0] cl_req_ready, cl_rsp_valid;
  logic [7:0] cl_rsp_data;
  logic       mem_req_valid, holding, idle, fault_id;
  logic [3:0] mem_req_addr;

  tvr_mem_arbiter #(.Clients(2), .Banks(1), .AddrW(4), .Depth(Depth)) u_dut (
    .clk_i, .rst_ni,
    .cl_req_valid_i, .cl_req_ready_o(cl_req_ready), .cl_req_addr_i,
    .cl_rsp_valid_o(cl_rsp_valid), .cl_rsp_data_o(cl_rsp_data),
    .mem_req_valid_o(mem_req_valid), .mem_req_ready_i, .mem_req_addr_o(mem_req_addr),
    .mem_rsp_valid_i, .mem_rsp_data_i,
    .drain_i, .holding_o(holding), .idle_o(idle), .fault_id_o(fault_id)
  );

  `TVR_FV_RESET
  for (genvar c = 0; c < 2; c++) begin : g_cl
    `TVR_ASSUME_HOLD(ClientHold, cl_req_valid_i[c], cl_req_ready[c], cl_req_addr_i[c*4 +: 4])
    // A client whose request is taken has it at the memory port, which takes it.
    `TVR_ASSERT(TakenIsAtPort, !(cl_req_ready[c] && cl_req_valid_i[c]) ||
                (cl_req_valid_i[c] && mem_req_valid && mem_req_ready_i && mem_req_addr == cl_req_addr_i[c*4 +: 4]))
  end
  `TVR_ASSERT_HOLD(MemReqHold, mem_req_valid, mem_req_ready_i, mem_req_addr)
  logic [1:0] cl_fire;
  assign cl_fire = cl_req_ready & cl_req_valid_i;
  `TVR_ASSERT(MemTakesOneClient, (mem_req_valid && mem_req_ready_i) ? (cl_fire == 2'b01 || cl_fire == 2'b10)
                                                                    : cl_fire == 2'b00)

  // The memory: in order, one answer per request taken (at most Depth + 1 in flight here).
  logic [2:0] mem_out_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) mem_out_q <= '0;
    else mem_out_q <= mem_out_q + 3'(mem_req_valid && mem_req_ready_i) - 3'(mem_rsp_valid_i);
  end
  `TVR_ASSUME(MemAnswersOnlyAsked, !mem_rsp_valid_i || mem_out_q != 3'd0)

  // The order of the clients whose requests the memory took.
  logic [1:0] q_id_q [Depth];  // client of entry i (0 oldest); bit 1 marks it valid
  logic [2:0] q_n_q;
  logic       taken_id;
  assign taken_id = cl_fire[1];
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      q_n_q <= '0;
      for (int i = 0; i < Depth; i++) q_id_q[i] <= '0;
    end else begin
      logic [1:0] nq [Depth];
      logic [2:0] n;
      for (int i = 0; i < Depth; i++) nq[i] = q_id_q[i];
      n = q_n_q;
      if (mem_rsp_valid_i && n != 3'd0) begin
        for (int i = 0; i < Depth - 1; i++) nq[i] = nq[i + 1];
        nq[Depth-1] = '0;
        n = n - 3'd1;
      end
      if (mem_req_valid && mem_req_ready_i && 32'(n) < Depth) begin
        nq[n] = {1'b1, taken_id};
        n = n + 3'd1;
      end
      for (int i = 0; i < Depth; i++) q_id_q[i] <= nq[i];
      q_n_q <= n;
    end
  end
  `TVR_ASSERT(InFlightMatch, mem_out_q == q_n_q)
  `TVR_ASSERT(RspToItsClient, !mem_rsp_valid_i ||
              cl_rsp_valid == (q_id_q[0][0] ? 2'b10 : 2'b01))
  `TVR_ASSERT(RspData, cl_rsp_data == mem_rsp_data_i)
  `TVR_ASSERT(NoFault, !fault_id)
  `TVR_ASSERT(IdleMeansNone, !idle || (q_n_q == 3'd0 && !holding))
  `TVR_ASSERT(NoNewWhileDraining, !(drain_i && mem_req_valid) || holding)

  `TVR_COVER(FullInFlight, q_n_q == 3'(Depth))
  `TVR_COVER(BothClientsAnswered, cl_rsp_valid[0] && $past(cl_rsp_valid[1]))
  `TVR_COVER(DrainedIdle, drain_i && $past(!idle) && idle)

  logic unused;
  assign unused = ^{cl_rsp_data};
endmodule
