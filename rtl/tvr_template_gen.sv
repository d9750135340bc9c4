// tvr_template_gen: the digital-line generator. On start_i it walks both template lines
//   (axes a and b) one step s per cycle, writing tpl_a/tpl_b[s] (10-bit signed offsets), and the
//   crossing tables cross_a/cross_b[t] (smallest s with |tpl[s]| >= t, else Nk), then fills the
//   crossing entries above the largest |offset| with Nk. ref/README.md section 2.
//   Latency: Nk + 256 cycles from start_i to done_o. Mirrors tvr::TemplateGen in ref/.
module tvr_template_gen (
  input  logic           clk_i,
  input  logic           rst_ni,
  input  tvr_pkg::cfg_t  cfg_i,
  input  logic           start_i,      // pulse
  output logic           done_o,       // pulse, tables complete
  // template RAM write port (both axes at the same step)
  output logic           tpl_we_o,
  output logic [7:0]     tpl_addr_o,
  output logic [9:0]     tpl_a_o,
  output logic [9:0]     tpl_b_o,
  // crossing table write ports
  output logic           cross_a_we_o,
  output logic [8:0]     cross_a_addr_o,
  output logic           cross_b_we_o,
  output logic [8:0]     cross_b_addr_o,
  output logic [8:0]     cross_data_o   // both tables write the same value in a cycle
);
  typedef enum logic [1:0] {StIdle, StWalk, StFill} state_e;
  state_e state_q;

  // The offsets only move away from 0 (one direction per line, a_neg / b_neg), so |off| is
  // the number of steps taken so far and is also the largest |off|: the walk counts steps
  // (cnt_*) and signs them for the template. The count stops at the last step s = Nk-1.
  logic [8:0]  nk;          // 1..256
  logic        last_walk;   // s_q = Nk-1
  logic [8:0]  s_q;         // step (walk) or t (fill)
  logic [18:0] e_a_q, e_b_q;
  logic [8:0]  cnt_a_q, cnt_b_q;        // |off| at step s_q
  logic        moved_a_q, moved_b_q;    // |off| grew at this step: a first crossing

  logic [7:0] dim_m1;
  always_comb begin
    unique case (cfg_i.k_axis)
      2'd0:    dim_m1 = cfg_i.nx_m1;
      2'd1:    dim_m1 = cfg_i.ny_m1;
      default: dim_m1 = cfg_i.nz_m1;
    endcase
  end
  assign nk        = {1'b0, dim_m1} + 9'd1;
  assign last_walk = s_q[7:0] == dim_m1;   // s_q <= 255 while walking

  // One line step: e += num; on e >= den, e -= den and |off| grows by one. The subtraction
  // gives the comparison too (its borrow).
  logic [18:0] e_a_sum, e_b_sum;
  logic [19:0] e_a_diff, e_b_diff;
  logic        step_a, step_b;
  assign e_a_sum  = e_a_q + {1'b0, cfg_i.a_num};
  assign e_b_sum  = e_b_q + {1'b0, cfg_i.b_num};
  assign e_a_diff = {1'b0, e_a_sum} - {2'b00, cfg_i.a_den};
  assign e_b_diff = {1'b0, e_b_sum} - {2'b00, cfg_i.b_den};
  assign step_a   = !e_a_diff[19];
  assign step_b   = !e_b_diff[19];

  always_comb begin
    tpl_we_o       = (state_q == StWalk);
    tpl_addr_o     = s_q[7:0];
    tpl_a_o        = cfg_i.a_neg ? -{1'b0, cnt_a_q} : {1'b0, cnt_a_q};
    tpl_b_o        = cfg_i.b_neg ? -{1'b0, cnt_b_q} : {1'b0, cnt_b_q};
    cross_a_we_o   = 1'b0;
    cross_b_we_o   = 1'b0;
    cross_a_addr_o = cnt_a_q;
    cross_b_addr_o = cnt_b_q;
    cross_data_o   = s_q;
    if (state_q == StWalk) begin
      // |off| grows by at most one per step: each new value is a first crossing.
      cross_a_we_o = (s_q == 9'd0) || moved_a_q;
      cross_b_we_o = (s_q == 9'd0) || moved_b_q;
    end else if (state_q == StFill) begin
      cross_a_addr_o = s_q;
      cross_b_addr_o = s_q;
      cross_data_o   = nk;
      cross_a_we_o   = s_q > cnt_a_q;
      cross_b_we_o   = s_q > cnt_b_q;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q   <= StIdle;
      s_q       <= '0;
      done_o    <= 1'b0;
      e_a_q     <= '0;
      e_b_q     <= '0;
      cnt_a_q   <= '0;
      cnt_b_q   <= '0;
      moved_a_q <= 1'b0;
      moved_b_q <= 1'b0;
    end else begin
      done_o <= 1'b0;
      unique case (state_q)
        StIdle: if (start_i) begin
          state_q <= StWalk;
          s_q     <= '0;
          e_a_q   <= {1'b0, cfg_i.a_init};
          e_b_q   <= {1'b0, cfg_i.b_init};
          cnt_a_q <= '0;
          cnt_b_q <= '0;
        end
        StWalk: begin
          e_a_q     <= step_a ? e_a_diff[18:0] : e_a_sum;
          e_b_q     <= step_b ? e_b_diff[18:0] : e_b_sum;
          moved_a_q <= step_a;
          moved_b_q <= step_b;
          if (last_walk) begin
            state_q <= StFill;
            s_q     <= 9'd1;
          end else begin
            if (step_a) cnt_a_q <= cnt_a_q + 9'd1;
            if (step_b) cnt_b_q <= cnt_b_q + 9'd1;
            s_q <= s_q + 9'd1;
          end
        end
        StFill: begin
          if (s_q == 9'd256) begin
            state_q <= StIdle;
            done_o  <= 1'b1;
          end
          s_q <= s_q + 9'd1;
        end
        default: state_q <= StIdle;
      endcase
    end
  end

  logic unused;
  assign unused = ^cfg_i;
endmodule
