// tvr_div_pipe: exact unsigned division num / den as a pipelined restoring divider, for the
//   average mode of tvr_compositor (mean88 = (sum*256 + count/2) / count, ref/README.md
//   section 7; twin: the integer division in tvr::Compositor).
//   Precondition: (num >> QuotW) < den, so the quotient fits QuotW bits; the partial remainder
//   starts from num's high bits and each iteration brings in one bit of num[QuotW-1:0] with
//   one (DenW+1)-bit subtraction. StageBits iterations per stage, ceil(QuotW / StageBits)
//   registered stages: latency = Stages cycles, one division per cycle. den == 0 gives 0.
//   tag_i travels beside the division unchanged. valid/ready: every stage moves together
//   while the last stage is empty or out_ready_i is high (in_ready_o is that condition).
module tvr_div_pipe #(
  parameter int unsigned NumW      = 24,
  parameter int unsigned DenW      = 9,
  parameter int unsigned QuotW     = 16,
  parameter int unsigned StageBits = 4,
  parameter int unsigned TagW      = 1
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             in_valid_i,
  output logic             in_ready_o,
  input  logic [NumW-1:0]  num_i,
  input  logic [DenW-1:0]  den_i,
  input  logic [TagW-1:0]  tag_i,
  output logic             out_valid_o,
  input  logic             out_ready_i,
  output logic [QuotW-1:0] quot_o,
  output logic [TagW-1:0]  tag_o
);
  localparam int unsigned Stages = (QuotW + StageBits - 1) / StageBits;

  // Stage s outputs (its registers), stage s in bits s*W +: W.
  logic [Stages-1:0]       valid_q;
  logic [Stages-1:0]       zero_q;    // den == 0
  logic [Stages*DenW-1:0]  den_q;
  logic [Stages*DenW-1:0]  rem_q;     // partial remainder, < den
  logic [Stages*QuotW-1:0] low_q;     // num bits still to bring in, MSB first
  logic [Stages*QuotW-1:0] quot_q;    // quotient bits so far, LSB last
  logic [Stages*TagW-1:0]  tag_q;

  logic adv;
  assign adv        = !valid_q[Stages-1] || out_ready_i;
  assign in_ready_o = adv;

  for (genvar s = 0; s < Stages; s++) begin : g_stage
    localparam int unsigned Iters = (QuotW - s * StageBits < StageBits) ? QuotW - s * StageBits
                                                                         : StageBits;
    logic             p_valid, p_zero;
    logic [DenW-1:0]  p_den, p_rem, n_rem;
    logic [QuotW-1:0] p_low, p_quot, n_low, n_quot;
    logic [TagW-1:0]  p_tag;
    if (s == 0) begin : g_first
      assign p_valid = in_valid_i;
      assign p_zero  = den_i == '0;
      assign p_den   = den_i;
      assign p_rem   = DenW'(num_i >> QuotW);
      assign p_low   = QuotW'(num_i);
      assign p_quot  = '0;
      assign p_tag   = tag_i;
    end else begin : g_next
      assign p_valid = valid_q[s-1];
      assign p_zero  = zero_q[s-1];
      assign p_den   = den_q[(s-1)*DenW +: DenW];
      assign p_rem   = rem_q[(s-1)*DenW +: DenW];
      assign p_low   = low_q[(s-1)*QuotW +: QuotW];
      assign p_quot  = quot_q[(s-1)*QuotW +: QuotW];
      assign p_tag   = tag_q[(s-1)*TagW +: TagW];
    end

    always_comb begin
      logic [DenW:0]   shifted;
      logic [DenW+1:0] diff;
      n_rem  = p_rem;
      n_low  = p_low;
      n_quot = p_quot;
      for (int unsigned i = 0; i < Iters; i++) begin
        shifted = {n_rem, n_low[QuotW-1]};
        n_low   = n_low << 1;
        diff    = {1'b0, shifted} - {2'b00, p_den};   // borrow in the top bit
        n_quot  = {n_quot[QuotW-2:0], !diff[DenW+1]};
        n_rem   = diff[DenW+1] ? shifted[DenW-1:0] : diff[DenW-1:0];
      end
    end

    // The last stage gives 0 for den == 0.
    logic [QuotW-1:0] r_quot;
    assign r_quot = (s == Stages - 1 && p_zero) ? '0 : n_quot;

    logic             s_valid_q, s_zero_q;
    logic [DenW-1:0]  s_den_q, s_rem_q;
    logic [QuotW-1:0] s_low_q, s_quot_q;
    logic [TagW-1:0]  s_tag_q;
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) s_valid_q <= 1'b0;
      else if (adv) s_valid_q <= p_valid;
    end
    always_ff @(posedge clk_i) begin
      if (adv) begin
        s_zero_q <= p_zero;
        s_den_q  <= p_den;
        s_rem_q  <= n_rem;
        s_low_q  <= n_low;
        s_quot_q <= r_quot;
        s_tag_q  <= p_tag;
      end
    end
    assign valid_q[s]                = s_valid_q;
    assign zero_q[s]                 = s_zero_q;
    assign den_q[s*DenW +: DenW]     = s_den_q;
    assign rem_q[s*DenW +: DenW]     = s_rem_q;
    assign low_q[s*QuotW +: QuotW]   = s_low_q;
    assign quot_q[s*QuotW +: QuotW]  = s_quot_q;
    assign tag_q[s*TagW +: TagW]     = s_tag_q;
  end

  assign out_valid_o = valid_q[Stages-1];
  assign quot_o      = quot_q[(Stages-1)*QuotW +: QuotW];
  assign tag_o       = tag_q[(Stages-1)*TagW +: TagW];

  // The last stage's remainder, den, low bits and zero flag are not needed.
  logic unused;
  assign unused = ^{zero_q[Stages-1], rem_q[(Stages-1)*DenW +: DenW],
                    den_q[(Stages-1)*DenW +: DenW], low_q[(Stages-1)*QuotW +: QuotW]};
endmodule
