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

  logic [8:0]  nk;          // 1..256
  logic [8:0]  s_q;         // step (walk) or t (fill)
  logic [18:0] e_a_q, e_b_q;
  logic signed [9:0] off_a_q, off_b_q;
  logic [8:0]  max_a_q, max_b_q;   // largest |offset| so far

  always_comb begin
    unique case (cfg_i.k_axis)
      2'd0:    nk = {1'b0, cfg_i.nx_m1} + 9'd1;
      2'd1:    nk = {1'b0, cfg_i.ny_m1} + 9'd1;
      default: nk = {1'b0, cfg_i.nz_m1} + 9'd1;
    endcase
  end

  // One line step: e += num; on e >= den, e -= den and off moves by one.
  logic [18:0] e_a_sum, e_b_sum;
  logic        step_a, step_b;
  assign e_a_sum = e_a_q + {1'b0, cfg_i.a_num};
  assign e_b_sum = e_b_q + {1'b0, cfg_i.b_num};
  assign step_a  = e_a_sum >= {1'b0, cfg_i.a_den};
  assign step_b  = e_b_sum >= {1'b0, cfg_i.b_den};

  logic [8:0] abs_a, abs_b;
  assign abs_a = off_a_q[9] ? 9'(-off_a_q) : off_a_q[8:0];
  assign abs_b = off_b_q[9] ? 9'(-off_b_q) : off_b_q[8:0];

  always_comb begin
    tpl_we_o       = (state_q == StWalk);
    tpl_addr_o     = s_q[7:0];
    tpl_a_o        = off_a_q;
    tpl_b_o        = off_b_q;
    cross_a_we_o   = 1'b0;
    cross_b_we_o   = 1'b0;
    cross_a_addr_o = abs_a;
    cross_b_addr_o = abs_b;
    cross_data_o   = s_q;
    if (state_q == StWalk) begin
      // |off| grows by at most one per step: each new value is a first crossing.
      cross_a_we_o = (s_q == 9'd0) || (abs_a > max_a_q);
      cross_b_we_o = (s_q == 9'd0) || (abs_b > max_b_q);
    end else if (state_q == StFill) begin
      cross_a_addr_o = s_q;
      cross_b_addr_o = s_q;
      cross_data_o   = nk;
      cross_a_we_o   = s_q > max_a_q;
      cross_b_we_o   = s_q > max_b_q;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      state_q <= StIdle;
      s_q     <= '0;
      done_o  <= 1'b0;
      e_a_q   <= '0;
      e_b_q   <= '0;
      off_a_q <= '0;
      off_b_q <= '0;
      max_a_q <= '0;
      max_b_q <= '0;
    end else begin
      done_o <= 1'b0;
      unique case (state_q)
        StIdle: if (start_i) begin
          state_q <= StWalk;
          s_q     <= '0;
          e_a_q   <= {1'b0, cfg_i.a_init};
          e_b_q   <= {1'b0, cfg_i.b_init};
          off_a_q <= '0;
          off_b_q <= '0;
          max_a_q <= '0;
          max_b_q <= '0;
        end
        StWalk: begin
          if (abs_a > max_a_q) max_a_q <= abs_a;
          if (abs_b > max_b_q) max_b_q <= abs_b;
          e_a_q <= step_a ? e_a_sum - {1'b0, cfg_i.a_den} : e_a_sum;
          e_b_q <= step_b ? e_b_sum - {1'b0, cfg_i.b_den} : e_b_sum;
          if (step_a) off_a_q <= cfg_i.a_neg ? off_a_q - 10'sd1 : off_a_q + 10'sd1;
          if (step_b) off_b_q <= cfg_i.b_neg ? off_b_q - 10'sd1 : off_b_q + 10'sd1;
          if (s_q + 9'd1 >= nk) begin
            state_q <= StFill;
            s_q     <= 9'd1;
          end else begin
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
