// tvr_ram_1r1w: a block RAM of Depth words of Width bits, one write port and one read port,
//   the read registered (synchronous, 1 cycle) and held while re_i is low. A read of the
//   address written in the same cycle returns either word: the callers never do it.
//   The one place where the core's line buffers, base-plane banks and tables infer RAM.
//   No ref twin: storage.
module tvr_ram_1r1w #(
  parameter int unsigned Depth = 512,
  parameter int unsigned Width = 8,
  parameter int unsigned AddrW = $clog2(Depth)   // >= clog2(Depth); addresses >= Depth unused
) (
  input  logic             clk_i,
  input  logic             we_i,
  input  logic [AddrW-1:0] waddr_i,
  input  logic [Width-1:0] wdata_i,
  input  logic             re_i,
  input  logic [AddrW-1:0] raddr_i,
  output logic [Width-1:0] rdata_o
);
  (* no_rw_check *)
  logic [Width-1:0] mem_q [Depth];

  always_ff @(posedge clk_i) begin
    if (we_i) mem_q[waddr_i] <= wdata_i;
    if (re_i) rdata_o <= mem_q[raddr_i];
  end
endmodule
