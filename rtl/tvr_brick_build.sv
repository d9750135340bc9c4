// tvr_brick_build: builds the brick map (min, max of every B^3 brick) from the volume writes as
//   they arrive, so that a map is never stale (ref/README.md section 5; the same map as
//   tvr_brick_scan reads back, in the same layout bm[{bz, by, bx}] = {max, min}).
//   in : the writes that fill the volume memory (word address, byte enable per bank, P bytes),
//        observed, one per cycle, never stalled (the core does not write the memory itself)
//   out: brick-map writes (to tvr_leap_traverser's copies) and built_o, a pulse when a whole
//        volume has been written in order, i.e. every brick of the map rewritten
//   A load "in order" is the flat order of rtl/board/README.md: words 0 .. SZ*nz-1, inside a
//   word the banks from 0 up, any number of contiguous banks per write (a byte a write, or a
//   word). The cursor (xw, y, z) follows the word address (word = xw + SY*y + SZ*z, no
//   divider); bank p of the word holds x = xw*P + ((p - y - z) mod P), which lies in brick
//   xw*P >> B for every p since P <= B. A write to word 0 bank 0 starts a load; any other write
//   that is not the cursor's, or a change of VOL_DIMS / VOL_SY / VOL_SZ during a load, ends it
//   without built_o (the map then needs CTRL.SCAN or the scan a leaping START makes). The
//   first write of a brick (bank 0 of its first word in its first row) sets its entry; later
//   ones merge into it: read-modify-write of a local copy of the map (1 read + 1 write port,
//   block RAM), the entry written in the previous cycle forwarded. Bytes outside the volume
//   (x >= nx, the padding when P does not divide nx) are left out.
//   Latency: a write's entry reaches bm_* 2 cycles later; built_o 3 cycles after the last
//   write. Twin: tvr::BrickScan in ref/ (the same map, by a different route).
module tvr_brick_build #(
  parameter int unsigned Lanes      = 4,
  parameter int unsigned BrickLog2  = 3,
  parameter int unsigned MaxDimLog2 = 8,
  parameter int unsigned MemAddrW   = 24,
  localparam int unsigned BrickW    = MaxDimLog2 - BrickLog2,
  localparam int unsigned BmAddrW   = 3 * BrickW
) (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  tvr_pkg::cfg_t      cfg_i,
  // volume writes (observed)
  input  logic                wr_valid_i,
  input  logic [MemAddrW-1:0] wr_addr_i,     // word address, the same in every bank
  input  logic [Lanes-1:0]    wr_be_i,       // banks written
  input  logic [Lanes*8-1:0]  wr_data_i,     // bank p in bits p*8 +: 8
  // brick map writes
  output logic               bm_we_o,
  output logic [BmAddrW-1:0] bm_addr_o,
  output logic [15:0]        bm_data_o,      // {max, min}
  output logic               built_o         // pulse: a whole volume was written in order
);
  localparam int unsigned LanesLog2 = $clog2(Lanes);
  localparam int unsigned BankW     = (Lanes > 1) ? LanesLog2 : 1;
  localparam int unsigned WordsLog2 = BrickLog2 - LanesLog2;   // words per brick row: 2^WordsLog2
  localparam int unsigned CoordW    = MaxDimLog2 + 1;
  localparam int unsigned BmDepth   = 1 << BmAddrW;

  typedef struct packed {
    logic [7:0]  nx_m1, ny_m1, nz_m1;
    logic [16:0] stride_y;
    logic [24:0] stride_z;
  } geometry_t;
  geometry_t geom, geom_q;
  always_comb begin
    geom.nx_m1    = cfg_i.nx_m1;
    geom.ny_m1    = cfg_i.ny_m1;
    geom.nz_m1    = cfg_i.nz_m1;
    geom.stride_y = cfg_i.stride_y;
    geom.stride_z = cfg_i.stride_z;
  end

  // ---------------------------------------------------------------- cursor
  logic                sync_q;      // a load is in progress and every write so far was in order
  logic [MemAddrW-1:0] word_q;
  logic [BankW-1:0]    bank_q;
  logic [CoordW-1:0]   xw_q, y_q, z_q;

  // The write continues at bank b: banks below b untouched, bank b written, the rest a run.
  function automatic logic run_from(input logic [Lanes-1:0] be, input logic [BankW-1:0] b);
    logic [Lanes-1:0] t;
    t = be >> b;
    run_from = t[0] && ((t & (t + 1'b1)) == '0) && ((be & ~({Lanes{1'b1}} << b)) == '0);
  endfunction

  logic             starts, follows, take;
  logic [BankW-1:0] top_bank;        // the highest bank written
  logic [CoordW-1:0] xw, y, z;      // the write's word, as the cursor has it
  assign starts  = wr_valid_i && wr_addr_i == '0 && run_from(wr_be_i, '0);
  assign follows = wr_valid_i && sync_q && geom == geom_q && wr_addr_i == word_q &&
                   run_from(wr_be_i, bank_q);
  assign take    = starts || follows;
  assign xw      = starts ? '0 : xw_q;
  assign y       = starts ? '0 : y_q;
  assign z       = starts ? '0 : z_q;
  always_comb begin
    top_bank = '0;
    for (int unsigned p = 0; p < Lanes; p++) if (wr_be_i[p]) top_bank = BankW'(p);
  end

  logic word_end, row_end, slice_end, volume_end;
  assign word_end   = 32'(top_bank) == Lanes - 1;
  assign row_end    = xw == CoordW'(cfg_i.stride_y - 17'd1);
  assign slice_end  = y == CoordW'(cfg_i.ny_m1);
  assign volume_end = z == CoordW'(cfg_i.nz_m1);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      sync_q <= 1'b0;
      word_q <= '0;
      bank_q <= '0;
      xw_q   <= '0;
      y_q    <= '0;
      z_q    <= '0;
      geom_q <= '0;
    end else if (take) begin
      if (starts) geom_q <= geom;
      sync_q <= 1'b1;
      bank_q <= word_end ? '0 : top_bank + 1'b1;
      word_q <= (starts ? '0 : word_q) + MemAddrW'(word_end);
      xw_q   <= xw;
      y_q    <= y;
      z_q    <= z;
      if (word_end) begin
        xw_q <= row_end ? '0 : xw + 1'b1;
        if (row_end) begin
          y_q <= slice_end ? '0 : y + 1'b1;
          if (slice_end) begin
            z_q <= z + 1'b1;
            if (volume_end) sync_q <= 1'b0;   // the load is complete
          end
        end
      end
    end else if (wr_valid_i || geom != geom_q) begin
      sync_q <= 1'b0;
    end
  end

  // ---------------------------------------------------------------- the write's brick
  logic [7:0]  beat_min, beat_max;
  logic [CoordW+LanesLog2-1:0] x0;
  assign x0 = (CoordW + LanesLog2)'(xw) << LanesLog2;
  always_comb begin
    beat_min = 8'd255;
    beat_max = 8'd0;
    for (int unsigned p = 0; p < Lanes; p++) begin
      logic [BankW-1:0]            r;
      logic [CoordW+LanesLog2-1:0] x;
      r = BankW'(BankW'(p) - BankW'(y) - BankW'(z));
      if (Lanes == 1) r = '0;
      x = x0 + (CoordW + LanesLog2)'(r);
      if (wr_be_i[p] && x <= (CoordW + LanesLog2)'(cfg_i.nx_m1)) begin
        if (wr_data_i[p*8 +: 8] < beat_min) beat_min = wr_data_i[p*8 +: 8];
        if (wr_data_i[p*8 +: 8] > beat_max) beat_max = wr_data_i[p*8 +: 8];
      end
    end
  end

  logic               first;         // the brick's first write of this load: set, not merge
  logic [BmAddrW-1:0] addr;
  if (WordsLog2 > 0) begin : g_words
    assign first = wr_be_i[0] && xw[WordsLog2-1:0] == '0 && y[BrickLog2-1:0] == '0 &&
                   z[BrickLog2-1:0] == '0;
  end else begin : g_word
    assign first = wr_be_i[0] && y[BrickLog2-1:0] == '0 && z[BrickLog2-1:0] == '0;
  end
  assign addr = {BrickW'(z >> BrickLog2), BrickW'(y >> BrickLog2), BrickW'(xw >> WordsLog2)};

  // ---------------------------------------------------------------- read-modify-write
  logic [15:0]        map_q [BmDepth];
  logic [15:0]        rd_q;
  logic               s1_valid_q, s1_first_q, wb_valid_q;
  logic [BmAddrW-1:0] s1_addr_q, wb_addr_q;
  logic [7:0]         s1_min_q, s1_max_q;
  logic [15:0]        wb_data_q, old, merged;

  always_ff @(posedge clk_i) begin
    rd_q <= map_q[addr];
    if (s1_valid_q) map_q[s1_addr_q] <= merged;
  end

  // The entry written in the previous cycle is not in rd_q yet: forward it.
  assign old = (wb_valid_q && wb_addr_q == s1_addr_q) ? wb_data_q : rd_q;
  always_comb begin
    merged = {s1_max_q, s1_min_q};
    if (!s1_first_q) begin
      if (old[15:8] > s1_max_q) merged[15:8] = old[15:8];
      if (old[7:0]  < s1_min_q) merged[7:0]  = old[7:0];
    end
  end

  logic       pending_q;                 // a load completed; built_o once its entries are out
  logic [1:0] drain_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      s1_valid_q <= 1'b0;
      wb_valid_q <= 1'b0;
      pending_q  <= 1'b0;
      drain_q    <= '0;
      built_o    <= 1'b0;
    end else begin
      s1_valid_q <= take;
      wb_valid_q <= s1_valid_q;
      built_o    <= 1'b0;
      if (wr_valid_i || geom != geom_q) begin
        // A write after the last one (or a new geometry) overrides a completed load.
        pending_q <= take && word_end && row_end && slice_end && volume_end;
        drain_q   <= '0;
      end else if (pending_q) begin
        drain_q <= drain_q + 1'b1;
        if (drain_q == 2'd1) begin
          pending_q <= 1'b0;
          built_o   <= 1'b1;
        end
      end
    end
  end

  always_ff @(posedge clk_i) begin
    s1_first_q <= first;
    s1_addr_q  <= addr;
    s1_min_q   <= beat_min;
    s1_max_q   <= beat_max;
    wb_addr_q  <= s1_addr_q;
    wb_data_q  <= merged;
  end

  assign bm_we_o   = wb_valid_q;
  assign bm_addr_o = wb_addr_q;
  assign bm_data_o = wb_data_q;

  logic unused;
  assign unused = ^cfg_i;
endmodule
