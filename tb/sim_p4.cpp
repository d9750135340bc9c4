// sim_frame_p4: the frame runner for the P = 4 build of tvr_top (Vtvr_top_p4; Vtvr_top when
// FuseSoC's sim target (tvr.core) verilates it under the default name).
#ifdef TVR_SIM_P4_DEFAULT_PREFIX
#include "Vtvr_top.h"
using ModelP4 = Vtvr_top;
#else
#include "Vtvr_top_p4.h"
using ModelP4 = Vtvr_top_p4;
#endif
#include "sim_run.h"

namespace tvr_tb {
SimResult sim_frame_p4(const tvr::FrameConfig& cfg, const tvr::Volume& vol, const SimOptions& opt) {
  return SimRun<ModelP4, 4, TVR_MEM_ADDR_W>(cfg, vol, opt).run();
}
}  // namespace tvr_tb
