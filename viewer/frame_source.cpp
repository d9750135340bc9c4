// One frame of the viewer (frame_source.h).
#include "frame_source.h"

#include <chrono>
#include <cstdio>

#include "tvr/cli_options.h"
#include "tvr/renderer.h"

#ifdef TVR_VIEW_HAVE_RTL
#include "compare.h"
#include "sim.h"
#endif

namespace tvr_view {

namespace {

bool gray_of(const tvr::FrameConfig& cfg) {
  return cfg.op == tvr::Op::Slice || (cfg.mode != tvr::Mode::Composite && !cfg.shade);
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

tvr::Image display_image(const tvr::Image& img, bool gray) {
  tvr::Image out = img;
  for (uint32_t& p : out.rgba) {
    const uint32_t r = p & 0xff;
    p = gray ? tvr::gray_rgba(r) : (p | 0xff000000u);
  }
  return out;
}

Frame render_state(const Session& session, const ViewerState& state) {
  Frame f;
  try {
    const tvr::CliOptions o = state_options(session.volume, session.source, session.flags, state, &f.args);
    const tvr::FrameConfig cfg = tvr::make_config(o, session.volume);
    char line[200];
    if (cfg.op == tvr::Op::Render)
      std::snprintf(line, sizeof line, "base plane %ux%u, k axis %c, P = %u, viewport %ux%u", cfg.bp_w, cfg.bp_h,
                    "xyz"[cfg.k_axis], cfg.lanes, cfg.out_w, cfg.out_h);
    else
      std::snprintf(line, sizeof line, "slice %s at %.2f, viewport %ux%u", state.preset.c_str(), state.position,
                    cfg.out_w, cfg.out_h);
    f.info = line;
    const auto t0 = std::chrono::steady_clock::now();
    if (session.rtl) {
#ifdef TVR_VIEW_HAVE_RTL
      const tvr_tb::SimResult r = tvr_tb::sim_frame(cfg, session.volume, tvr_tb::SimOptions{});
      f.ms = ms_since(t0);
      if (!r.failure.empty()) throw tvr::Error("RTL: " + r.failure);
      if (r.status & tvr::reg::kStatusError)
        throw tvr::Error("RTL: the core ended the frame with error code " + std::to_string(r.error_code));
      f.cycles = r.counters.cycles;
      const tvr::FrameResult ref = session.renderer->render(cfg);
      f.exact = tvr_tb::first_difference(r.image, ref.image) ? 0 : 1;
      std::snprintf(line, sizeof line, "\nRTL: %llu cycles, %llu samples (%.2f per cycle)",
                    (unsigned long long)r.counters.cycles, (unsigned long long)r.counters.samples,
                    r.counters.cycles ? double(r.counters.samples) / double(r.counters.cycles) : 0.0);
      f.info += line;
      f.image = display_image(r.image, gray_of(cfg));
#else
      throw tvr::Error("--rtl: this build has no Verilated core (configure with TVR_BUILD_RTL=ON)");
#endif
    } else {
      const tvr::FrameResult r = session.renderer->render(cfg);
      f.ms = ms_since(t0);
      if (cfg.op == tvr::Op::Render) {
        std::snprintf(line, sizeof line, "\n%llu samples, %llu bricks leaped", (unsigned long long)r.stats.samples,
                      (unsigned long long)r.stats.leaps);
        f.info += line;
      }
      f.image = display_image(r.image, gray_of(cfg));
    }
  } catch (const std::exception& e) {
    f.error = e.what();
    f.image = {};
  }
  return f;
}

}  // namespace tvr_view
