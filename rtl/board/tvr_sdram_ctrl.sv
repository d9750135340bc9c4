// tvr_sdram_ctrl: controller for one 16-bit SDR SDRAM (IS42S16160-class, 32 MB: 4 banks x 8192
//   rows x 512 columns), bursts of 8 words, an open row per bank kept until a conflict or a
//   refresh.
//   in : requests, valid/ready: req_write_i, req_addr_i (in bursts of 8 words = 16 bytes:
//        {row[12:0], bank[1:0], column[8:3]}, so consecutive bursts run along a row, then on
//        into the next bank), req_len_i (bursts - 1); one request at a time (ready while none
//        is in progress)
//   in : write data: wdata_i / wmask_i (1 = write the byte), one word taken in every cycle
//        wdata_ready_o is high (8 per burst, in address order); the writer has them ready when
//        it makes the request
//   out: read data: rdata_valid_o, rdata_o, in address order, no back-pressure
//   out: the chip's pins, all registered (cke high); dq_oe_o enables the DQ drivers
//   Timing: every parameter in ps (the chip's data sheet, tb/sdram_model.h), turned into
//   cycles of ClkPeriodPs rounded up. Init: PowerUpPs of NOPs, PRECHARGE ALL, InitRefreshes
//   AUTO REFRESH, MODE REGISTER SET (burst 8, sequential, CAS latency CasLatency), as the data
//   sheet orders it. Refresh: a timer adds one owed refresh every RefreshIntervalPs (below
//   64 ms / 8192); owed refreshes go first at the next command slot: PRECHARGE ALL when a row
//   is open, then AUTO REFRESH. Column commands of one row follow each other every 8 cycles
//   (2 bytes per cycle); a READ's words reach rdata_o CasLatency + 1 cycles after the command
//   is on the pins, one per cycle; a WRITE waits until the last read word has left the bus plus one idle cycle.
//   Twin: tvr_tb::SdramModel (tb/sdram_model.h) checks it at the pins.
module tvr_sdram_ctrl #(
  parameter int unsigned ClkPeriodPs   = 10000,   // 100 MHz
  parameter int unsigned CasLatency    = 2,       // 2 (tCK >= 10 ns) or 3 (tCK >= 7.5 ns)
  parameter int unsigned TrcdPs        = 21000,
  parameter int unsigned TrpPs         = 21000,
  parameter int unsigned TrasPs        = 44000,
  parameter int unsigned TrcPs         = 66000,
  parameter int unsigned TrrdPs        = 15000,
  parameter int unsigned TwrPs         = 15000,
  parameter int unsigned TrfcPs        = 66000,
  parameter int unsigned TmrdPs        = 14000,
  parameter int unsigned PowerUpPs     = 200_000_000,   // 200 us
  parameter int unsigned InitRefreshes = 8,
  parameter int unsigned RefreshIntervalPs = 7_800_000,  // 64 ms / 8192 = 7.8125 us, minus slack
  parameter int unsigned LenW = 6,                      // up to 2^LenW bursts per request
  localparam int unsigned Cyc = ClkPeriodPs
) (
  input  logic            clk_i,
  input  logic            rst_ni,
  output logic            init_done_o,
  // requests
  input  logic            req_valid_i,
  output logic            req_ready_o,
  input  logic            req_write_i,
  input  logic [20:0]     req_addr_i,
  input  logic [LenW-1:0] req_len_i,
  input  logic [15:0]     wdata_i,
  input  logic [1:0]      wmask_i,
  output logic            wdata_ready_o,
  output logic            rdata_valid_o,
  output logic [15:0]     rdata_o,
  // chip pins
  output logic            sdram_cke_o,
  output logic            sdram_cs_n_o,
  output logic            sdram_ras_n_o,
  output logic            sdram_cas_n_o,
  output logic            sdram_we_n_o,
  output logic [1:0]      sdram_ba_o,
  output logic [12:0]     sdram_a_o,
  output logic [1:0]      sdram_dqm_o,
  output logic [15:0]     sdram_dq_o,
  output logic            sdram_dq_oe_o,
  input  logic [15:0]     sdram_dq_i
);
  // Cycles, rounded up.
  localparam int unsigned CRcd  = (TrcdPs + Cyc - 1) / Cyc;
  localparam int unsigned CRp   = (TrpPs + Cyc - 1) / Cyc;
  localparam int unsigned CRas  = (TrasPs + Cyc - 1) / Cyc;
  localparam int unsigned CRc   = (TrcPs + Cyc - 1) / Cyc;
  localparam int unsigned CRrd  = (TrrdPs + Cyc - 1) / Cyc;
  localparam int unsigned CWr   = (TwrPs + Cyc - 1) / Cyc;
  localparam int unsigned CRfc  = (TrfcPs + Cyc - 1) / Cyc;
  localparam int unsigned CMrdT = (TmrdPs + Cyc - 1) / Cyc;
  localparam int unsigned CMrd  = CMrdT < 2 ? 2 : CMrdT;
  localparam int unsigned CPowerUp = (PowerUpPs + Cyc - 1) / Cyc + 2;
  localparam int unsigned CRefi = RefreshIntervalPs / Cyc;
  localparam int unsigned Burst = 8;
  // Gaps after a column command (counted from the cycle it leaves the controller):
  localparam int unsigned CColGap = Burst;                  // next column command
  localparam int unsigned CRdToPre = Burst;                 // a read burst is complete
  localparam int unsigned CWrToPre = Burst - 1 + CWr;       // last write beat + tWR
  localparam int unsigned CRdToWr = CasLatency + Burst + 1; // the last read word off the bus + 1
  localparam int unsigned SinceW = 8;                       // saturating "cycles since" counters
  localparam int unsigned PuW = $clog2(CPowerUp + 1);
  localparam int unsigned RefiW = $clog2(CRefi + 1);

  // Commands {cs_n, ras_n, cas_n, we_n}.
  localparam logic [3:0] CmdNop = 4'b0111, CmdActive = 4'b0011, CmdRead = 4'b0101,
                         CmdWrite = 4'b0100, CmdPrecharge = 4'b0010, CmdRefresh = 4'b0001,
                         CmdMode = 4'b0000;
  // Mode register: burst length 8 (A2..A0 = 011), sequential, CAS latency, standard, burst writes.
  localparam logic [12:0] ModeWord = 13'((CasLatency << 4) | 3);

  typedef enum logic [2:0] {
    StPowerUp, StInitPre, StInitRef, StInitMode, StRun
  } state_e;

  function automatic logic [SinceW-1:0] sat_inc(input logic [SinceW-1:0] v);
    sat_inc = (v == '1) ? v : v + 1'b1;
  endfunction
  function automatic logic ge(input logic [SinceW-1:0] v, input int unsigned c);
    ge = 32'(v) >= c;
  endfunction
  // Whether "cycles since" meets c in the next cycle: the compare runs beside the decision
  // (on the counter) and only the restart picks, so the flags below are registered.
  function automatic logic ok_next(input logic restart, input logic [SinceW-1:0] v,
                                   input int unsigned c);
    ok_next = restart ? (c <= 1) : ge(sat_inc(v), c);
  endfunction

  state_e            state_q;
  logic [PuW-1:0]    pu_cnt_q;
  logic [3:0]        init_refs_q;
  logic [RefiW-1:0]  refi_cnt_q;
  logic [3:0]        owed_q;

  logic [3:0]        open_q;
  logic [12:0]       open_row_q [4];
  logic [SinceW-1:0] since_act_q [4], since_pre_q [4], since_rd_q [4], since_wr_q [4];
  logic [SinceW-1:0] since_act_any_q, since_ref_q, since_col_q, since_rd_any_q, since_mode_q;
  // Registered timing flags: bank b may be precharged (tRAS, burst done, tWR), read or written
  // (tRCD), activated (tRP, tRC); and the global ones.
  logic [3:0]        pre_ok_q, rcd_ok_q, act_ok_q;
  logic              rrd_ok_q, rfc_ok_q, col_ok_q, rdwr_ok_q, mode_ok_q;

  // The request in progress.
  logic            cur_valid_q, cur_write_q;
  logic [20:0]     cur_addr_q;
  logic [LenW-1:0] cur_left_q;
  logic [1:0]      cur_bank;
  logic [12:0]     cur_row;
  assign cur_bank = cur_addr_q[7:6];
  assign cur_row  = cur_addr_q[20:8];
  // The request's bank has its row open: registered, from the next address and bank state
  // (the compare stays off the decision's path).
  logic        row_hit_q;
  logic [20:0] next_addr;
  assign next_addr = cur_addr_q + 1'b1;
  function automatic logic row_open(input logic [3:0] open, input logic [12:0] row_at_bank,
                                    input logic [14:0] row_bank);   // burst address [20:6]
    row_open = open[row_bank[1:0]] && row_at_bank == row_bank[14:2];
  endfunction

  // Write beats after the WRITE command (1..7), read beats in flight (capture pipeline).
  logic [2:0]            wbeat_q;
  logic [2:0]            rbeat_q;
  logic [CasLatency:0]   rpipe_q;

  // Pin registers.
  logic [3:0]  cmd_q;
  logic [1:0]  ba_q, dqm_q;
  logic [12:0] a_q;
  logic [15:0] dq_q, rdata_q;
  logic        oe_q, rvalid_q;

  // ---- the decision of this cycle ----
  logic [3:0]  cmd_d;
  logic [1:0]  ba_d;
  logic [12:0] a_d;
  logic        issue_col, issue_act, issue_pre, issue_pre_all, issue_ref;
  logic        all_idle, can_pre_all, can_ref;
  assign all_idle    = open_q == '0;
  assign can_pre_all = (~open_q | pre_ok_q) == 4'hF;
  assign can_ref     = all_idle && rfc_ok_q && mode_ok_q && act_ok_q == 4'hF;

  always_comb begin
    cmd_d = CmdNop;
    ba_d = ba_q;
    a_d = a_q;
    issue_col = 1'b0;
    issue_act = 1'b0;
    issue_pre = 1'b0;
    issue_pre_all = 1'b0;
    issue_ref = 1'b0;
    unique case (state_q)
      StInitPre: if (pu_cnt_q == '0) begin
        cmd_d = CmdPrecharge;
        a_d = 13'h0400;            // all banks
        issue_pre_all = 1'b1;
      end
      StInitRef: if (can_ref) begin
        cmd_d = CmdRefresh;
        issue_ref = 1'b1;
      end
      StInitMode: if (can_ref) begin   // the same conditions: banks idle, tRP, tRFC
        cmd_d = CmdMode;
        ba_d = 2'b00;
        a_d = ModeWord;
      end
      StRun: begin
        if (owed_q != '0) begin
          if (!all_idle) begin
            if (can_pre_all && col_ok_q) begin
              cmd_d = CmdPrecharge;
              a_d = 13'h0400;
              issue_pre_all = 1'b1;
            end
          end else if (can_ref) begin
            cmd_d = CmdRefresh;
            issue_ref = 1'b1;
          end
        end else if (cur_valid_q) begin
          if (row_hit_q) begin
            if (rcd_ok_q[cur_bank] && col_ok_q && (!cur_write_q || rdwr_ok_q)) begin
              cmd_d = cur_write_q ? CmdWrite : CmdRead;
              ba_d = cur_bank;
              a_d = {4'b0000, cur_addr_q[5:0], 3'b000};   // A10 = 0: no auto precharge
              issue_col = 1'b1;
            end
          end else if (open_q[cur_bank]) begin
            if (pre_ok_q[cur_bank] && col_ok_q) begin
              cmd_d = CmdPrecharge;
              ba_d = cur_bank;
              a_d = 13'h0000;
              issue_pre = 1'b1;
            end
          end else if (act_ok_q[cur_bank] && rrd_ok_q && rfc_ok_q && mode_ok_q) begin
            cmd_d = CmdActive;
            ba_d = cur_bank;
            a_d = cur_row;
            issue_act = 1'b1;
          end
        end
      end
      default: ;
    endcase
  end

  // The commands of this cycle per bank (restarting that bank's counters).
  logic [3:0] act_b, pre_b, rd_b, wr_b;
  always_comb begin
    for (int b = 0; b < 4; b++) begin
      act_b[b] = issue_act && cur_bank == 2'(b);
      pre_b[b] = issue_pre_all || (issue_pre && cur_bank == 2'(b));
      rd_b[b]  = issue_col && !cur_write_q && cur_bank == 2'(b);
      wr_b[b]  = issue_col && cur_write_q && cur_bank == 2'(b);
    end
  end

  logic refi_tick;
  assign refi_tick = (state_q != StPowerUp) && (32'(refi_cnt_q) == CRefi - 1);

  assign wdata_ready_o = (issue_col && cur_write_q) || (wbeat_q != '0);
  assign req_ready_o   = (state_q == StRun) && !cur_valid_q;
  assign init_done_o   = state_q == StRun;

  // ---- state ----
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StPowerUp;
      pu_cnt_q <= PuW'(CPowerUp);
      init_refs_q <= '0;
      refi_cnt_q <= '0;
      owed_q <= '0;
      open_q <= '0;
      since_act_any_q <= '1;
      since_ref_q <= '1;
      since_col_q <= '1;
      since_rd_any_q <= '1;
      since_mode_q <= '1;
      pre_ok_q <= '1;
      rcd_ok_q <= '1;
      act_ok_q <= '1;
      {rrd_ok_q, rfc_ok_q, col_ok_q, rdwr_ok_q, mode_ok_q} <= '1;
      for (int b = 0; b < 4; b++) begin
        since_act_q[b] <= '1;
        since_pre_q[b] <= '1;
        since_rd_q[b] <= '1;
        since_wr_q[b] <= '1;
      end
      cur_valid_q <= 1'b0;
      row_hit_q <= 1'b0;
      wbeat_q <= '0;
      rbeat_q <= '0;
      rpipe_q <= '0;
      cmd_q <= CmdNop;
      oe_q <= 1'b0;
      rvalid_q <= 1'b0;
    end else begin
      // init sequence
      unique case (state_q)
        StPowerUp: begin
          if (pu_cnt_q != '0) pu_cnt_q <= pu_cnt_q - 1'b1;
          else state_q <= StInitPre;
        end
        StInitPre:  if (issue_pre_all) state_q <= StInitRef;
        StInitRef: if (issue_ref) begin
          init_refs_q <= init_refs_q + 1'b1;
          if (32'(init_refs_q) + 1 == InitRefreshes) state_q <= StInitMode;
        end
        StInitMode: if (cmd_d == CmdMode) state_q <= StRun;
        default: ;
      endcase

      // refresh timer (runs from the end of the power-up wait): owed += tick - refresh
      if (state_q != StPowerUp) refi_cnt_q <= refi_tick ? '0 : refi_cnt_q + 1'b1;
      if (refi_tick && !(issue_ref && state_q == StRun)) owed_q <= (owed_q == '1) ? owed_q : owed_q + 1'b1;
      else if (!refi_tick && issue_ref && state_q == StRun) owed_q <= owed_q - 1'b1;

      // "cycles since" counters
      since_act_any_q <= issue_act ? SinceW'(1) : sat_inc(since_act_any_q);
      since_ref_q     <= issue_ref ? SinceW'(1) : sat_inc(since_ref_q);
      since_col_q     <= issue_col ? SinceW'(1) : sat_inc(since_col_q);
      since_rd_any_q  <= (issue_col && !cur_write_q) ? SinceW'(1) : sat_inc(since_rd_any_q);
      since_mode_q    <= (cmd_d == CmdMode) ? SinceW'(1) : sat_inc(since_mode_q);
      for (int b = 0; b < 4; b++) begin
        since_act_q[b] <= act_b[b] ? SinceW'(1) : sat_inc(since_act_q[b]);
        since_pre_q[b] <= pre_b[b] ? SinceW'(1) : sat_inc(since_pre_q[b]);
        since_rd_q[b]  <= rd_b[b]  ? SinceW'(1) : sat_inc(since_rd_q[b]);
        since_wr_q[b]  <= wr_b[b]  ? SinceW'(1) : sat_inc(since_wr_q[b]);
        pre_ok_q[b] <= ok_next(act_b[b], since_act_q[b], CRas) &&
                       ok_next(rd_b[b], since_rd_q[b], CRdToPre) &&
                       ok_next(wr_b[b], since_wr_q[b], CWrToPre);
        rcd_ok_q[b] <= ok_next(act_b[b], since_act_q[b], CRcd);
        act_ok_q[b] <= ok_next(pre_b[b], since_pre_q[b], CRp) &&
                       ok_next(act_b[b], since_act_q[b], CRc);
      end
      rrd_ok_q  <= ok_next(issue_act, since_act_any_q, CRrd);
      rfc_ok_q  <= ok_next(issue_ref, since_ref_q, CRfc);
      col_ok_q  <= ok_next(issue_col, since_col_q, CColGap);
      rdwr_ok_q <= ok_next(issue_col && !cur_write_q, since_rd_any_q, CRdToWr);
      mode_ok_q <= ok_next(cmd_d == CmdMode, since_mode_q, CMrd);

      // bank state
      if (issue_pre_all) open_q <= '0;
      if (issue_pre) open_q[cur_bank] <= 1'b0;
      if (issue_act) open_q[cur_bank] <= 1'b1;

      // the row hit of the request's next burst
      if (issue_pre_all || issue_pre) row_hit_q <= 1'b0;
      else if (req_valid_i && req_ready_o)
        row_hit_q <= row_open(open_q, open_row_q[req_addr_i[7:6]], req_addr_i[20:6]);
      else if (issue_col && cur_addr_q[5:0] == '1)   // on into the next bank (and row)
        row_hit_q <= row_open(open_q, open_row_q[next_addr[7:6]], next_addr[20:6]);
      else if (issue_act) row_hit_q <= 1'b1;

      // the request
      if (req_valid_i && req_ready_o) begin
        cur_valid_q <= 1'b1;
        cur_write_q <= req_write_i;
        cur_addr_q  <= req_addr_i;
        cur_left_q  <= req_len_i;
      end else if (issue_col) begin
        cur_addr_q <= next_addr;
        cur_left_q <= cur_left_q - 1'b1;
        if (cur_left_q == '0) cur_valid_q <= 1'b0;
      end

      // beats
      if (issue_col && cur_write_q) wbeat_q <= 3'd1;
      else if (wbeat_q != '0) wbeat_q <= wbeat_q + 1'b1;   // 7 + 1 wraps to 0
      if (issue_col && !cur_write_q) rbeat_q <= 3'd1;
      else if (rbeat_q != '0) rbeat_q <= rbeat_q + 1'b1;
      // Beat i of a READ is at the chip one edge after its slot here; its word is sampled
      // CasLatency edges after that: a delay line of CasLatency + 1, then rdata.
      rpipe_q <= {rpipe_q[CasLatency-1:0], (issue_col && !cur_write_q) || rbeat_q != '0};
      rvalid_q <= rpipe_q[CasLatency];

      // pins
      cmd_q <= cmd_d;
      oe_q  <= wdata_ready_o;
    end
  end

  always_ff @(posedge clk_i) begin
    if (issue_act) open_row_q[cur_bank] <= cur_row;
    ba_q <= ba_d;
    a_q  <= a_d;
    dq_q  <= wdata_i;                             // driven only while oe_q (write beats)
    dqm_q <= wdata_ready_o ? ~wmask_i : 2'b00;
    rdata_q <= sdram_dq_i;
  end

  assign rdata_valid_o = rvalid_q;
  assign rdata_o       = rdata_q;
  assign sdram_cke_o   = 1'b1;
  assign {sdram_cs_n_o, sdram_ras_n_o, sdram_cas_n_o, sdram_we_n_o} = cmd_q;
  assign sdram_ba_o    = ba_q;
  assign sdram_a_o     = a_q;
  assign sdram_dqm_o   = dqm_q;
  assign sdram_dq_o    = dq_q;
  assign sdram_dq_oe_o = oe_q;

endmodule
