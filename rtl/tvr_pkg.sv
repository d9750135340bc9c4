// tvr_pkg: widths, enums, register addresses and the packed structs shared by the tvr core.
//   cfg_t is the frame configuration as registers hold it (ref/include/tvr/frame_config.h);
//   bp_pixel_t is one base-plane pixel between compositor, shading and warp.
//   Register addresses must equal ref/include/tvr/regmap.h (checked by a test).
// The package defines the whole register map and every enum; each module uses a part of it.
// The waiver sits here, not in rtl/tvr.vlt, so that any reader of rtl/rtl.f lints clean.
/* verilator lint_off UNUSEDPARAM */
package tvr_pkg;

  // Modes (cfg.mode).
  localparam logic [2:0] ModeFirstHit  = 3'd0;
  localparam logic [2:0] ModeAverage   = 3'd1;
  localparam logic [2:0] ModeMip       = 3'd2;
  localparam logic [2:0] ModeMinIp     = 3'd3;
  localparam logic [2:0] ModeComposite = 3'd4;

  // LUT selectors (LUT_ADDR[17:16]).
  localparam logic [1:0] LutTf    = 2'd0;
  localparam logic [1:0] LutSpec  = 2'd1;
  localparam logic [1:0] LutRsqrt = 2'd2;

  // Register byte addresses (AXI4-Lite, 32-bit registers).
  localparam logic [11:0] RegCtrl       = 12'h000;
  localparam logic [11:0] RegStatus     = 12'h004;
  localparam logic [11:0] RegId         = 12'h008;
  localparam logic [11:0] RegParams     = 12'h00C;
  localparam logic [11:0] RegOp         = 12'h010;
  localparam logic [11:0] RegVolDims    = 12'h014;
  localparam logic [11:0] RegVolSy      = 12'h018;
  localparam logic [11:0] RegVolSz      = 12'h01C;
  localparam logic [11:0] RegAxes       = 12'h020;
  localparam logic [11:0] RegLineANum   = 12'h024;
  localparam logic [11:0] RegLineADen   = 12'h028;
  localparam logic [11:0] RegLineAInit  = 12'h02C;
  localparam logic [11:0] RegLineFlags  = 12'h030;
  localparam logic [11:0] RegLineBNum   = 12'h034;
  localparam logic [11:0] RegLineBDen   = 12'h038;
  localparam logic [11:0] RegLineBInit  = 12'h03C;
  localparam logic [11:0] RegBpI0       = 12'h040;
  localparam logic [11:0] RegBpJ0       = 12'h044;
  localparam logic [11:0] RegBpSize     = 12'h048;
  localparam logic [11:0] RegMode       = 12'h04C;
  localparam logic [11:0] RegThreshold  = 12'h050;
  localparam logic [11:0] RegOpacity    = 12'h054;
  localparam logic [11:0] RegSmoothThr  = 12'h058;
  localparam logic [11:0] RegNScale     = 12'h05C;
  localparam logic [11:0] RegGScale     = 12'h060;
  localparam logic [11:0] RegLightA     = 12'h064;
  localparam logic [11:0] RegLightB     = 12'h068;
  localparam logic [11:0] RegLightK     = 12'h06C;
  localparam logic [11:0] RegViewA      = 12'h070;
  localparam logic [11:0] RegViewB      = 12'h074;
  localparam logic [11:0] RegViewK      = 12'h078;
  localparam logic [11:0] RegKaKdKs     = 12'h07C;
  localparam logic [11:0] RegWarpM00    = 12'h080;
  localparam logic [11:0] RegWarpM01    = 12'h084;
  localparam logic [11:0] RegWarpM10    = 12'h088;
  localparam logic [11:0] RegWarpM11    = 12'h08C;
  localparam logic [11:0] RegWarpT0     = 12'h090;
  localparam logic [11:0] RegWarpT1     = 12'h094;
  localparam logic [11:0] RegOutSize    = 12'h098;
  localparam logic [11:0] RegSliceOx    = 12'h0A0;
  localparam logic [11:0] RegSliceOy    = 12'h0A4;
  localparam logic [11:0] RegSliceOz    = 12'h0A8;
  localparam logic [11:0] RegSliceSx    = 12'h0AC;
  localparam logic [11:0] RegSliceSy    = 12'h0B0;
  localparam logic [11:0] RegSliceSz    = 12'h0B4;
  localparam logic [11:0] RegSliceTx    = 12'h0B8;
  localparam logic [11:0] RegSliceTy    = 12'h0BC;
  localparam logic [11:0] RegSliceTz    = 12'h0C0;
  localparam logic [11:0] RegFeatures   = 12'h0C4;
  localparam logic [11:0] RegWatchdog   = 12'h0C8;  // 23:0 cycles without a memory answer that end a frame, 0: off
  localparam logic [11:0] RegLutAddr    = 12'h0D0;
  localparam logic [11:0] RegLutData    = 12'h0D4;
  localparam logic [11:0] RegCntCycles  = 12'h100;
  localparam logic [11:0] RegCntSamples = 12'h104;
  localparam logic [11:0] RegCntLeaps   = 12'h108;
  localparam logic [11:0] RegCntLeapSteps = 12'h10C;
  localparam logic [11:0] RegCntEarlyTerm = 12'h110;
  localparam logic [11:0] RegCntBundles = 12'h114;
  localparam logic [11:0] RegCntStallReq = 12'h118;
  localparam logic [11:0] RegCntStallRsp = 12'h11C;
  localparam logic [11:0] RegCntStallOut = 12'h120;
  localparam logic [11:0] RegCntPixels  = 12'h124;

  localparam logic [31:0] IdValue = 32'h5456_5201;  // "TVR", version 1

  // Error codes (STATUS[15:8]); 0 = none.
  localparam logic [7:0] ErrNone     = 8'd0;
  localparam logic [7:0] ErrVolume   = 8'd1;  // strides do not match dims and P
  localparam logic [7:0] ErrLine     = 8'd2;  // num > den, den = 0, init >= den
  localparam logic [7:0] ErrBasePlane = 8'd3; // Wb or Hb 0 or above the build's maximum
  localparam logic [7:0] ErrViewport = 8'd4;  // W or H 0 or above 1024
  localparam logic [7:0] ErrMode     = 8'd5;  // mode > 4, smooth_k not 0/3/5, max_jump 0, shading a mode without a surface
  localparam logic [7:0] ErrAxes     = 8'd6;  // k_axis = 3
  localparam logic [7:0] ErrParam    = 8'd7;  // opacity, smoothing threshold, light/view, scales or ka/kd/ks out of range
  localparam logic [7:0] ErrFeature  = 8'd8;  // a frame needs a part the build leaves out (FEATURES)
  localparam logic [7:0] ErrAbort    = 8'd9;  // CTRL.ABORT ended the frame (or scan)
  localparam logic [7:0] ErrWatchdog = 8'd10; // the memory left a request unanswered for WATCHDOG cycles

  // CTRL bits (write 1): START, SCAN, ABORT (ends a running frame or scan), CLEAR (the faults).
  localparam logic [4:0] CtrlStart = 5'd0;
  localparam logic [4:0] CtrlScan  = 5'd1;
  localparam logic [4:0] CtrlAbort = 5'd2;
  localparam logic [4:0] CtrlClear = 5'd3;
  // STATUS bits: BUSY, DONE, ERROR, BRICKS_VALID, then the sticky faults (set by the core,
  // cleared by reset or CTRL.CLEAR), then the error code in 15:8.
  localparam logic [4:0] StatusBusy        = 5'd0;
  localparam logic [4:0] StatusDone        = 5'd1;
  localparam logic [4:0] StatusError       = 5'd2;
  localparam logic [4:0] StatusBricksValid = 5'd3;
  localparam logic [4:0] StatusFaultRsp    = 5'd4;  // a memory response found a full response FIFO
  localparam logic [4:0] StatusFaultId     = 5'd5;  // a memory response came with no request in flight
  localparam logic [4:0] StatusFaultBundle = 5'd6;  // traverser and compositor counted different bundles
  localparam logic [4:0] StatusFaultWatchdog = 5'd7; // the watchdog ended a frame (error 10)

  // The frame configuration as the registers hold it.
  typedef struct packed {
    logic        op_slice;
    logic [7:0]  nx_m1, ny_m1, nz_m1;     // dims - 1
    logic [16:0] stride_y;
    logic [24:0] stride_z;
    logic [1:0]  k_axis;
    logic        k_dir;
    logic [17:0] a_num, a_den, a_init;
    logic        a_neg;
    logic [17:0] b_num, b_den, b_init;
    logic        b_neg;
    logic signed [15:0] i0, j0;
    logic [15:0] bp_w, bp_h;
    logic [2:0]  mode;
    logic        leap, shade;
    logic        gradient;                // normals from the volume (gradient or sobel), else from the base plane
    logic        polygon_mean, sobel;     // polygon: the mean of unit polygon normals; gradient: the 3x3x3 Sobel operator
    logic        bilinear, trilinear;
    logic [3:0]  smooth_k;
    logic [3:0]  max_jump;
    logic [7:0]  threshold;
    logic [16:0] opacity_limit;
    logic signed [15:0] smooth_thr;
    logic [8:0]  nsc_a, nsc_b, nsc_k;
    logic [8:0]  gsc_a, gsc_b, gsc_k;
    logic signed [15:0] light_a, light_b, light_k;
    logic signed [15:0] view_a, view_b, view_k;
    logic [8:0]  ka, kd, ks;
    logic signed [31:0] warp_m00, warp_m01, warp_m10, warp_m11, warp_t0, warp_t1;
    logic [15:0] out_w, out_h;
    logic signed [31:0] slice_ox, slice_oy, slice_oz;
    logic signed [31:0] slice_sx, slice_sy, slice_sz;
    logic signed [31:0] slice_tx, slice_ty, slice_tz;
  } cfg_t;

  // Widths of the records, derived from their fields (Yosys 0.23 has no $bits of a type;
  // a drift between a record and its width is a WIDTH lint error where both meet).
  localparam int unsigned HitW      = 9;                        // hit_a, hit_b, hit_k
  localparam int unsigned BpPixelW  = 32 + 16 + 3 * HitW;       // bp_pixel_t
  localparam int unsigned NormalW   = 3 * 16;                   // normal_t
  localparam int unsigned ShadeRecW = BpPixelW + NormalW;       // shade_rec_t

  // One base-plane pixel (compositor -> shade -> warp).
  typedef struct packed {
    logic [31:0] rgba;    // a in 31:24, b 23:16, g 15:8, r 7:0
    logic [15:0] depth;   // step s of the hit, 16'hFFFF: none
    logic [HitW-1:0] hit_a, hit_b, hit_k;
  } bp_pixel_t;

  // A unit normal, Q1.14 per component, in the (a, b, k) frame.
  typedef struct packed {
    logic signed [15:0] k, b, a;
  } normal_t;

  // One pixel between the shading stages: the base-plane pixel and its normal (0: no hit).
  typedef struct packed {
    bp_pixel_t px;
    normal_t   n;
  } shade_rec_t;

  // LUT write (csr -> stages); one word per beat.
  typedef struct packed {
    logic        we;
    logic [1:0]  sel;
    logic [9:0]  idx;
    logic [31:0] data;
  } lut_wr_t;

  // Ray-casting datapath beats (tvr_leap_traverser / tvr_brick_scan -> tvr_addr_unit ->
  // tvr_compositor / tvr_brick_scan). The lane masks and voxels travel beside the beat, as
  // Lanes-wide vectors.
  localparam logic [1:0] BeatSample = 2'd0;  // P voxels (lanes in the mask) at step s
  localparam logic [1:0] BeatLeap   = 2'd1;  // n steps leaped through empty bricks
  localparam logic [1:0] BeatEnd    = 2'd2;  // bundle ends: emit the alive lanes' pixels

  typedef struct packed {
    logic [1:0]         kind;   // BeatSample, BeatLeap, BeatEnd
    logic               last;   // END: last bundle of the frame; scan: last beat of a brick
    logic [8:0]         s;      // step
    logic signed [10:0] a;      // lane 0's a (lane l: a + l); scan: x of lane 0
    logic [8:0]         b, k;   // scan: y, z
    logic [8:0]         n;      // LEAP: steps
  } ray_beat_t;
  localparam int unsigned RayBeatW = 50;  // $bits(ray_beat_t), for tools without $bits of a type

endpackage
/* verilator lint_on UNUSEDPARAM */
