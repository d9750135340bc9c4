// tvr_brick_cache: an on-chip cache of volume bricks (B^3 voxels, stored contiguously in
//   SDRAM, x fastest) for the core's P memory banks, filled by one tvr_sdram_ctrl request per
//   brick. Inside, each line keeps the core's skewed layout: voxel (x, y, z) of a brick lives in
//   bank (x + y + z) mod P at word (x >> log2 P) + (B/P) y + (B^2/P) z, so the P lanes, which
//   always ask for P distinct banks, read a line in parallel.
//   in : per bank p: req_valid/ready, req_brick (brick number), req_word (word in the line,
//        as above; the voxel is in bank p); out: rsp_valid, rsp_data, in request order, one
//        cycle after a hit, no back-pressure (the core bounds what it has outstanding)
//   Lines: 2^IndexW, direct mapped on the brick number folded by XOR into IndexW bits (so the
//   bricks a ray meets along any axis, numbered x fastest, fall on different lines), tag =
//   the brick number.
//   A bank's request waits in its slot until its brick is in the cache: a slot that hits
//   answers and takes the next request in the same cycle (1 per cycle per bank); a miss
//   fetches the brick of the lowest missing bank (one read request of B^3 / 16 bursts at
//   fill_base_i + brick * B^3 / 16, B^3 <= 1024), invalidating its line at once and
//   validating it when the last word is written; slots that hit keep being served meanwhile,
//   and the bank a fill was for is served before the next fill can evict its line.
//   invalidate_i forgets every line (after the volume in SDRAM changes).
//   Twin: the plain-memory bench in tests/rtl/test_brick_cache.cpp.
module tvr_brick_cache #(
  parameter int unsigned Lanes     = 4,    // P: 2, 4, 8 (B must be a multiple of P)
  parameter int unsigned BrickLog2 = 3,    // B = 8
  parameter int unsigned IndexW    = 5,    // 32 lines
  parameter int unsigned BrickW    = 15,   // brick numbers: up to 32^3 bricks (256^3 voxels)
  localparam int unsigned LaneW    = $clog2(Lanes),
  localparam int unsigned WordW    = 3 * BrickLog2 - LaneW,   // words per line and bank
  localparam int unsigned Bursts   = (1 << (3 * BrickLog2)) / 16
) (
  input  logic                     clk_i,
  input  logic                     rst_ni,
  input  logic                     invalidate_i,
  input  logic [20:0]              fill_base_i,    // SDRAM burst address of brick 0
  // core side, per bank
  input  logic [Lanes-1:0]         req_valid_i,
  output logic [Lanes-1:0]         req_ready_o,
  input  logic [Lanes*BrickW-1:0]  req_brick_i,
  input  logic [Lanes*WordW-1:0]   req_word_i,
  output logic [Lanes-1:0]         rsp_valid_o,
  output logic [Lanes*8-1:0]       rsp_data_o,
  // tvr_sdram_ctrl side (reads only)
  output logic                     sd_req_valid_o,
  input  logic                     sd_req_ready_i,
  output logic [20:0]              sd_req_addr_o,
  output logic [5:0]               sd_req_len_o,
  input  logic                     sd_rdata_valid_i,
  input  logic [15:0]              sd_rdata_i,
  output logic                     fill_o          // one cycle per brick fetched (a miss)
);
  localparam int unsigned Lines = 1 << IndexW;
  localparam int unsigned LinW  = 3 * BrickLog2;          // voxel index in a brick
  localparam int unsigned CntW  = LinW - 1;               // 16-bit words per brick

  // The line of a brick: its number's IndexW-bit pieces XORed.
  function automatic logic [IndexW-1:0] line_of(input logic [BrickW-1:0] brick);
    line_of = '0;
    for (int i = 0; i < BrickW; i = i + IndexW) line_of = line_of ^ IndexW'(brick >> i);
  endfunction

  // ---- tags ----
  logic [BrickW-1:0] tag_q [Lines];
  logic [Lines-1:0]  tag_valid_q;

  // ---- slots: one waiting request per bank ----
  logic [Lanes-1:0] slot_valid_q, hit;
  logic [BrickW-1:0] slot_brick_q [Lanes];
  logic [WordW-1:0]  slot_word_q [Lanes];
  always_comb begin
    for (int p = 0; p < Lanes; p++) begin
      hit[p] = slot_valid_q[p] && tag_valid_q[line_of(slot_brick_q[p])] &&
               tag_q[line_of(slot_brick_q[p])] == slot_brick_q[p];
    end
  end
  assign req_ready_o = ~slot_valid_q | hit;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) slot_valid_q <= '0;
    else for (int p = 0; p < Lanes; p++)
      if (req_ready_o[p]) slot_valid_q[p] <= req_valid_i[p];
  end
  always_ff @(posedge clk_i) begin
    for (int p = 0; p < Lanes; p++)
      if (req_ready_o[p] && req_valid_i[p]) begin
        slot_brick_q[p] <= req_brick_i[p*BrickW +: BrickW];
        slot_word_q[p]  <= req_word_i[p*WordW +: WordW];
      end
  end

  // ---- fill: the brick of the lowest missing bank ----
  typedef enum logic [1:0] { FlIdle, FlReq, FlData, FlSettle } fill_e;
  fill_e             fl_state_q;
  logic [BrickW-1:0] fl_brick_q;
  logic [CntW-1:0]   fl_cnt_q;
  logic              miss_any, miss_q;
  logic [BrickW-1:0] miss_brick, miss_brick_q;
  logic [20:0]       sd_addr_q;
  always_comb begin
    miss_any = 1'b0;
    miss_brick = '0;
    for (int p = Lanes - 1; p >= 0; p--)
      if (slot_valid_q[p] && !hit[p]) begin
        miss_any = 1'b1;
        miss_brick = slot_brick_q[p];
      end
  end
  // The miss is registered (a fill starts a cycle later; a missing slot waits for it anyway,
  // and no fill ends in that cycle), so the tag compare does not reach the fill logic.
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) miss_q <= 1'b0;
    else         miss_q <= miss_any;
  end
  always_ff @(posedge clk_i) miss_brick_q <= miss_brick;

  assign sd_req_valid_o = fl_state_q == FlReq;
  assign sd_req_addr_o  = sd_addr_q;
  assign sd_req_len_o   = 6'(Bursts - 1);
  assign fill_o         = fl_state_q == FlIdle && miss_q && !invalidate_i;

  logic fill_done;
  assign fill_done = fl_state_q == FlData && sd_rdata_valid_i && fl_cnt_q == '1;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      fl_state_q <= FlIdle;
      fl_cnt_q <= '0;
      tag_valid_q <= '0;
    end else begin
      unique case (fl_state_q)
        FlIdle: if (fill_o) fl_state_q <= FlReq;
        FlReq:  if (sd_req_ready_i) fl_state_q <= FlData;
        FlData: if (sd_rdata_valid_i) begin
          fl_cnt_q <= fl_cnt_q + 1'b1;
          if (fill_done) fl_state_q <= FlSettle;
        end
        default: fl_state_q <= FlIdle;   // FlSettle: the filled bank's slot is served first
      endcase
      if (fill_o) tag_valid_q[line_of(miss_brick_q)] <= 1'b0;
      if (fill_done) tag_valid_q[line_of(fl_brick_q)] <= 1'b1;
      if (invalidate_i) tag_valid_q <= '0;
    end
  end
  always_ff @(posedge clk_i) begin
    if (fill_o) begin
      fl_brick_q <= miss_brick_q;
      sd_addr_q  <= fill_base_i + 21'(miss_brick_q) * 21'(Bursts);
    end
    if (fill_done) tag_q[line_of(fl_brick_q)] <= fl_brick_q;
  end

  // The two voxels of a 16-bit word: linear indices 2k and 2k + 1 (low byte first), x fastest.
  logic [BrickLog2-1:0] x0, y0, z0, x1;
  logic [LaneW-1:0] bank0, bank1;
  logic [WordW-1:0] word0, word1;
  assign {z0, y0, x0} = {fl_cnt_q, 1'b0};
  assign x1 = {x0[BrickLog2-1:1], 1'b1}; // the next voxel along x: same y, z (B is even)
  assign bank0 = LaneW'(32'(x0) + 32'(y0) + 32'(z0));
  assign bank1 = LaneW'(32'(x1) + 32'(y0) + 32'(z0));
  assign word0 = WordW'({z0, y0, x0} >> LaneW);
  assign word1 = WordW'({z0, y0, x1} >> LaneW);

  // ---- data: one RAM per bank, Lines x B^3/P bytes ----
  for (genvar p = 0; p < Lanes; p++) begin : g_bank
    logic [7:0] ram_q [Lines << WordW];
    logic [7:0] rd_q;
    logic       we0, we1;
    assign we0 = fl_state_q == FlData && sd_rdata_valid_i && bank0 == LaneW'(p);
    assign we1 = fl_state_q == FlData && sd_rdata_valid_i && bank1 == LaneW'(p);
    always_ff @(posedge clk_i) begin
      if (we0 || we1)
        ram_q[{line_of(fl_brick_q), we0 ? word0 : word1}] <= we0 ? sd_rdata_i[7:0] : sd_rdata_i[15:8];
      rd_q <= ram_q[{line_of(slot_brick_q[p]), slot_word_q[p]}];
    end
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) rsp_valid_o[p] <= 1'b0;
      else         rsp_valid_o[p] <= hit[p];
    end
    assign rsp_data_o[p*8 +: 8] = rd_q;
  end
endmodule
