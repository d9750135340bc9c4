// sim_frame_lite: the frame runner for the reduced build of tvr_top (Vtvr_top_lite: the core
// of the iCE40 board, tb/CMakeLists.txt gives its parameters).
#include "Vtvr_top_lite.h"
#include "sim_run.h"

namespace tvr_tb {
SimResult sim_frame_lite(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt) {
  return SimRun<Vtvr_top_lite, 1, TVR_MEM_ADDR_W>(cfg, vol, opt).run();
}
}  // namespace tvr_tb
