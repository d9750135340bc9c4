// tvr_mem_arbiter: shares the P volume-memory banks between the core's memory clients.
//   Clients x Banks request ports (client c, bank p at index c*Banks + p), fixed priority per
//   bank: the lowest client index that requests wins. Each bank keeps a FIFO of the client ids
//   it has sent (tvr_fifo_ram: block RAM, Depth ids), so the in-order responses of that bank go back to the client that asked; a
//   bank's ready is low while its id FIFO is full. Requests and responses pass without a
//   register (no added latency). Response data is broadcast; rsp_valid selects the client.
//   While a bank's request waits for mem_req_ready the grant is held, so the address at the
//   memory port stays stable until it is accepted.
//   drain_i (an abort): no new grants; a held request still waits to be accepted, and the
//   responses still in flight still pop their ids. holding_o: a bank holds a request;
//   idle_o: no bank holds a request or an id.
//   A response that finds its bank's id FIFO empty (a memory answering a request nobody made)
//   goes to no client and raises fault_id_o for that cycle (an assertion in simulation).
//   Twin in ref/: none (the reference reads memory directly); the testbench checks it through
//   whole frames (tests/image) under random latency and stalls.
module tvr_mem_arbiter #(
  parameter int unsigned Clients = 3,
  parameter int unsigned Banks   = 4,
  parameter int unsigned AddrW   = 24,
  parameter int unsigned Depth   = 16   // requests in flight per bank (>= 2)
) (
  input  logic clk_i,
  input  logic rst_ni,
  // clients
  input  logic [Clients*Banks-1:0]       cl_req_valid_i,
  output logic [Clients*Banks-1:0]       cl_req_ready_o,
  input  logic [Clients*Banks*AddrW-1:0] cl_req_addr_i,
  output logic [Clients*Banks-1:0]       cl_rsp_valid_o,
  output logic [Banks*8-1:0]             cl_rsp_data_o,
  // memory banks
  output logic [Banks-1:0]       mem_req_valid_o,
  input  logic [Banks-1:0]       mem_req_ready_i,
  output logic [Banks*AddrW-1:0] mem_req_addr_o,
  input  logic [Banks-1:0]       mem_rsp_valid_i,
  input  logic [Banks*8-1:0]     mem_rsp_data_i,
  // abort
  input  logic drain_i,
  output logic holding_o,
  output logic idle_o,
  output logic fault_id_o
);

  localparam int unsigned IdW  = Clients > 1 ? $clog2(Clients) : 1;

  assign cl_rsp_data_o = mem_rsp_data_i;

  logic [Banks-1:0] bank_idle, bank_hold, bank_fault;
  assign holding_o  = |bank_hold;
  assign idle_o     = &bank_idle;
  assign fault_id_o = |bank_fault;

  for (genvar p = 0; p < Banks; p++) begin : g_bank
    // Grant: the first requesting client.
    logic [IdW-1:0] grant_id;
    logic           any_req;
    logic [Clients-1:0] req;         // client c requests this bank
    logic [Clients-1:0] higher_req;  // some client of lower index requests
    for (genvar c = 0; c < Clients; c++) begin : g_req
      assign req[c] = cl_req_valid_i[c*Banks + p];
      assign higher_req[c] = |(req & ((Clients'(1) << c) - Clients'(1)));
    end
    always_comb begin
      grant_id = '0;
      any_req  = 1'b0;
      for (int c = Clients - 1; c >= 0; c--) begin
        if (cl_req_valid_i[c*Banks + p]) begin
          grant_id = IdW'(c);
          any_req  = 1'b1;
        end
      end
    end

    logic           hold_q;
    logic [IdW-1:0] hold_id_q, sel_id;

    // Id FIFO: block RAM with a registered head (tvr_fifo_ram), deep enough for the clients'
    // requests in flight; a response pops its id.
    logic [IdW-1:0] head_id;
    logic           full, push, pop, ids_ready, ids_valid, ids_empty;
    logic [$clog2(Depth+1)-1:0] ids_count;
    assign push = mem_req_valid_o[p] && mem_req_ready_i[p];
    assign pop  = mem_rsp_valid_i[p] && !ids_empty;
    tvr_fifo_ram #(.Depth(Depth), .Width(IdW)) u_ids (
      .clk_i, .rst_ni, .clear_i (1'b0),
      .in_valid_i  (push),
      .in_ready_o  (ids_ready),
      .in_data_i   (sel_id),
      .out_valid_o (ids_valid),
      .out_ready_i (pop),
      .out_data_o  (head_id),
      .count_o     (ids_count),
      .full_o      (full),
      .empty_o     (ids_empty)
    );
    logic ids_unused;  // ready is !full; valid is !empty
    assign ids_unused = ^{ids_ready, ids_valid, ids_count};
    assign bank_fault[p] = mem_rsp_valid_i[p] && ids_empty;
    assign bank_hold[p]  = hold_q;
    assign bank_idle[p]  = ids_empty && !hold_q;
    `TVR_ASSERT(RspHasId, !bank_fault[p])

    assign mem_req_valid_o[p] = ((any_req && !drain_i) || hold_q) && !full;
    assign mem_req_addr_o[p*AddrW +: AddrW] = cl_req_addr_i[(32'(sel_id)*Banks + p)*AddrW +: AddrW];

    // Grant held while the memory stalls a request.
    assign sel_id = hold_q ? hold_id_q : grant_id;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        hold_q    <= 1'b0;
        hold_id_q <= '0;
      end else begin
        hold_q    <= mem_req_valid_o[p] && !mem_req_ready_i[p];
        hold_id_q <= sel_id;
      end
    end

    for (genvar c = 0; c < Clients; c++) begin : g_client
      assign cl_req_ready_o[c*Banks + p] = (hold_q ? hold_id_q == IdW'(c) : !higher_req[c] && !drain_i) &&
                                           mem_req_ready_i[p] && !full;
      assign cl_rsp_valid_o[c*Banks + p] = pop && head_id == IdW'(c);
    end

  end

endmodule
