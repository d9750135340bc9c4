// tvr_mem_arbiter: shares the P volume-memory banks between the core's memory clients.
//   Clients x Banks request ports (client c, bank p at index c*Banks + p), fixed priority per
//   bank: the lowest client index that requests wins. Each bank keeps a FIFO of the client ids
//   it has sent (tvr_fifo_ram: block RAM, Depth ids), so the in-order responses of that bank go back to the client that asked; a
//   bank's ready is low while its id FIFO is full. Requests and responses pass without a
//   register (no added latency). Response data is broadcast; rsp_valid selects the client.
//   While a bank's request waits for mem_req_ready the grant is held, so the address at the
//   memory port stays stable until it is accepted.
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
  input  logic [Banks*8-1:0]     mem_rsp_data_i
);

  localparam int unsigned IdW  = Clients > 1 ? $clog2(Clients) : 1;

  assign cl_rsp_data_o = mem_rsp_data_i;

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
    assign pop  = mem_rsp_valid_i[p];
    tvr_fifo_ram #(.Depth(Depth), .Width(IdW)) u_ids (
      .clk_i, .rst_ni,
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
    logic ids_unused;  // ready is !full; a response always finds its id (valid)
    assign ids_unused = ^{ids_ready, ids_valid, ids_count, ids_empty};

    assign mem_req_valid_o[p] = (any_req || hold_q) && !full;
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
      assign cl_req_ready_o[c*Banks + p] = (hold_q ? hold_id_q == IdW'(c) : !higher_req[c]) &&
                                           mem_req_ready_i[p] && !full;
      assign cl_rsp_valid_o[c*Banks + p] = pop && head_id == IdW'(c);
    end

  end

endmodule
