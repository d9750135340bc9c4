// tvr_compositor: the five ray operators for the P lanes of a bundle (ref/README.md section 7):
//   firsthit, average, mip, minip, composite (front to back, early termination), fed in order
//   of s with SAMPLE and LEAP beats from tvr_addr_unit. Each lane has its own copy of the TF
//   (256 x 32, written from the TF LUT writes). An END beat moves the lane state into an output
//   bank and clears the lanes; the output bank serialises the alive lanes (0 .. live-1) into
//   base-plane pixels, one per cycle, while the next bundle already composites.
//   Throughput: one beat per cycle; END waits only while the previous bundle's pixels drain.
//   fb_*: lane state of bundle number fb_bundle_o for tvr_leap_traverser.
//   Mirrors tvr::Compositor in ref/.
module tvr_compositor #(
  parameter int unsigned Lanes   = 4,
  parameter int unsigned BundleW = 19
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  tvr_pkg::cfg_t        cfg_i,
  input  tvr_pkg::lut_wr_t     lut_wr_i,
  input  logic                 frame_start_i,
  // beats with voxels
  input  logic                 in_valid_i,
  output logic                 in_ready_o,
  input  tvr_pkg::ray_beat_t   in_beat_i,
  input  logic [Lanes-1:0]     in_mask_i,
  input  logic [Lanes-1:0]     in_alive_i,
  input  logic [Lanes*8-1:0]   in_voxels_i,
  // feedback to the traverser
  output logic [BundleW-1:0]   fb_bundle_o,
  output logic [Lanes-1:0]     fb_done_o,
  output logic [Lanes*8-1:0]   fb_max_o,
  output logic [Lanes*8-1:0]   fb_min_o,
  // base-plane pixels
  output logic                 bp_valid_o,
  input  logic                 bp_ready_i,
  output tvr_pkg::bp_pixel_t   bp_pixel_o,
  output logic                 frame_done_o     // pulse: last pixel of the frame accepted
);
  localparam int unsigned IdxW = (Lanes > 1) ? $clog2(Lanes) : 1;

  // One lane's state, LaneW bits, fields MSB first: done, seen, hit, value[8], max[8], min[8],
  // sum[16], count[9], acc_a/r/g/b[17 each], depth[9], hit_a/b/k[9 each].
  localparam int unsigned LaneW = 156;
  // The state at bundle start: all zero but min = 255.
  localparam logic [LaneW-1:0] LaneReset = {3'b000, 8'd0, 8'd0, 8'd255, 16'd0, 9'd0, 68'd0,
                                             9'd0, 27'd0};

  function automatic logic [8:0] q8(input logic [7:0] x);
    q8 = {1'b0, x} + {8'd0, x[7]};
  endfunction

  logic [Lanes*LaneW-1:0] lane_q, lane_d;
  logic [Lanes*32-1:0]    tf_e;        // each lane's TF entry at its voxel
  logic [BundleW-1:0]     bundle_q;

  logic is_sample, is_leap, is_end;
  assign is_sample = in_beat_i.kind == tvr_pkg::BeatSample;
  assign is_leap   = in_beat_i.kind == tvr_pkg::BeatLeap;
  assign is_end    = in_beat_i.kind == tvr_pkg::BeatEnd;

  logic out_busy_q, in_fire;
  assign in_ready_o = !(is_end && out_busy_q);
  assign in_fire    = in_valid_i && in_ready_o;

  // ---------------------------------------------------------------- TF copies
  logic tf_we;
  assign tf_we = lut_wr_i.we && lut_wr_i.sel == tvr_pkg::LutTf && lut_wr_i.idx[9:8] == 2'd0;
  for (genvar l = 0; l < Lanes; l++) begin : g_tf
    logic [31:0] tf_q [256];
    always_ff @(posedge clk_i) begin
      if (tf_we) tf_q[lut_wr_i.idx[7:0]] <= lut_wr_i.data;
    end
    assign tf_e[l*32 +: 32] = tf_q[in_voxels_i[l*8 +: 8]];
  end

  // ---------------------------------------------------------------- lane update
  for (genvar l = 0; l < Lanes; l++) begin : g_lane
    logic c_done;
    logic c_seen;
    logic c_hit;
    logic [7:0] c_value;
    logic [7:0] c_max;
    logic [7:0] c_min;
    logic [15:0] c_sum;
    logic [8:0] c_count;
    logic [16:0] c_acc_a;
    logic [16:0] c_acc_r;
    logic [16:0] c_acc_g;
    logic [16:0] c_acc_b;
    logic [8:0] c_depth;
    logic [8:0] c_hit_a;
    logic [8:0] c_hit_b;
    logic [8:0] c_hit_k;
    logic n_done;
    logic n_seen;
    logic n_hit;
    logic [7:0] n_value;
    logic [7:0] n_max;
    logic [7:0] n_min;
    logic [15:0] n_sum;
    logic [8:0] n_count;
    logic [16:0] n_acc_a;
    logic [16:0] n_acc_r;
    logic [16:0] n_acc_g;
    logic [16:0] n_acc_b;
    logic [8:0] n_depth;
    logic [8:0] n_hit_a;
    logic [8:0] n_hit_b;
    logic [8:0] n_hit_k;
    logic [7:0]  v, alpha;
    logic [31:0] e;
    logic [16:0] t, w, cr, cg, cb, acc_a_next;
    logic        set_pos;
    assign {c_done, c_seen, c_hit, c_value, c_max, c_min, c_sum, c_count, c_acc_a, c_acc_r, c_acc_g, c_acc_b, c_depth, c_hit_a, c_hit_b, c_hit_k} = lane_q[l*LaneW +: LaneW];
    assign v     = in_voxels_i[l*8 +: 8];
    assign e     = tf_e[l*32 +: 32];
    assign alpha = e[31:24];
    assign t     = 17'h10000 - c_acc_a;
    // products <= 2^24: T, w <= 2^16 and q <= 2^8
    assign w  = 17'(({8'd0, t} * {16'd0, q8(alpha)}) >> 8);
    assign cr = 17'(({8'd0, w} * {16'd0, q8(e[7:0])}) >> 8);
    assign cg = 17'(({8'd0, w} * {16'd0, q8(e[15:8])}) >> 8);
    assign cb = 17'(({8'd0, w} * {16'd0, q8(e[23:16])}) >> 8);
    assign acc_a_next = c_acc_a + w;

    always_comb begin
      {n_done, n_seen, n_hit, n_value, n_max, n_min, n_sum, n_count, n_acc_a, n_acc_r, n_acc_g, n_acc_b, n_depth, n_hit_a, n_hit_b, n_hit_k} = {c_done, c_seen, c_hit, c_value, c_max, c_min, c_sum, c_count, c_acc_a, c_acc_r, c_acc_g, c_acc_b, c_depth, c_hit_a, c_hit_b, c_hit_k};
      set_pos = 1'b0;
      if (in_fire && is_sample && in_mask_i[l] && !c_done) begin
        unique case (cfg_i.mode)
          tvr_pkg::ModeFirstHit: if (v >= cfg_i.threshold) begin
            n_value = v;
            n_done  = 1'b1;
            set_pos  = 1'b1;
          end
          tvr_pkg::ModeAverage: begin
            n_sum   = c_sum + {8'd0, v};
            n_count = c_count + 9'd1;
          end
          tvr_pkg::ModeMip: if (v > c_max) begin
            n_max  = v;
            set_pos = 1'b1;
          end
          tvr_pkg::ModeMinIp: begin
            n_seen = 1'b1;
            if (v < c_min) begin
              n_min  = v;
              set_pos = 1'b1;
            end
          end
          tvr_pkg::ModeComposite: begin
            set_pos  = (alpha != 8'd0) && !c_hit;
            n_acc_r = c_acc_r + cr;
            n_acc_g = c_acc_g + cg;
            n_acc_b = c_acc_b + cb;
            n_acc_a = acc_a_next;
            if (acc_a_next >= cfg_i.opacity_limit) n_done = 1'b1;
          end
          default: ;
        endcase
        if (set_pos) begin
          n_hit   = 1'b1;
          n_depth = in_beat_i.s;
          n_hit_a = 9'(in_beat_i.a + $signed(11'(l)));
          n_hit_b = in_beat_i.b;
          n_hit_k = in_beat_i.k;
        end
      end else if (in_fire && is_leap && in_mask_i[l] && !c_done) begin
        if (cfg_i.mode == tvr_pkg::ModeAverage) n_count = c_count + in_beat_i.n;
        if (cfg_i.mode == tvr_pkg::ModeMinIp)   n_seen  = 1'b1;
      end
      if (in_fire && is_end)
        {n_done, n_seen, n_hit, n_value, n_max, n_min, n_sum, n_count, n_acc_a, n_acc_r, n_acc_g, n_acc_b, n_depth, n_hit_a, n_hit_b, n_hit_k} = LaneReset;
    end
    assign lane_d[l*LaneW +: LaneW] = {n_done, n_seen, n_hit, n_value, n_max, n_min, n_sum, n_count, n_acc_a, n_acc_r, n_acc_g, n_acc_b, n_depth, n_hit_a, n_hit_b, n_hit_k};
    assign fb_done_o[l]       = c_done;
    assign fb_max_o[l*8 +: 8] = c_max;
    assign fb_min_o[l*8 +: 8] = c_min;
  end
  assign fb_bundle_o = bundle_q;

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      bundle_q <= '0;
      lane_q   <= {Lanes{LaneReset}};
    end else begin
      if (frame_start_i) bundle_q <= '0;
      else if (in_fire && is_end) bundle_q <= bundle_q + 1'b1;
      lane_q <= frame_start_i ? {Lanes{LaneReset}} : lane_d;
    end
  end

  // ---------------------------------------------------------------- output bank
  logic [Lanes*LaneW-1:0] bank_q;
  logic [Lanes-1:0] bank_alive_q;
  logic             bank_last_q;
  logic [IdxW-1:0]  idx_q;

  logic bp_fire, bank_last_pixel;
  assign bp_valid_o = out_busy_q;
  assign bp_fire    = bp_valid_o && bp_ready_i;
  assign bank_last_pixel = (32'(idx_q) == Lanes - 1) || !bank_alive_q[IdxW'(32'(idx_q) + 1)];

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      out_busy_q   <= 1'b0;
      idx_q        <= '0;
      bank_alive_q <= '0;
      bank_last_q  <= 1'b0;
      frame_done_o <= 1'b0;
    end else begin
      frame_done_o <= 1'b0;
      if (in_fire && is_end) begin
        out_busy_q   <= 1'b1;
        idx_q        <= '0;
        bank_alive_q <= in_alive_i;
        bank_last_q  <= in_beat_i.last;
      end else if (bp_fire) begin
        if (bank_last_pixel) begin
          out_busy_q   <= 1'b0;
          frame_done_o <= bank_last_q;
        end
        idx_q <= idx_q + 1'b1;
      end
    end
  end
  always_ff @(posedge clk_i) begin
    if (in_fire && is_end) begin
      bank_q <= lane_q;
    end
  end

  // Pixel of the bank's lane idx_q.
  function automatic logic [7:0] to8(input logic [16:0] x);
    logic [23:0] m;   // <= 65536 * 255 + 32768 < 2^24, so the min with 255 is implied
    m = {7'd0, x} * 24'd255 + 24'd32768;
    to8 = 8'(m >> 16);
  endfunction

  logic o_done;
  logic o_seen;
  logic o_hit;
  logic [7:0] o_value;
  logic [7:0] o_max;
  logic [7:0] o_min;
  logic [15:0] o_sum;
  logic [8:0] o_count;
  logic [16:0] o_acc_a;
  logic [16:0] o_acc_r;
  logic [16:0] o_acc_g;
  logic [16:0] o_acc_b;
  logic [8:0] o_depth;
  logic [8:0] o_hit_a;
  logic [8:0] o_hit_b;
  logic [8:0] o_hit_k;
  assign {o_done, o_seen, o_hit, o_value, o_max, o_min, o_sum, o_count, o_acc_a, o_acc_r, o_acc_g, o_acc_b, o_depth, o_hit_a, o_hit_b, o_hit_k} = bank_q[32'(idx_q)*LaneW +: LaneW];
  always_comb begin
    logic [7:0]  gray;
    logic [24:0] num;
    logic [15:0] mean88;
    logic [15:0] mean_round;
    num = {1'b0, o_sum, 8'd0} + {17'd0, o_count[8:1]};
    mean88 = (o_count == 9'd0) ? 16'd0 : 16'(num / {16'd0, o_count});
    mean_round = mean88 + 16'd128;   // mean88 <= 65280: no overflow, below 255.5
    unique case (cfg_i.mode)
      tvr_pkg::ModeFirstHit: gray = o_value;
      tvr_pkg::ModeAverage:  gray = 8'(mean_round >> 8);
      tvr_pkg::ModeMip:      gray = o_max;
      tvr_pkg::ModeMinIp:    gray = o_seen ? o_min : 8'd0;
      default:               gray = 8'd0;
    endcase
    if (cfg_i.mode == tvr_pkg::ModeComposite)
      bp_pixel_o.rgba = {to8(o_acc_a), to8(o_acc_b), to8(o_acc_g), to8(o_acc_r)};
    else
      bp_pixel_o.rgba = {8'd255, gray, gray, gray};
    bp_pixel_o.depth = (o_hit && cfg_i.mode != tvr_pkg::ModeAverage) ? {7'd0, o_depth} : 16'hFFFF;
    bp_pixel_o.hit_a = o_hit_a;
    bp_pixel_o.hit_b = o_hit_b;
    bp_pixel_o.hit_k = o_hit_k;
  end

  logic unused;
  assign unused = ^{cfg_i, lut_wr_i, o_done};
endmodule
