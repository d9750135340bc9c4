// tvr_ray_dispatch: bundles of P base-plane rays in raster order (ref/README.md section 3).
//   After start_i: row r = 0..Hb-1 (j = j0 + r), columns c = 0, P, 2P, .. < Wb; lane l is ray
//   i = i0 + c + l, alive when c + l < Wb. One bundle per cycle on out_valid_o/out_ready_i;
//   out_last_o marks the frame's last bundle. An empty base plane gives no bundle.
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
  logic        active_q;
  logic [15:0] row_q, col_q;

  logic [16:0] col_next;
  logic        row_end, frame_end;
  assign col_next  = {1'b0, col_q} + 17'(Lanes);
  assign row_end   = col_next >= {1'b0, cfg_i.bp_w};
  assign frame_end = row_end && ({1'b0, row_q} + 17'd1 >= {1'b0, cfg_i.bp_h});

  assign out_valid_o = active_q;
  assign out_i_lo_o  = 12'(cfg_i.i0 + $signed({1'b0, col_q}));
  assign out_j_o     = 12'(cfg_i.j0 + $signed({1'b0, row_q}));
  assign out_last_o  = frame_end;

  always_comb begin
    for (int unsigned l = 0; l < Lanes; l++) begin
      out_alive_o[l] = ({1'b0, col_q} + 17'(l)) < {1'b0, cfg_i.bp_w};
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      active_q <= 1'b0;
      row_q    <= '0;
      col_q    <= '0;
    end else if (start_i) begin
      active_q <= (cfg_i.bp_w != '0) && (cfg_i.bp_h != '0);
      row_q    <= '0;
      col_q    <= '0;
    end else if (active_q && out_ready_i) begin
      if (frame_end) begin
        active_q <= 1'b0;
      end else if (row_end) begin
        col_q <= '0;
        row_q <= row_q + 16'd1;
      end else begin
        col_q <= col_next[15:0];
      end
    end
  end

  logic unused;
  assign unused = ^cfg_i;
endmodule
