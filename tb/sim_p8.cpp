// sim_frame_p8: the frame runner for the P = 8 build of tvr_top (Vtvr_top_p8).
#include "Vtvr_top_p8.h"
#include "sim_run.h"

namespace tvr_tb {
SimResult sim_frame_p8(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt) {
  return SimRun<Vtvr_top_p8, 8, TVR_MEM_ADDR_W>(cfg, vol, opt).run();
}
}  // namespace tvr_tb
