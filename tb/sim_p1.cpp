// sim_frame_p1: the frame runner for the P = 1 build of tvr_top (Vtvr_top_p1).
#include "Vtvr_top_p1.h"
#include "sim_run.h"

namespace tvr_tb {
SimResult sim_frame_p1(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt) {
  return SimRun<Vtvr_top_p1, 1, TVR_MEM_ADDR_W>(cfg, vol, opt).run();
}
}  // namespace tvr_tb
