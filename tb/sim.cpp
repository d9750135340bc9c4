// sim_frame(): picks the build of tvr_top for cfg.lanes; the default cycle limit.
#include "sim.h"

#include <algorithm>

#include "tvr/error.h"

namespace tvr_tb {

uint64_t default_cycle_limit(const tvr::FrameConfig& cfg, const SimOptions& opt) {
  // Generous multiples of the work: every voxel once (scan and render), every base-plane and
  // viewport pixel, the gradient reads, then slowed by latency, stalls and bandwidth.
  const double voxels = double(cfg.dims[0]) * cfg.dims[1] * cfg.dims[2];
  const double bp = double(cfg.bp_w) * cfg.bp_h, out = double(cfg.out_w) * cfg.out_h;
  double base = 8.0 * voxels / cfg.lanes + 64.0 * bp + 16.0 * out + 100000.0;
  base *= 1.0 + (opt.mem.latency + opt.mem.jitter) / 2.0;
  base /= std::max(0.05, 1.0 - opt.mem.stall);
  base /= std::max(0.05, 1.0 - opt.out_stall);
  if (opt.mem.bandwidth > 0) base *= std::max(1.0, cfg.lanes / opt.mem.bandwidth);
  return uint64_t(base);
}

SimResult sim_frame(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt) {
  switch (cfg.lanes) {
#ifdef TVR_SIM_HAVE_P4
    case 4: return sim_frame_p4(cfg, vol, opt);
#endif
#ifdef TVR_SIM_HAVE_P1
    case 1: return sim_frame_p1(cfg, vol, opt);
#endif
#ifdef TVR_SIM_HAVE_P8
    case 8: return sim_frame_p8(cfg, vol, opt);
#endif
    default:
      throw tvr::Error("--lanes " + std::to_string(cfg.lanes) + ": this testbench has no build of tvr_top for P = " +
                       std::to_string(cfg.lanes) + " (tvr-sim is P = 4, tvr-sim-p1 is P = 1, tvr-sim-p8 is P = 8)");
  }
}

}  // namespace tvr_tb
