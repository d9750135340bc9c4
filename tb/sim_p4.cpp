// sim_frame_p4: the frame runner for the P = 4 build of tvr_top (Vtvr_top_p4).
#include "Vtvr_top_p4.h"
#include "sim_run.h"

namespace tvr_tb {
SimResult sim_frame_p4(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt) {
  return SimRun<Vtvr_top_p4, 4, TVR_MEM_ADDR_W>(cfg, vol, opt).run();
}
}  // namespace tvr_tb
