// tvr_brick_scan: builds the brick map (min, max of every B^3 brick, the last ones partial) by
//   one scan of the volume through tvr_addr_unit (ref/README.md section 5). Bricks in order
//   bx, by, bz (x fastest), inside a brick rows of P voxels along x, then y, then z; one beat
//   per cycle out, each beat's voxels folded into the running min/max as they return; the last
//   beat of a brick writes bm[{bz, by, bx}] = {max, min} (each coordinate BrickW bits, no
//   multiplier; tvr_leap_traverser reads the same layout).
//   Cycles: about nx*ny*nz/P + memory latency. Mirrors tvr::BrickScan in ref/.
module tvr_brick_scan #(
  parameter int unsigned Lanes      = 4,
  parameter int unsigned BrickLog2  = 3,
  parameter int unsigned MaxDimLog2 = 8,
  localparam int unsigned BrickW    = MaxDimLog2 - BrickLog2,
  localparam int unsigned BmAddrW   = 3 * BrickW
) (
  input  logic               clk_i,
  input  logic               rst_ni,
  input  tvr_pkg::cfg_t      cfg_i,
  input  logic               start_i,
  output logic               done_o,          // pulse: every brick written
  output logic               busy_o,
  // beats to tvr_addr_unit (x, y, z in a, b, k)
  output logic               out_valid_o,
  input  logic               out_ready_i,
  output tvr_pkg::ray_beat_t out_beat_o,
  output logic [Lanes-1:0]   out_mask_o,
  // beats with voxels back
  input  logic               in_valid_i,
  output logic               in_ready_o,
  input  tvr_pkg::ray_beat_t in_beat_i,
  input  logic [Lanes-1:0]   in_mask_i,
  input  logic [Lanes*8-1:0] in_voxels_i,
  // brick map write
  output logic               bm_we_o,
  output logic [BmAddrW-1:0] bm_addr_o,
  output logic [15:0]        bm_data_o        // {max, min}
);
  localparam int unsigned LB     = BrickLog2;
  localparam int unsigned B      = 1 << LB;
  localparam int unsigned Chunks = B / Lanes;          // rows of P voxels per brick row
  localparam int unsigned ChunkW = (Chunks > 1) ? $clog2(Chunks) : 1;
  localparam int unsigned LanesLog2 = $clog2(Lanes);

  logic [8:0] nx, ny, nz;
  assign nx = {1'b0, cfg_i.nx_m1} + 9'd1;
  assign ny = {1'b0, cfg_i.ny_m1} + 9'd1;
  assign nz = {1'b0, cfg_i.nz_m1} + 9'd1;

  // ---------------------------------------------------------------- producer
  logic              gen_q;
  logic [BrickW-1:0] bx_q, by_q, bz_q;
  logic [ChunkW-1:0] xc_q;
  logic [LB-1:0]     yo_q, zo_q;

  logic [8:0] x0, y, z;
  assign x0 = 9'({bx_q, {LB{1'b0}}}) + 9'(32'(xc_q) << LanesLog2);
  assign y  = 9'({by_q, {LB{1'b0}}}) + 9'(yo_q);
  assign z  = 9'({bz_q, {LB{1'b0}}}) + 9'(zo_q);

  logic x_last, y_last, z_last, bx_last, by_last, bz_last;
  assign x_last  = (32'(xc_q) == Chunks - 1) || (x0 + 9'(Lanes) >= nx);
  assign y_last  = (32'(yo_q) == B - 1) || (y + 9'd1 >= ny);
  assign z_last  = (32'(zo_q) == B - 1) || (z + 9'd1 >= nz);
  assign bx_last = 9'({bx_q, {LB{1'b0}}}) + 9'(B) >= nx;
  assign by_last = 9'({by_q, {LB{1'b0}}}) + 9'(B) >= ny;
  assign bz_last = 9'({bz_q, {LB{1'b0}}}) + 9'(B) >= nz;

  always_comb begin
    out_beat_o      = '0;
    out_beat_o.kind = tvr_pkg::BeatSample;
    out_beat_o.a    = 11'(x0);
    out_beat_o.b    = y;
    out_beat_o.k    = z;
    out_beat_o.last = x_last && y_last && z_last;
    for (int unsigned l = 0; l < Lanes; l++) out_mask_o[l] = (x0 + 9'(l)) < nx;
  end
  assign out_valid_o = gen_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      gen_q <= 1'b0;
      bx_q <= '0; by_q <= '0; bz_q <= '0;
      xc_q <= '0; yo_q <= '0; zo_q <= '0;
    end else if (start_i) begin
      gen_q <= 1'b1;
      bx_q <= '0; by_q <= '0; bz_q <= '0;
      xc_q <= '0; yo_q <= '0; zo_q <= '0;
    end else if (gen_q && out_ready_i) begin
      if (!x_last) xc_q <= xc_q + 1'b1;
      else begin
        xc_q <= '0;
        if (!y_last) yo_q <= yo_q + 1'b1;
        else begin
          yo_q <= '0;
          if (!z_last) zo_q <= zo_q + 1'b1;
          else begin
            zo_q <= '0;
            if (!bx_last) bx_q <= bx_q + 1'b1;
            else begin
              bx_q <= '0;
              if (!by_last) by_q <= by_q + 1'b1;
              else begin
                by_q <= '0;
                if (!bz_last) bz_q <= bz_q + 1'b1;
                else gen_q <= 1'b0;
              end
            end
          end
        end
      end
    end
  end

  // ---------------------------------------------------------------- consumer
  // Bricks written so far; the counts need one bit more than a brick coordinate (32 bricks for
  // a dim of 256), the total one bit more than an address (2^BmAddrW bricks).
  logic [BmAddrW-1:0] addr_q;
  logic [BmAddrW:0]   total, nbx, nby, nbz;
  logic [7:0]         min_q, max_q;
  logic               busy_q;
  assign nbx   = ((BmAddrW+1)'(cfg_i.nx_m1) >> LB) + (BmAddrW+1)'(1);
  assign nby   = ((BmAddrW+1)'(cfg_i.ny_m1) >> LB) + (BmAddrW+1)'(1);
  assign nbz   = ((BmAddrW+1)'(cfg_i.nz_m1) >> LB) + (BmAddrW+1)'(1);
  assign total = nbx * nby * nbz;

  logic [7:0] beat_min, beat_max;
  always_comb begin
    beat_min = min_q;
    beat_max = max_q;
    for (int unsigned l = 0; l < Lanes; l++) begin
      if (in_mask_i[l] && in_voxels_i[l*8 +: 8] < beat_min) beat_min = in_voxels_i[l*8 +: 8];
      if (in_mask_i[l] && in_voxels_i[l*8 +: 8] > beat_max) beat_max = in_voxels_i[l*8 +: 8];
    end
  end

  assign in_ready_o = 1'b1;
  assign bm_we_o    = in_valid_i && in_beat_i.last;
  // The last beat of a brick carries its x0, y, z: the brick's coordinates.
  assign bm_addr_o  = {BrickW'(in_beat_i.k >> LB), BrickW'(in_beat_i.b >> LB),
                       BrickW'(in_beat_i.a >> LB)};
  assign bm_data_o  = {beat_max, beat_min};
  assign busy_o     = busy_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      addr_q <= '0;
      min_q  <= 8'd255;
      max_q  <= 8'd0;
      busy_q <= 1'b0;
      done_o <= 1'b0;
    end else begin
      done_o <= 1'b0;
      if (start_i) begin
        addr_q <= '0;
        min_q  <= 8'd255;
        max_q  <= 8'd0;
        busy_q <= 1'b1;
      end else if (in_valid_i) begin
        if (in_beat_i.last) begin
          min_q  <= 8'd255;
          max_q  <= 8'd0;
          addr_q <= addr_q + 1'b1;
          if ({1'b0, addr_q} + 1'b1 == total) begin
            busy_q <= 1'b0;
            done_o <= 1'b1;
          end
        end else begin
          min_q <= beat_min;
          max_q <= beat_max;
        end
      end
    end
  end

  logic unused;
  assign unused = ^{cfg_i, in_beat_i};
endmodule
