// tvr_mem_arbiter: shares the P volume-memory banks between the core's memory clients.
//   Clients x Banks request ports (client c, bank p at index c*Banks + p), fixed priority per
//   bank: the lowest client index that requests wins. Each bank keeps a FIFO of the client ids
//   it has sent, so the in-order responses of that bank go back to the client that asked; a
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
  parameter int unsigned Depth   = 16   // requests in flight per bank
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
  localparam int unsigned PtrW = Depth > 1 ? $clog2(Depth) : 1;
  localparam int unsigned CntW = $clog2(Depth + 1);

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

    // Id FIFO.
    logic [IdW-1:0]  ids_q [Depth];
    logic [PtrW-1:0] wr_ptr_q, rd_ptr_q;
    logic [CntW-1:0] count_q;
    logic            full, push, pop;
    assign full = count_q == CntW'(Depth);
    assign push = mem_req_valid_o[p] && mem_req_ready_i[p];
    assign pop  = mem_rsp_valid_i[p];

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
      assign cl_rsp_valid_o[c*Banks + p] = pop && ids_q[rd_ptr_q] == IdW'(c);
    end

    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) begin
        wr_ptr_q <= '0;
        rd_ptr_q <= '0;
        count_q  <= '0;
      end else begin
        if (push) wr_ptr_q <= 32'(wr_ptr_q) == Depth - 1 ? '0 : wr_ptr_q + PtrW'(1);
        if (pop)  rd_ptr_q <= 32'(rd_ptr_q) == Depth - 1 ? '0 : rd_ptr_q + PtrW'(1);
        if (push && !pop) count_q <= count_q + CntW'(1);
        else if (pop && !push) count_q <= count_q - CntW'(1);
      end
    end
    always_ff @(posedge clk_i) begin
      if (push) ids_q[wr_ptr_q] <= sel_id;
    end
  end

endmodule
