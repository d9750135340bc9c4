// tvr_csr: the register block of the core: an AXI4-Lite slave (12-bit addresses, 32-bit data)
//   holding the frame configuration, the LUT write port, STATUS and the event counters.
//   Register map: rtl/README.md and the Reg* localparams of tvr_pkg; the host side is
//   ref/include/tvr/regmap.h (tvr::register_writes), the validation twin is
//   tvr::FrameConfig::validate() (ref/src/host/frame_config.cpp) and tvr::config_error_code().
//   - Config registers keep only their defined bits and are write-protected while BUSY (the
//     write answers SLVERR and changes nothing). Each is held twice: in flip-flops, which drive
//     cfg_o, and in a block RAM shadow (one 32-bit word per register), which the AXI read
//     answers from, so there is no wide read-back mux. A word never written since reset reads
//     0 (one flag per register); its first write stores the unstrobed bytes as 0.
//   - cfg_err_o: the code of the first failing check, in the order of FrameConfig::validate(),
//     registered (it follows the registers by one cycle; CTRL.START comes at least two cycles
//     after the last configuration write, so it sees them all).
//   - CTRL.START (bit 0) and CTRL.SCAN (bit 1) become one-cycle pulses when not BUSY;
//     CTRL.ABORT (bit 2) a pulse when BUSY; CTRL.CLEAR (bit 3) clears the sticky faults.
//   - STATUS[7:4]: sticky faults (tvr_pkg Status*), set by the fault_i pulses.
//   - WATCHDOG (23:0, a frame constant like the configuration): watchdog_o.
//   - LUT_DATA drives lut_wr_o for one cycle with the LUT_ADDR table/index, then index + 1.
//   - Writing VOL_DIMS, VOL_SY or VOL_SZ with a different value, and any volume write
//     (vol_wr_i), clear BRICKS_VALID; scan_done_i (a brick map built) sets it.
//   - Counters clear at START and count while frame_i is high.
//   PARAMS: 3:0 Lanes, 7:4 BrickLog2, 17:8 MaxBpW-1, 27:18 MaxBpH-1, 31:28 MaxDimLog2.
//   FEATURES: 0 HasShade, 1 HasSlice, 2 HasLeap, 3 HasBilinear, 4 HasEventCounters,
//   5 HasComposite. The registers of a part the build leaves out take writes and read 0; a
//   frame that needs the part fails with error 8, and their checks are skipped. Without
//   HasLeap, CNT_LEAPS / CNT_LEAP_STEPS read 0 and BRICKS_VALID stays 0 (tvr_top ends a
//   CTRL.SCAN with error 8). Without HasEventCounters only CNT_CYCLES and CNT_PIXELS count;
//   the other counters read 0.
module tvr_csr #(
  parameter int unsigned Lanes     = 4,
  parameter int unsigned BrickLog2 = 3,
  parameter int unsigned MaxBpW    = 512,
  parameter int unsigned MaxBpH    = 512,
  parameter int unsigned MaxDimLog2 = 8,    // dims above 2^MaxDimLog2: error 1
  parameter bit          HasShade   = 1'b1,  // tvr_shade is built (else MODE.shade: error 8)
  parameter bit          HasSlice   = 1'b1,  // tvr_slice is built (else OP = slice: error 8)
  parameter bit          HasLeap    = 1'b1,  // space leaping is built (else render + MODE.leap: error 8)
  parameter bit          HasBilinear = 1'b1, // the bilinear warp is built (else render + MODE.bilinear: error 8)
  parameter bit          HasEventCounters = 1'b1, // the event counters are built (else they read 0)
  parameter bit          HasComposite = 1'b1 // the composite operator is built (else render + MODE composite: error 8)
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  // AXI4-Lite slave
  input  logic [11:0] s_axil_awaddr,
  input  logic        s_axil_awvalid,
  output logic        s_axil_awready,
  input  logic [31:0] s_axil_wdata,
  input  logic [3:0]  s_axil_wstrb,
  input  logic        s_axil_wvalid,
  output logic        s_axil_wready,
  output logic [1:0]  s_axil_bresp,
  output logic        s_axil_bvalid,
  input  logic        s_axil_bready,
  input  logic [11:0] s_axil_araddr,
  input  logic        s_axil_arvalid,
  output logic        s_axil_arready,
  output logic [31:0] s_axil_rdata,
  output logic [1:0]  s_axil_rresp,
  output logic        s_axil_rvalid,
  input  logic        s_axil_rready,
  // to the sequencer and the stages
  output tvr_pkg::cfg_t    cfg_o,
  output tvr_pkg::lut_wr_t lut_wr_o,
  output logic        start_o,         // pulse: CTRL.START while idle
  output logic        scan_o,          // pulse: CTRL.SCAN while idle
  output logic [7:0]  cfg_err_o,       // 0: configuration valid, else the error code
  output logic        abort_o,         // pulse: CTRL.ABORT while busy
  output logic [23:0] watchdog_o,      // WATCHDOG: cycles without a memory answer, 0: off
  output logic        bricks_valid_o,
  // from the sequencer
  input  logic        busy_i,          // a frame or a scan is running
  input  logic        frame_i,         // a frame is running (START to DONE): counters count
  input  logic        frame_end_i,     // pulse: the frame ended (sets DONE)
  input  logic [7:0]  frame_err_i,     // with frame_end_i: 0 or the error code
  input  logic        scan_done_i,     // pulse: the brick map is built (a clean scan or volume load)
  input  logic        vol_wr_i,        // a volume write: the brick map is stale until rebuilt
  input  logic [3:0]  fault_i,         // pulses: STATUS[7:4] faults (response FIFO, id FIFO, bundles, watchdog)
  // counter events, one cycle each
  input  logic [$clog2(Lanes+1)-1:0] evt_samples_i,  // 0..P voxel reads this cycle
  input  logic        evt_leap_i,
  input  logic [8:0]  evt_leap_steps_i,
  input  logic        evt_early_term_i,
  input  logic        evt_bundle_i,
  input  logic        evt_stall_req_i,
  input  logic        evt_stall_rsp_i,
  input  logic        evt_stall_out_i,
  input  logic        evt_pixel_i,
  output logic        irq_o
);

  localparam int unsigned NumSlots = 64;  // 0x000 .. 0x0FC
  localparam int unsigned NumCnt   = 10;  // 0x100 .. 0x124

  // Defined bits of each configuration register (0: not a configuration register).
  function automatic logic [31:0] reg_mask(input logic [5:0] idx);
    logic [11:0] a;
    a = {4'd0, idx, 2'd0};
    unique case (a)
      tvr_pkg::RegOp:        reg_mask = 32'h0000_0001;
      tvr_pkg::RegVolDims:   reg_mask = 32'h00FF_FFFF;
      tvr_pkg::RegVolSy:     reg_mask = 32'h0001_FFFF;
      tvr_pkg::RegVolSz:     reg_mask = 32'h01FF_FFFF;
      tvr_pkg::RegAxes:      reg_mask = 32'h0000_0013;
      tvr_pkg::RegLineANum, tvr_pkg::RegLineADen, tvr_pkg::RegLineAInit,
      tvr_pkg::RegLineBNum, tvr_pkg::RegLineBDen, tvr_pkg::RegLineBInit:
                             reg_mask = 32'h0003_FFFF;
      tvr_pkg::RegLineFlags: reg_mask = 32'h0000_0003;
      tvr_pkg::RegBpI0, tvr_pkg::RegBpJ0, tvr_pkg::RegSmoothThr,
      tvr_pkg::RegLightA, tvr_pkg::RegLightB, tvr_pkg::RegLightK,
      tvr_pkg::RegViewA, tvr_pkg::RegViewB, tvr_pkg::RegViewK:
                             reg_mask = 32'h0000_FFFF;
      tvr_pkg::RegMode:      reg_mask = 32'h000F_F3F7;
      tvr_pkg::RegThreshold: reg_mask = 32'h0000_00FF;
      tvr_pkg::RegOpacity:   reg_mask = 32'h0001_FFFF;
      tvr_pkg::RegNScale, tvr_pkg::RegGScale, tvr_pkg::RegKaKdKs:
                             reg_mask = 32'h1FF7_FDFF;
      tvr_pkg::RegBpSize, tvr_pkg::RegOutSize,
      tvr_pkg::RegWarpM00, tvr_pkg::RegWarpM01, tvr_pkg::RegWarpM10, tvr_pkg::RegWarpM11,
      tvr_pkg::RegWarpT0, tvr_pkg::RegWarpT1,
      tvr_pkg::RegSliceOx, tvr_pkg::RegSliceOy, tvr_pkg::RegSliceOz,
      tvr_pkg::RegSliceSx, tvr_pkg::RegSliceSy, tvr_pkg::RegSliceSz,
      tvr_pkg::RegSliceTx, tvr_pkg::RegSliceTy, tvr_pkg::RegSliceTz:
                             reg_mask = 32'hFFFF_FFFF;
      tvr_pkg::RegLutAddr:   reg_mask = 32'h0003_03FF;
      tvr_pkg::RegWatchdog:  reg_mask = 32'h00FF_FFFF;
      default:               reg_mask = 32'h0000_0000;
    endcase
  endfunction

  // The registers of a part this build leaves out: they hold nothing and read 0.
  function automatic logic absent_reg(input logic [5:0] idx);
    logic [11:0] a;
    a = {4'd0, idx, 2'd0};
    unique case (a)
      tvr_pkg::RegSmoothThr, tvr_pkg::RegNScale, tvr_pkg::RegGScale,
      tvr_pkg::RegLightA, tvr_pkg::RegLightB, tvr_pkg::RegLightK,
      tvr_pkg::RegViewA, tvr_pkg::RegViewB, tvr_pkg::RegViewK, tvr_pkg::RegKaKdKs:
                 absent_reg = !HasShade;
      tvr_pkg::RegSliceOx, tvr_pkg::RegSliceOy, tvr_pkg::RegSliceOz,
      tvr_pkg::RegSliceSx, tvr_pkg::RegSliceSy, tvr_pkg::RegSliceSz,
      tvr_pkg::RegSliceTx, tvr_pkg::RegSliceTy, tvr_pkg::RegSliceTz:
                 absent_reg = !HasSlice;
      tvr_pkg::RegOpacity: absent_reg = !HasComposite;
      default:   absent_reg = 1'b0;
    endcase
  endfunction
  // The bits a register stores: its defined bits, none when its part is left out.
  function automatic logic [31:0] stored_mask(input logic [5:0] idx);
    stored_mask = absent_reg(idx) ? 32'd0 : reg_mask(idx);
  endfunction

  // ---------------------------------------------------------------- AXI4-Lite write channel
  logic        aw_hold_q, w_hold_q, bvalid_q;
  logic        rvalid_q;  // read channel (below)
  logic [11:0] awaddr_q;
  logic [31:0] wdata_q;
  logic [3:0]  wstrb_q;
  logic [1:0]  bresp_q;

  assign s_axil_awready = !aw_hold_q;
  assign s_axil_wready  = !w_hold_q;
  assign s_axil_bvalid  = bvalid_q;
  assign s_axil_bresp   = bresp_q;

  logic        wr_fire;
  logic [5:0]  wr_idx;
  logic        wr_low, wr_ctrl, wr_lut_data, wr_cfg;
  logic [31:0] wr_strb_mask;
  // A write waits one cycle while a read of the same address is accepted, so the shadow RAM
  // never reads and writes one word in the same cycle (the read answers the old value).
  logic wr_read_clash;
  assign wr_read_clash = s_axil_arvalid && !rvalid_q && s_axil_araddr[11:2] == awaddr_q[11:2];
  assign wr_fire      = aw_hold_q && w_hold_q && !bvalid_q && !wr_read_clash;
  assign wr_idx       = awaddr_q[7:2];
  assign wr_low       = awaddr_q[11:8] == 4'd0;
  assign wr_ctrl      = wr_low && awaddr_q == tvr_pkg::RegCtrl;
  assign wr_lut_data  = wr_low && awaddr_q == tvr_pkg::RegLutData;
  assign wr_cfg       = wr_low && reg_mask(wr_idx) != 32'd0;
  assign wr_strb_mask = {{8{wstrb_q[3]}}, {8{wstrb_q[2]}}, {8{wstrb_q[1]}}, {8{wstrb_q[0]}}};

  logic wr_ok;  // the write is accepted (else SLVERR)
  assign wr_ok = wr_ctrl || ((wr_cfg || wr_lut_data) && !busy_i);

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      aw_hold_q <= 1'b0;
      w_hold_q  <= 1'b0;
      bvalid_q  <= 1'b0;
      bresp_q   <= 2'b00;
    end else begin
      if (s_axil_awvalid && s_axil_awready) aw_hold_q <= 1'b1;
      if (s_axil_wvalid && s_axil_wready) w_hold_q <= 1'b1;
      if (wr_fire) begin
        aw_hold_q <= 1'b0;
        w_hold_q  <= 1'b0;
        bvalid_q  <= 1'b1;
        bresp_q   <= wr_ok ? 2'b00 : 2'b10;
      end else if (bvalid_q && s_axil_bready) begin
        bvalid_q <= 1'b0;
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (s_axil_awvalid && s_axil_awready) awaddr_q <= s_axil_awaddr;
    if (s_axil_wvalid && s_axil_wready) begin
      wdata_q <= s_axil_wdata;
      wstrb_q <= s_axil_wstrb;
    end
  end

  // ---------------------------------------------------------------- configuration registers
  // Flip-flop copy: only the stored bits exist; each byte is loaded from wdata_q when written.
  localparam logic [11:0] LutAddr = tvr_pkg::RegLutAddr;
  localparam logic [5:0]  LutSlot = LutAddr[7:2];
  // The registers the shadow RAM answers for: every configuration register but LUT_ADDR.
  function automatic logic shadowed(input logic [5:0] idx);
    shadowed = reg_mask(idx) != 32'd0 && idx != LutSlot;
  endfunction

  logic cfg_we;  // an accepted write to a configuration register (LUT_ADDR included)
  assign cfg_we = wr_fire && wr_cfg && !busy_i;

  logic [NumSlots*32-1:0] regs_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      regs_q <= '0;
    end else if (cfg_we) begin
      for (int unsigned i = 0; i < NumSlots; i++) begin
        for (int unsigned b = 0; b < 4; b++) begin
          if (!shadowed(i[5:0]))  // no register in this slot: a constant 0, no flip-flop
            regs_q[i*32 + b*8 +: 8] <= 8'd0;
          else if (wr_idx == i[5:0] && wstrb_q[b])
            regs_q[i*32 + b*8 +: 8] <= 8'((wdata_q & stored_mask(i[5:0])) >> (b*8));
        end
      end
    end
  end

  // LUT_ADDR: 9:0 index (advances after each LUT_DATA), 17:16 table.
  logic [9:0] lut_addr_idx_q;
  logic [1:0] lut_addr_sel_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      lut_addr_idx_q <= '0;
      lut_addr_sel_q <= '0;
    end else if (cfg_we) begin
      if (wr_idx == LutSlot) begin
        if (wstrb_q[0]) lut_addr_idx_q[7:0] <= wdata_q[7:0];
        if (wstrb_q[1]) lut_addr_idx_q[9:8] <= wdata_q[9:8];
        if (wstrb_q[2]) lut_addr_sel_q      <= wdata_q[17:16];
      end
    end else if (lut_wr_o.we) begin
      lut_addr_idx_q <= lut_addr_idx_q + 10'd1;
    end
  end

  // Shadow RAM for the read-back (NumSlots x 32, one write and one read port) and one
  // written-since-reset flag per shadowed register.
  (* no_rw_check *)  // a word is never read and written in the same cycle (wr_read_clash)
  logic [31:0]         shadow_q [NumSlots];
  logic [NumSlots-1:0] written_q;
  logic                shadow_we;
  logic [3:0]          shadow_be;
  logic [31:0]         shadow_wdata;
  assign shadow_we    = cfg_we && wr_idx != LutSlot;
  assign shadow_be    = written_q[wr_idx] ? wstrb_q : 4'hF;
  assign shadow_wdata = wdata_q & wr_strb_mask & stored_mask(wr_idx);

  always_ff @(posedge clk_i) begin
    if (shadow_we) begin
      for (int unsigned b = 0; b < 4; b++) begin
        if (shadow_be[b]) shadow_q[wr_idx][b*8 +: 8] <= shadow_wdata[b*8 +: 8];
      end
    end
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      written_q <= '0;
    end else if (shadow_we) begin
      // A slot that is not a shadowed register gets a constant 0 (no flip-flop left).
      for (int unsigned i = 0; i < NumSlots; i++) begin
        written_q[i] <= shadowed(i[5:0]) && (written_q[i] || wr_idx == i[5:0]);
      end
    end
  end

  // One wire per configuration register.
  logic        r_op;
  logic [23:0] r_vol_dims;
  logic [16:0] r_vol_sy;
  logic [24:0] r_vol_sz;
  logic [4:0] r_axes;
  logic [17:0] r_line_a_num;
  logic [17:0] r_line_a_den;
  logic [17:0] r_line_a_init;
  logic [1:0] r_line_flags;
  logic [17:0] r_line_b_num;
  logic [17:0] r_line_b_den;
  logic [17:0] r_line_b_init;
  logic [15:0] r_bp_i0;
  logic [15:0] r_bp_j0;
  logic [31:0] r_bp_size;
  logic [19:0] r_mode;
  logic [7:0] r_threshold;
  logic [16:0] r_opacity;
  logic [15:0] r_smooth_thr;
  logic [28:0] r_n_scale;
  logic [28:0] r_g_scale;
  logic [15:0] r_light_a;
  logic [15:0] r_light_b;
  logic [15:0] r_light_k;
  logic [15:0] r_view_a;
  logic [15:0] r_view_b;
  logic [15:0] r_view_k;
  logic [28:0] r_ka_kd_ks;
  logic [31:0] r_warp_m00;
  logic [31:0] r_warp_m01;
  logic [31:0] r_warp_m10;
  logic [31:0] r_warp_m11;
  logic [31:0] r_warp_t0;
  logic [31:0] r_warp_t1;
  logic [31:0] r_out_size;
  logic [31:0] r_slice_ox;
  logic [31:0] r_slice_oy;
  logic [31:0] r_slice_oz;
  logic [31:0] r_slice_sx;
  logic [31:0] r_slice_sy;
  logic [31:0] r_slice_sz;
  logic [31:0] r_slice_tx;
  logic [31:0] r_slice_ty;
  logic [31:0] r_slice_tz;
  assign r_op = regs_q[(tvr_pkg::RegOp / 4) * 32 +: 1];
  assign r_vol_dims = regs_q[(tvr_pkg::RegVolDims / 4) * 32 +: 24];
  assign r_vol_sy = regs_q[(tvr_pkg::RegVolSy / 4) * 32 +: 17];
  assign r_vol_sz = regs_q[(tvr_pkg::RegVolSz / 4) * 32 +: 25];
  assign r_axes = regs_q[(tvr_pkg::RegAxes / 4) * 32 +: 5];
  assign r_line_a_num = regs_q[(tvr_pkg::RegLineANum / 4) * 32 +: 18];
  assign r_line_a_den = regs_q[(tvr_pkg::RegLineADen / 4) * 32 +: 18];
  assign r_line_a_init = regs_q[(tvr_pkg::RegLineAInit / 4) * 32 +: 18];
  assign r_line_flags = regs_q[(tvr_pkg::RegLineFlags / 4) * 32 +: 2];
  assign r_line_b_num = regs_q[(tvr_pkg::RegLineBNum / 4) * 32 +: 18];
  assign r_line_b_den = regs_q[(tvr_pkg::RegLineBDen / 4) * 32 +: 18];
  assign r_line_b_init = regs_q[(tvr_pkg::RegLineBInit / 4) * 32 +: 18];
  assign r_bp_i0 = regs_q[(tvr_pkg::RegBpI0 / 4) * 32 +: 16];
  assign r_bp_j0 = regs_q[(tvr_pkg::RegBpJ0 / 4) * 32 +: 16];
  assign r_bp_size = regs_q[(tvr_pkg::RegBpSize / 4) * 32 +: 32];
  assign r_mode = regs_q[(tvr_pkg::RegMode / 4) * 32 +: 20];
  assign r_threshold = regs_q[(tvr_pkg::RegThreshold / 4) * 32 +: 8];
  assign r_opacity = regs_q[(tvr_pkg::RegOpacity / 4) * 32 +: 17];
  assign r_smooth_thr = regs_q[(tvr_pkg::RegSmoothThr / 4) * 32 +: 16];
  assign r_n_scale = regs_q[(tvr_pkg::RegNScale / 4) * 32 +: 29];
  assign r_g_scale = regs_q[(tvr_pkg::RegGScale / 4) * 32 +: 29];
  assign r_light_a = regs_q[(tvr_pkg::RegLightA / 4) * 32 +: 16];
  assign r_light_b = regs_q[(tvr_pkg::RegLightB / 4) * 32 +: 16];
  assign r_light_k = regs_q[(tvr_pkg::RegLightK / 4) * 32 +: 16];
  assign r_view_a = regs_q[(tvr_pkg::RegViewA / 4) * 32 +: 16];
  assign r_view_b = regs_q[(tvr_pkg::RegViewB / 4) * 32 +: 16];
  assign r_view_k = regs_q[(tvr_pkg::RegViewK / 4) * 32 +: 16];
  assign r_ka_kd_ks = regs_q[(tvr_pkg::RegKaKdKs / 4) * 32 +: 29];
  assign r_warp_m00 = regs_q[(tvr_pkg::RegWarpM00 / 4) * 32 +: 32];
  assign r_warp_m01 = regs_q[(tvr_pkg::RegWarpM01 / 4) * 32 +: 32];
  assign r_warp_m10 = regs_q[(tvr_pkg::RegWarpM10 / 4) * 32 +: 32];
  assign r_warp_m11 = regs_q[(tvr_pkg::RegWarpM11 / 4) * 32 +: 32];
  assign r_warp_t0 = regs_q[(tvr_pkg::RegWarpT0 / 4) * 32 +: 32];
  assign r_warp_t1 = regs_q[(tvr_pkg::RegWarpT1 / 4) * 32 +: 32];
  assign r_out_size = regs_q[(tvr_pkg::RegOutSize / 4) * 32 +: 32];
  assign r_slice_ox = regs_q[(tvr_pkg::RegSliceOx / 4) * 32 +: 32];
  assign r_slice_oy = regs_q[(tvr_pkg::RegSliceOy / 4) * 32 +: 32];
  assign r_slice_oz = regs_q[(tvr_pkg::RegSliceOz / 4) * 32 +: 32];
  assign r_slice_sx = regs_q[(tvr_pkg::RegSliceSx / 4) * 32 +: 32];
  assign r_slice_sy = regs_q[(tvr_pkg::RegSliceSy / 4) * 32 +: 32];
  assign r_slice_sz = regs_q[(tvr_pkg::RegSliceSz / 4) * 32 +: 32];
  assign r_slice_tx = regs_q[(tvr_pkg::RegSliceTx / 4) * 32 +: 32];
  assign r_slice_ty = regs_q[(tvr_pkg::RegSliceTy / 4) * 32 +: 32];
  assign r_slice_tz = regs_q[(tvr_pkg::RegSliceTz / 4) * 32 +: 32];

  // The reserved gaps between fields and the slots that hold no register (constant 0).
  logic unused_slots;
  assign unused_slots = ^regs_q;
  logic unused_reserved;
  assign unused_reserved = ^{r_axes[3:2], r_mode[11:10], r_mode[3], r_n_scale[19], r_n_scale[9],
                             r_g_scale[19], r_g_scale[9], r_ka_kd_ks[19], r_ka_kd_ks[9]};

  always_comb begin
    cfg_o = '0;
    cfg_o.op_slice      = r_op;
    cfg_o.nx_m1         = r_vol_dims[7:0];
    cfg_o.ny_m1         = r_vol_dims[15:8];
    cfg_o.nz_m1         = r_vol_dims[23:16];
    cfg_o.stride_y      = r_vol_sy[16:0];
    cfg_o.stride_z      = r_vol_sz[24:0];
    cfg_o.k_axis        = r_axes[1:0];
    cfg_o.k_dir         = r_axes[4];
    cfg_o.a_num         = r_line_a_num[17:0];
    cfg_o.a_den         = r_line_a_den[17:0];
    cfg_o.a_init        = r_line_a_init[17:0];
    cfg_o.a_neg         = r_line_flags[0];
    cfg_o.b_num         = r_line_b_num[17:0];
    cfg_o.b_den         = r_line_b_den[17:0];
    cfg_o.b_init        = r_line_b_init[17:0];
    cfg_o.b_neg         = r_line_flags[1];
    cfg_o.i0            = r_bp_i0[15:0];
    cfg_o.j0            = r_bp_j0[15:0];
    cfg_o.bp_w          = r_bp_size[15:0];
    cfg_o.bp_h          = r_bp_size[31:16];
    cfg_o.mode          = r_mode[2:0];
    cfg_o.leap          = HasLeap && r_mode[4];
    cfg_o.shade         = r_mode[5];
    cfg_o.gradient      = r_mode[6];
    cfg_o.polygon_mean  = !r_mode[6] && r_mode[9];
    cfg_o.sobel         = r_mode[6] && r_mode[9];
    cfg_o.bilinear      = HasBilinear && r_mode[7];
    cfg_o.trilinear     = r_mode[8];
    cfg_o.smooth_k      = r_mode[15:12];
    cfg_o.max_jump      = r_mode[19:16];
    cfg_o.threshold     = r_threshold[7:0];
    cfg_o.opacity_limit = r_opacity[16:0];
    cfg_o.smooth_thr    = r_smooth_thr[15:0];
    cfg_o.nsc_a         = r_n_scale[8:0];
    cfg_o.nsc_b         = r_n_scale[18:10];
    cfg_o.nsc_k         = r_n_scale[28:20];
    cfg_o.gsc_a         = r_g_scale[8:0];
    cfg_o.gsc_b         = r_g_scale[18:10];
    cfg_o.gsc_k         = r_g_scale[28:20];
    cfg_o.light_a       = r_light_a[15:0];
    cfg_o.light_b       = r_light_b[15:0];
    cfg_o.light_k       = r_light_k[15:0];
    cfg_o.view_a        = r_view_a[15:0];
    cfg_o.view_b        = r_view_b[15:0];
    cfg_o.view_k        = r_view_k[15:0];
    cfg_o.ka            = r_ka_kd_ks[8:0];
    cfg_o.kd            = r_ka_kd_ks[18:10];
    cfg_o.ks            = r_ka_kd_ks[28:20];
    cfg_o.warp_m00      = r_warp_m00;
    cfg_o.warp_m01      = r_warp_m01;
    cfg_o.warp_m10      = r_warp_m10;
    cfg_o.warp_m11      = r_warp_m11;
    cfg_o.warp_t0       = r_warp_t0;
    cfg_o.warp_t1       = r_warp_t1;
    cfg_o.out_w         = r_out_size[15:0];
    cfg_o.out_h         = r_out_size[31:16];
    cfg_o.slice_ox      = r_slice_ox;
    cfg_o.slice_oy      = r_slice_oy;
    cfg_o.slice_oz      = r_slice_oz;
    cfg_o.slice_sx      = r_slice_sx;
    cfg_o.slice_sy      = r_slice_sy;
    cfg_o.slice_sz      = r_slice_sz;
    cfg_o.slice_tx      = r_slice_tx;
    cfg_o.slice_ty      = r_slice_ty;
    cfg_o.slice_tz      = r_slice_tz;
  end

  assign watchdog_o = regs_q[(tvr_pkg::RegWatchdog / 4) * 32 +: 24];

  // ---------------------------------------------------------------- LUT write port
  // One cycle after an accepted LUT_DATA write: wdata_q and LUT_ADDR still hold that write
  // (the W channel reloads wdata_q at the earliest at the end of this cycle, and LUT_ADDR
  // advances at its end), so the port needs no registers of its own.
  logic lut_we_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) lut_we_q <= 1'b0;
    else lut_we_q <= wr_fire && wr_lut_data && !busy_i;
  end
  assign lut_wr_o.we   = lut_we_q;
  assign lut_wr_o.sel  = lut_addr_sel_q;
  assign lut_wr_o.idx  = lut_addr_idx_q;
  assign lut_wr_o.data = wdata_q;

  // ---------------------------------------------------------------- control and status
  logic ctrl_fire;
  assign ctrl_fire = wr_fire && wr_ctrl && !busy_i;
  logic start_q, scan_q, abort_q, clear_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      start_q <= 1'b0;
      scan_q  <= 1'b0;
      abort_q <= 1'b0;
      clear_q <= 1'b0;
    end else begin
      start_q <= ctrl_fire && wdata_q[tvr_pkg::CtrlStart];
      scan_q  <= ctrl_fire && wdata_q[tvr_pkg::CtrlScan] && !wdata_q[tvr_pkg::CtrlStart];
      abort_q <= wr_fire && wr_ctrl && busy_i && wdata_q[tvr_pkg::CtrlAbort];
      clear_q <= wr_fire && wr_ctrl && wdata_q[tvr_pkg::CtrlClear];
    end
  end
  assign start_o = start_q;
  assign scan_o  = scan_q;
  assign abort_o = abort_q;

  logic [3:0] faults_q;  // sticky
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) faults_q <= '0;
    else faults_q <= (clear_q ? 4'd0 : faults_q) | fault_i;
  end

  logic done_q, error_q;
  logic [7:0] err_code_q;
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      done_q     <= 1'b0;
      error_q    <= 1'b0;
      err_code_q <= 8'd0;
    end else begin
      if (start_q) begin
        done_q     <= 1'b0;
        error_q    <= 1'b0;
        err_code_q <= 8'd0;
      end else if (frame_end_i) begin
        done_q     <= 1'b1;
        error_q    <= frame_err_i != 8'd0;
        err_code_q <= frame_err_i;
      end
    end
  end
  assign irq_o = done_q;

  // BRICKS_VALID: set when the brick map is built, cleared by a scan, a volume write and a
  // changed volume geometry.
  logic bricks_valid_q;
  if (HasLeap) begin : g_bricks
    // The write changes register addr: a strobed byte differs from its stored bits.
    function automatic logic changes(input logic [11:0] addr);
      changes = awaddr_q == addr &&
                (((wdata_q & reg_mask(addr[7:2])) ^ regs_q[(addr / 4) * 32 +: 32]) & wr_strb_mask) != 32'd0;
    endfunction
    logic vol_change;
    assign vol_change = cfg_we && (changes(tvr_pkg::RegVolDims) || changes(tvr_pkg::RegVolSy) ||
                                   changes(tvr_pkg::RegVolSz));
    always_ff @(posedge clk_i or negedge rst_ni) begin
      if (!rst_ni) bricks_valid_q <= 1'b0;
      else if (vol_change || scan_q || vol_wr_i) bricks_valid_q <= 1'b0;
      else if (scan_done_i) bricks_valid_q <= 1'b1;
    end
  end else begin : g_no_bricks
    assign bricks_valid_q = 1'b0;
    logic unused_scan_done;
    assign unused_scan_done = ^{scan_done_i, vol_wr_i};
  end
  assign bricks_valid_o = bricks_valid_q;

  // ---------------------------------------------------------------- configuration checks
  // Same checks and order as tvr::FrameConfig::validate() (error codes in tvr_pkg). Range
  // checks against constants are plain logic (no carry chain).
  function automatic logic above(input logic [15:0] v, input logic [15:0] c);  // v > c, c constant
    logic gt, eq;
    gt = 1'b0;
    eq = 1'b1;
    for (int i = 15; i >= 0; i--) begin
      gt = gt || (eq && v[i] && !c[i]);
      eq = eq && (v[i] == c[i]);
    end
    above = gt;
  endfunction
  function automatic logic out_q14(input logic signed [15:0] v);  // outside -16384 .. 16384
    out_q14 = v[15] ? !v[14] : (v[14] && v[13:0] != 14'd0);
  endfunction
  function automatic logic above_256(input logic [8:0] v);
    above_256 = v[8] && v[7:0] != 8'd0;
  endfunction
  function automatic logic bad_scale(input logic [8:0] v);          // outside 1 .. 256
    bad_scale = v == 9'd0 || above_256(v);
  endfunction
  function automatic logic bad_origin(input logic signed [15:0] v);  // outside -255 .. 0
    bad_origin = !(v == 16'sd0 || (v[15:8] == 8'hFF && v[7:0] != 8'd0));
  endfunction
  function automatic logic bad_view_dim(input logic [15:0] v);       // outside 1 .. 1024
    bad_view_dim = v == 16'd0 || v[15:11] != 5'd0 || (v[10] && v[9:0] != 10'd0);
  endfunction
  function automatic logic big_dim(input logic [7:0] n_m1);          // n above 2^MaxDimLog2
    big_dim = 9'(n_m1) >= 9'(1 << MaxDimLog2);
  endfunction
  function automatic logic bad_line(input logic [17:0] num, input logic [17:0] den,
                                    input logic [17:0] init);
    bad_line = den == 18'd0 || num > den || init >= den;
  endfunction

  // Strides: SY = ceil(nx / P) = (nx - 1 + P) >> log2 P, SZ = SY * ny.
  logic [9:0]  sy_expect;
  logic [18:0] sz_expect;
  assign sy_expect = (10'(cfg_o.nx_m1) + 10'(Lanes)) >> $clog2(Lanes);
  assign sz_expect = 19'(sy_expect) * (19'(cfg_o.ny_m1) + 19'd1);

  logic bad_volume, bad_viewport, bad_bp_size, bad_bp_origin, bad_smooth_k, bad_surface;
  logic bad_vectors, bad_k, bad_mode_range;
  assign bad_volume   = cfg_o.stride_y != 17'(sy_expect) || cfg_o.stride_z != 25'(sz_expect) ||
                        big_dim(cfg_o.nx_m1) || big_dim(cfg_o.ny_m1) || big_dim(cfg_o.nz_m1);
  assign bad_mode_range = cfg_o.mode > tvr_pkg::ModeComposite;
  assign bad_viewport = bad_view_dim(cfg_o.out_w) || bad_view_dim(cfg_o.out_h);
  assign bad_bp_size  = cfg_o.bp_w == 16'd0 || cfg_o.bp_h == 16'd0 ||
                        above(cfg_o.bp_w, 16'(MaxBpW)) || above(cfg_o.bp_h, 16'(MaxBpH));
  assign bad_bp_origin = bad_origin(cfg_o.i0) || bad_origin(cfg_o.j0);
  assign bad_smooth_k = !(cfg_o.smooth_k == 4'd0 || cfg_o.smooth_k == 4'd3 || cfg_o.smooth_k == 4'd5);
  assign bad_surface  = cfg_o.shade && cfg_o.mode != tvr_pkg::ModeFirstHit &&
                        cfg_o.mode != tvr_pkg::ModeComposite;
  assign bad_vectors  = bad_scale(cfg_o.nsc_a) || bad_scale(cfg_o.nsc_b) || bad_scale(cfg_o.nsc_k) ||
                        bad_scale(cfg_o.gsc_a) || bad_scale(cfg_o.gsc_b) || bad_scale(cfg_o.gsc_k) ||
                        out_q14(cfg_o.light_a) || out_q14(cfg_o.light_b) || out_q14(cfg_o.light_k) ||
                        out_q14(cfg_o.view_a) || out_q14(cfg_o.view_b) || out_q14(cfg_o.view_k);
  assign bad_k        = above_256(cfg_o.ka) || above_256(cfg_o.kd) || above_256(cfg_o.ks);

  // A part the build leaves out is checked first; its registers are not checked at all.
  // MODE.leap and MODE.bilinear matter to a render only.
  logic bad_feature, bad_shade_regs;
  assign bad_feature    = (!HasSlice && cfg_o.op_slice) || (!HasShade && cfg_o.shade) ||
                          (!cfg_o.op_slice && ((!HasLeap && r_mode[4]) || (!HasBilinear && r_mode[7]) ||
                                               (!HasComposite && cfg_o.mode == tvr_pkg::ModeComposite)));
  assign bad_shade_regs = HasShade && (out_q14(cfg_o.smooth_thr) || bad_vectors || bad_k);

  // The order of FrameConfig::validate(): the first failing check names the error.
  logic [7:0] cfg_err, cfg_err_q;
  always_comb begin
    if (bad_feature)                                 cfg_err = tvr_pkg::ErrFeature;
    else if (bad_volume)                             cfg_err = tvr_pkg::ErrVolume;
    else if (bad_mode_range)                         cfg_err = tvr_pkg::ErrMode;
    else if (bad_viewport)                           cfg_err = tvr_pkg::ErrViewport;
    else if (cfg_o.op_slice)                         cfg_err = tvr_pkg::ErrNone;
    else if (cfg_o.k_axis == 2'd3)                   cfg_err = tvr_pkg::ErrAxes;
    else if (bad_line(cfg_o.a_num, cfg_o.a_den, cfg_o.a_init) ||
             bad_line(cfg_o.b_num, cfg_o.b_den, cfg_o.b_init)) cfg_err = tvr_pkg::ErrLine;
    else if (bad_bp_size || bad_bp_origin)           cfg_err = tvr_pkg::ErrBasePlane;
    else if (HasComposite && cfg_o.opacity_limit[16] && cfg_o.opacity_limit[15:0] != 16'd0) cfg_err = tvr_pkg::ErrParam;
    else if (bad_smooth_k || cfg_o.max_jump == 4'd0 || bad_surface) cfg_err = tvr_pkg::ErrMode;
    else if (bad_shade_regs)                         cfg_err = tvr_pkg::ErrParam;
    else                                             cfg_err = tvr_pkg::ErrNone;
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) cfg_err_q <= tvr_pkg::ErrNone;
    else cfg_err_q <= cfg_err;
  end
  assign cfg_err_o = cfg_err_q;

  // ---------------------------------------------------------------- counters
  // Counter i at 0x100 + 4i; CNT_LEAPS (2) and CNT_LEAP_STEPS (3) exist only with HasLeap,
  // all but CNT_CYCLES (0) and CNT_PIXELS (9) only with HasEventCounters.
  function automatic logic cnt_built(input int unsigned i);
    cnt_built = (HasLeap || (i != 2 && i != 3)) && (HasEventCounters || i == 0 || i == 9);
  endfunction
  logic [NumCnt*32-1:0] cnt_q;
  logic [NumCnt*32-1:0] cnt_inc;
  always_comb begin
    cnt_inc = '0;
    cnt_inc[0*32 +: 32] = 32'd1;
    cnt_inc[1*32 +: 32] = 32'(evt_samples_i);
    cnt_inc[2*32 +: 32] = 32'(evt_leap_i);
    cnt_inc[3*32 +: 32] = evt_leap_i ? 32'(evt_leap_steps_i) : 32'd0;
    cnt_inc[4*32 +: 32] = 32'(evt_early_term_i);
    cnt_inc[5*32 +: 32] = 32'(evt_bundle_i);
    cnt_inc[6*32 +: 32] = 32'(evt_stall_req_i);
    cnt_inc[7*32 +: 32] = 32'(evt_stall_rsp_i);
    cnt_inc[8*32 +: 32] = 32'(evt_stall_out_i);
    cnt_inc[9*32 +: 32] = 32'(evt_pixel_i);
  end
  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      cnt_q <= '0;
    end else if (start_q) begin
      cnt_q <= '0;
    end else if (frame_i) begin
      for (int unsigned i = 0; i < NumCnt; i++) begin
        if (cnt_built(i)) cnt_q[i*32 +: 32] <= cnt_q[i*32 +: 32] + cnt_inc[i*32 +: 32];
      end
    end
  end

  // ---------------------------------------------------------------- AXI4-Lite read channel
  logic [31:0] rdata_q, shadow_rd_q;
  logic [1:0]  rresp_q;
  logic        rd_shadow_q;  // the answer is the shadow RAM's word
  assign s_axil_arready = !rvalid_q;
  assign s_axil_rvalid  = rvalid_q;
  assign s_axil_rdata   = rd_shadow_q ? shadow_rd_q : rdata_q;
  assign s_axil_rresp   = rresp_q;

  // Decoded from the address fields: page (11:8), register (7:2), alignment (1:0).
  logic        rd_fire, rd_page0, rd_page1, rd_aligned;
  logic [5:0]  rd_idx;
  logic [31:0] rd_value;
  logic        rd_ok, rd_shadow;
  assign rd_fire    = s_axil_arvalid && s_axil_arready;
  assign rd_page0   = s_axil_araddr[11:8] == 4'd0;
  assign rd_page1   = s_axil_araddr[11:8] == 4'd1;
  assign rd_aligned = s_axil_araddr[1:0] == 2'd0;
  assign rd_idx     = s_axil_araddr[7:2];
  logic [11:0] rd_slot;  // the aligned address
  assign rd_slot    = {4'd0, rd_idx, 2'd0};
  always_comb begin
    rd_value  = 32'd0;
    rd_ok     = 1'b1;
    rd_shadow = 1'b0;
    if (rd_page0 && shadowed(rd_idx)) begin
      rd_shadow = written_q[rd_idx];
    end else if (rd_page0 && rd_idx == LutSlot) begin
      rd_value = {14'd0, lut_addr_sel_q, 6'd0, lut_addr_idx_q};
    end else if (rd_page0 && rd_aligned && rd_slot == tvr_pkg::RegStatus) begin
      rd_value = {16'd0, err_code_q, faults_q, bricks_valid_q, error_q, done_q, busy_i};
    end else if (rd_page0 && rd_aligned && rd_slot == tvr_pkg::RegId) begin
      rd_value = tvr_pkg::IdValue;
    end else if (rd_page0 && rd_aligned && rd_slot == tvr_pkg::RegParams) begin
      rd_value = {4'(MaxDimLog2), 10'(MaxBpH - 1), 10'(MaxBpW - 1), 4'(BrickLog2), 4'(Lanes)};
    end else if (rd_page0 && rd_aligned && rd_slot == tvr_pkg::RegFeatures) begin
      rd_value = {26'd0, HasComposite, HasEventCounters, HasBilinear, HasLeap, HasSlice, HasShade};
    end else if (rd_page0 && rd_aligned && rd_slot == tvr_pkg::RegCtrl) begin
      rd_value = 32'd0;
    end else if (rd_page1 && (rd_idx < 6'd9 || (rd_idx == 6'd9 && rd_aligned))) begin
      // 0x100 .. 0x124 (NumCnt counters)
      for (int unsigned i = 0; i < NumCnt; i++) begin
        if (rd_idx[3:0] == i[3:0]) rd_value = cnt_q[i*32 +: 32];
      end
    end else begin
      rd_ok = 1'b0;
    end
  end

  always_ff @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rvalid_q    <= 1'b0;
      rresp_q     <= 2'b00;
      rd_shadow_q <= 1'b0;
    end else if (rd_fire) begin
      rvalid_q    <= 1'b1;
      rresp_q     <= rd_ok ? 2'b00 : 2'b10;
      rd_shadow_q <= rd_shadow;
    end else if (rvalid_q && s_axil_rready) begin
      rvalid_q <= 1'b0;
    end
  end
  always_ff @(posedge clk_i) begin
    if (rd_fire) begin
      rdata_q     <= rd_value;
      shadow_rd_q <= shadow_q[rd_idx];
    end
  end

  // ---------------------------------------------------------------- properties
  // Responses hold while stalled; no LUT write while BUSY; an aligned address answers OKAY
  // exactly when the register map (rtl/README.md, written out again below) has it, a write
  // also only when not BUSY or to CTRL. formal/csr.sby proves them and, from the ports, one
  // response per request and a configuration that stays while BUSY.
`ifdef TVR_CHECKS
  function automatic logic map_readable(input logic [11:0] a);
    map_readable = a <= 12'h098 || (a >= 12'h0A0 && a <= 12'h0C8) || a == 12'h0D0 ||
                   (a >= 12'h100 && a <= 12'h124);
  endfunction
  function automatic logic map_writable(input logic [11:0] a);
    map_writable = a == 12'h000 || (a >= 12'h010 && a <= 12'h098) ||
                   (a >= 12'h0A0 && a <= 12'h0C0) || a == 12'h0C8 || a == 12'h0D0 || a == 12'h0D4;
  endfunction
  logic [1:0] fv_bresp_want, fv_rresp_want;
  assign fv_bresp_want = (map_writable(awaddr_q) && (!busy_i || awaddr_q == 12'h000)) ? 2'b00 : 2'b10;
  assign fv_rresp_want = map_readable(s_axil_araddr) ? 2'b00 : 2'b10;
`endif
  `TVR_ASSERT_HOLD(BHold, s_axil_bvalid, s_axil_bready, s_axil_bresp)
  `TVR_ASSERT_HOLD(RHold, s_axil_rvalid, s_axil_rready, {s_axil_rdata, s_axil_rresp})
  `TVR_ASSERT_NEXT(NoLutWriteWhileBusy, busy_i, !lut_wr_o.we)
  `TVR_ASSERT_NEXT(WriteRespMap, wr_fire && awaddr_q[1:0] == 2'd0, s_axil_bresp == $past(fv_bresp_want))
  `TVR_ASSERT_NEXT(ReadRespMap, rd_fire && s_axil_araddr[1:0] == 2'd0, s_axil_rresp == $past(fv_rresp_want))

  // Events that no built counter counts.
  if (!HasLeap || !HasEventCounters) begin : g_no_leap_events
    logic unused_leap_events;
    assign unused_leap_events = ^{evt_leap_i, evt_leap_steps_i};
  end
  if (!HasEventCounters) begin : g_no_events
    logic unused_events;
    assign unused_events = ^{evt_samples_i, evt_early_term_i, evt_bundle_i, evt_stall_req_i,
                             evt_stall_rsp_i, evt_stall_out_i};
  end
endmodule
