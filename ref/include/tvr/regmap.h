// The core's register map (rtl/README.md, "Register map") and FrameConfig -> register writes.
// The addresses equal tvr_pkg.sv's Reg* localparams (tests/rtl/test_regmap.cpp parses the .sv).
// Twin: tvr_csr.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tvr/frame_config.h"

namespace tvr {
namespace reg {
constexpr uint32_t kCtrl = 0x000, kStatus = 0x004, kId = 0x008, kParams = 0x00C;
constexpr uint32_t kOp = 0x010, kVolDims = 0x014, kVolSy = 0x018, kVolSz = 0x01C, kAxes = 0x020;
constexpr uint32_t kLineANum = 0x024, kLineADen = 0x028, kLineAInit = 0x02C, kLineFlags = 0x030;
constexpr uint32_t kLineBNum = 0x034, kLineBDen = 0x038, kLineBInit = 0x03C;
constexpr uint32_t kBpI0 = 0x040, kBpJ0 = 0x044, kBpSize = 0x048;
constexpr uint32_t kMode = 0x04C, kThreshold = 0x050, kOpacity = 0x054, kSmoothThr = 0x058;
constexpr uint32_t kNScale = 0x05C, kGScale = 0x060;
constexpr uint32_t kLightA = 0x064, kLightB = 0x068, kLightK = 0x06C;
constexpr uint32_t kViewA = 0x070, kViewB = 0x074, kViewK = 0x078, kKaKdKs = 0x07C;
constexpr uint32_t kWarpM00 = 0x080, kWarpM01 = 0x084, kWarpM10 = 0x088, kWarpM11 = 0x08C;
constexpr uint32_t kWarpT0 = 0x090, kWarpT1 = 0x094, kOutSize = 0x098;
constexpr uint32_t kSliceOx = 0x0A0, kSliceOy = 0x0A4, kSliceOz = 0x0A8;
constexpr uint32_t kSliceSx = 0x0AC, kSliceSy = 0x0B0, kSliceSz = 0x0B4;
constexpr uint32_t kSliceTx = 0x0B8, kSliceTy = 0x0BC, kSliceTz = 0x0C0, kFeatures = 0x0C4;
constexpr uint32_t kWatchdog = 0x0C8;  // 23:0 cycles without a memory answer (reads in flight) that end a frame, 0: off
constexpr uint32_t kLutAddr = 0x0D0, kLutData = 0x0D4;
constexpr uint32_t kCntCycles = 0x100, kCntSamples = 0x104, kCntLeaps = 0x108, kCntLeapSteps = 0x10C;
constexpr uint32_t kCntEarlyTerm = 0x110, kCntBundles = 0x114, kCntStallReq = 0x118;
constexpr uint32_t kCntStallRsp = 0x11C, kCntStallOut = 0x120, kCntPixels = 0x124;

constexpr uint32_t kIdValue = 0x54565201;
// CTRL bits (ABORT ends a running frame or scan, CLEAR clears the sticky faults)
constexpr uint32_t kCtrlStart = 1u << 0, kCtrlScan = 1u << 1, kCtrlAbort = 1u << 2, kCtrlClear = 1u << 3;
// STATUS bits; the error code is STATUS[15:8]. The faults are sticky (reset, CTRL.CLEAR):
// a memory response found a full response FIFO, a response came with no request in flight,
// traverser and compositor counted different bundles, the watchdog ended a frame.
constexpr uint32_t kStatusBusy = 1u << 0, kStatusDone = 1u << 1, kStatusError = 1u << 2;
constexpr uint32_t kStatusBricksValid = 1u << 3;
constexpr uint32_t kStatusFaultRsp = 1u << 4, kStatusFaultId = 1u << 5, kStatusFaultBundle = 1u << 6;
constexpr uint32_t kStatusFaultWatchdog = 1u << 7;
inline uint32_t status_error_code(uint32_t status) { return (status >> 8) & 0xFF; }
// LUT_ADDR[17:16]
constexpr uint32_t kLutTf = 0, kLutSpec = 1, kLutRsqrt = 2;

// STATUS error codes (tvr_pkg Err*).
constexpr uint32_t kErrNone = 0, kErrVolume = 1, kErrLine = 2, kErrBasePlane = 3, kErrViewport = 4;
constexpr uint32_t kErrMode = 5, kErrAxes = 6, kErrParam = 7, kErrFeature = 8;
constexpr uint32_t kErrAbort = 9, kErrWatchdog = 10;  // CTRL.ABORT, the watchdog
// FEATURES bits: the parts of the core the build has (tvr_top HasShade, HasSlice, HasLeap,
// HasBilinear, HasEventCounters, HasComposite).
constexpr uint32_t kFeatureShade = 1u << 0, kFeatureSlice = 1u << 1;
constexpr uint32_t kFeatureLeap = 1u << 2, kFeatureBilinear = 1u << 3;
constexpr uint32_t kFeatureEventCounters = 1u << 4, kFeatureComposite = 1u << 5;
constexpr uint32_t kFeaturesAll = kFeatureShade | kFeatureSlice | kFeatureLeap | kFeatureBilinear |
                                  kFeatureEventCounters | kFeatureComposite;
}  // namespace reg

struct RegWrite {
  uint32_t addr;
  uint32_t data;
};

// All writes that program cfg, in the order of rtl/README.md's register map, then the LUTs
// (LUT_ADDR, then one LUT_DATA per entry: TF 256, SPEC 256, RSQRT 384). No CTRL write.
// Throws tvr::Error when a value does not fit its register field (e.g. dims above 256).
std::vector<RegWrite> register_writes(const FrameConfig& cfg);

// The STATUS error code tvr_csr reports for the registers of cfg with a build of
// max_bp_w x max_bp_h, dims up to max_dim and the parts in features (FEATURES bits): 8 when
// the frame needs a part the build leaves out, else the code of the first failing check in
// FrameConfig::validate()'s order among those the registers can express (a left-out part's
// registers are not checked); 0 when none fails.
uint32_t config_error_code(const FrameConfig& cfg, uint32_t max_bp_w = 512, uint32_t max_bp_h = 512,
                           uint32_t max_dim = 256, uint32_t features = reg::kFeaturesAll);

// A register's name ("MODE", "CNT_SAMPLES"), "" for an unknown address.
std::string register_name(uint32_t addr);

}  // namespace tvr
