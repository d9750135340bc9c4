// tvr_ray_dispatch: bundles of P base-plane rays in row order (ref/README.md section 3).
//   After start_i: rows r = 0..Hb-1 (j = j0 + r), bottom-up (r = Hb-1 .. 0) when WARP_M11 < 0
//   so that the warp, whose first viewport rows then need the last base-plane rows, can follow
//   the ray caster; in each row columns c = 0, P, 2P, .. < Wb; lane l is ray i = i0 + c + l,
//   alive when c + l < Wb. One bundle per cycle on out_valid_o/out_ready_i; out_last_o marks
//   the frame's last bundle. An empty base plane gives no bundle.
//   Mirrors tvr::RayDispatch in ref/.
module tvr_ray_dispatch #(
  parameter int unsigned Lanes = 4
) (
  input  logic                clk_i,
  input  logic                rst_ni,
  input  tvr_pkg::cfg_t       cfg_i,
  input  logic                start_i,
  output logic                out_valid_o,
  input  logic                out_ready_i,
  output logic signed [11:0]  out_i_lo_o,   // i of lane 0
  output logic signed [11:0]  out_j_o,
  output logic [Lanes-1:0]    out_alive_o,
  output logic                out_last_o
);
  // Lane 0's i and the row's j are counted directly (the bundle leaves from registers): i runs
  // i0, i0 + P, .. while i < i_end = i0 + Wb, j from j_first to j_last (j0 and j0 + Hb - 1,
  // in the frame's order). They are registered from cfg_i, which holds still from the last
  // register write to well past start_i. 12 bits hold them: a frame has i0, j0 in -255 .. 0
  // and Wb, Hb <= 512.
  logic               active_q, up_q;
  logic signed [11:0] i_q, j_q, i_end_q, j_first_q, j_last_q, i_next;
  logic               row_end, frame_end;
  assign i_next    = i_q + $signed(12'(Lanes));
  assign row_end   = i_next >= i_end_q;
  assign frame_end = row_end && (j_q == j_last_q);

  assign out_valid_o = active_q;
  assign out_i_lo_o  = i_q;
  assign out_j_o     = j_q;
  assign out_last_o  = frame_end;

  always_comb begin
    for (int unsigned l = 0; l < Lanes; l++) begin
      out_alive_o[l] = i_q + $signed(12'(l)) < i_end_q;
    end
  end

  always_ff @(posedge clk_i) begin
    i_end_q   <= 12'(cfg_i.i0) + $signed({2'b00, cfg_i.bp_w[9:0]});
    up_q      <= cfg_i.warp_m11[31];
    j_first_q <= cfg_i.warp_m11[31] ? 12'(cfg_i.j0) + $signed({2'b00, cfg_i.bp_h[9:0]}) - 12'sd1 : 12'(cfg_i.j0);
    j_last_q  <= cfg_i.warp_m11[31] ? 12'(cfg_i.j0) : 12'(cfg_i.j0) + $signed({2'b00, cfg_i.bp_h[9:0]}) - 12'sd1;
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      active_q <= 1'b0;
      i_q      <= '0;
      j_q      <= '0;
    end else if (start_i) begin
      active_q <= (cfg_i.bp_w != '0) && (cfg_i.bp_h != '0);
      i_q      <= 12'(cfg_i.i0);
      j_q      <= j_first_q;
    end else if (active_q && out_ready_i) begin
      if (frame_end) begin
        active_q <= 1'b0;
      end else if (row_end) begin
        i_q <= 12'(cfg_i.i0);
        j_q <= up_q ? j_q - 12'sd1 : j_q + 12'sd1;
      end else begin
        i_q <= i_next;
      end
    end
  end

  logic unused;
  assign unused = ^cfg_i;
endmodule
