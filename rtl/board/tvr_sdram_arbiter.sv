// tvr_sdram_arbiter: Clients request ports (tvr_sdram_ctrl's interface each) onto one
//   tvr_sdram_ctrl, fixed priority (client 0 first: e.g. the video line reads, then the
//   brick cache, then frame buffer writes).
//   The client granted is chosen a cycle ahead from the registered valids, so req_ready_o[c]
//   never depends on the same cycle's valids. A granted request goes to the controller as is;
//   its owner joins a write queue or a read queue with its length. The controller's
//   wdata_ready and rdata words come in request order, so each is routed to the head of its
//   queue, which leaves after 8 x (len + 1) words. Queues of 2 (the controller holds one
//   request and finishes the data of the one before).
//   Twin: the three-client bench in tests/rtl/test_sdram.cpp.
module tvr_sdram_arbiter #(
  parameter int unsigned Clients = 3,
  parameter int unsigned LenW    = 6,
  localparam int unsigned CW     = (Clients > 1) ? $clog2(Clients) : 1
) (
  input  logic                    clk_i,
  input  logic                    rst_ni,
  // clients
  input  logic [Clients-1:0]      req_valid_i,
  output logic [Clients-1:0]      req_ready_o,
  input  logic [Clients-1:0]      req_write_i,
  input  logic [Clients*21-1:0]   req_addr_i,
  input  logic [Clients*LenW-1:0] req_len_i,
  input  logic [Clients*16-1:0]   wdata_i,
  input  logic [Clients*2-1:0]    wmask_i,
  output logic [Clients-1:0]      wdata_ready_o,
  output logic [Clients-1:0]      rdata_valid_o,
  output logic [15:0]             rdata_o,
  // tvr_sdram_ctrl
  output logic                    sd_req_valid_o,
  input  logic                    sd_req_ready_i,
  output logic                    sd_req_write_o,
  output logic [20:0]             sd_req_addr_o,
  output logic [LenW-1:0]         sd_req_len_o,
  output logic [15:0]             sd_wdata_o,
  output logic [1:0]              sd_wmask_o,
  input  logic                    sd_wdata_ready_i,
  input  logic                    sd_rdata_valid_i,
  input  logic [15:0]             sd_rdata_i
);
  localparam int unsigned BeatW = LenW + 3;   // words of a request - 1

  // Owner queues (2 entries each): {client, words - 1}.
  logic [CW-1:0]    wq_owner_q [2], rq_owner_q [2];
  logic [BeatW-1:0] wq_len_q [2], rq_len_q [2];
  logic [1:0]       wq_cnt_q, rq_cnt_q;
  logic [BeatW-1:0] wbeat_q, rbeat_q;
  logic             wq_full, rq_full, wq_pop, rq_pop, wq_push, rq_push;

  // Grant, a cycle ahead: the lowest valid client (none: sel_valid_q = 0).
  logic [CW-1:0] sel_q;
  logic          sel_valid_q;
  logic          take;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sel_q <= '0;
      sel_valid_q <= 1'b0;
    end else begin
      sel_valid_q <= 1'b0;
      for (int c = Clients - 1; c >= 0; c--)
        if (req_valid_i[c] && !(take && sel_q == CW'(c))) begin
          sel_q <= CW'(c);
          sel_valid_q <= 1'b1;
        end
    end
  end

  assign sd_req_valid_o = sel_valid_q && req_valid_i[sel_q] && !wq_full && !rq_full;
  assign sd_req_write_o = req_write_i[sel_q];
  assign sd_req_addr_o  = req_addr_i[sel_q*21 +: 21];
  assign sd_req_len_o   = req_len_i[sel_q*LenW +: LenW];
  assign take           = sd_req_valid_o && sd_req_ready_i;
  always_comb begin
    req_ready_o = '0;
    if (sel_valid_q && sd_req_ready_i && !wq_full && !rq_full) req_ready_o[sel_q] = 1'b1;
  end

  assign wq_full = wq_cnt_q == 2'd2;
  assign rq_full = rq_cnt_q == 2'd2;
  assign wq_push = take && sd_req_write_o;
  assign rq_push = take && !sd_req_write_o;
  assign wq_pop  = sd_wdata_ready_i && wbeat_q == wq_len_q[0];
  assign rq_pop  = sd_rdata_valid_i && rbeat_q == rq_len_q[0];

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      wq_cnt_q <= '0;
      rq_cnt_q <= '0;
      wbeat_q <= '0;
      rbeat_q <= '0;
    end else begin
      wq_cnt_q <= wq_cnt_q + {1'b0, wq_push} - {1'b0, wq_pop};
      rq_cnt_q <= rq_cnt_q + {1'b0, rq_push} - {1'b0, rq_pop};
      if (sd_wdata_ready_i) wbeat_q <= wq_pop ? '0 : wbeat_q + 1'b1;
      if (sd_rdata_valid_i) rbeat_q <= rq_pop ? '0 : rbeat_q + 1'b1;
    end
  end
  // Entry 0 is the head; a push lands behind what stays.
  logic [BeatW-1:0] push_len;
  assign push_len = {sd_req_len_o, 3'b111};
  always_ff @(posedge clk_i) begin
    if (wq_pop) begin
      wq_owner_q[0] <= wq_owner_q[1];
      wq_len_q[0] <= wq_len_q[1];
    end
    if (wq_push) begin
      if (wq_cnt_q - {1'b0, wq_pop} == 2'd0) begin
        wq_owner_q[0] <= sel_q;
        wq_len_q[0] <= push_len;
      end else begin
        wq_owner_q[1] <= sel_q;
        wq_len_q[1] <= push_len;
      end
    end
    if (rq_pop) begin
      rq_owner_q[0] <= rq_owner_q[1];
      rq_len_q[0] <= rq_len_q[1];
    end
    if (rq_push) begin
      if (rq_cnt_q - {1'b0, rq_pop} == 2'd0) begin
        rq_owner_q[0] <= sel_q;
        rq_len_q[0] <= push_len;
      end else begin
        rq_owner_q[1] <= sel_q;
        rq_len_q[1] <= push_len;
      end
    end
  end

  // Data to and from the heads.
  assign sd_wdata_o = wdata_i[wq_owner_q[0]*16 +: 16];
  assign sd_wmask_o = wmask_i[wq_owner_q[0]*2 +: 2];
  always_comb begin
    wdata_ready_o = '0;
    rdata_valid_o = '0;
    if (sd_wdata_ready_i) wdata_ready_o[wq_owner_q[0]] = 1'b1;
    if (sd_rdata_valid_i) rdata_valid_o[rq_owner_q[0]] = 1'b1;
  end
  assign rdata_o = sd_rdata_i;
endmodule
