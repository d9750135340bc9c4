// tvr::render_frame: the stages of one frame in pipeline order (twin of tvr_top).
#include "tvr/renderer.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include "tvr/addr_unit.h"
#include "tvr/compositor.h"
#include "tvr/error.h"
#include "tvr/leap_traverser.h"
#include "tvr/ray_dispatch.h"
#include "tvr/shade.h"
#include "tvr/slice.h"
#include "tvr/template_gen.h"
#include "tvr/warp.h"

namespace tvr {

namespace {

void check(const FrameConfig& cfg, const Volume& vol) {
  if (const std::string e = cfg.validate(); !e.empty()) throw Error(e);
  for (int i = 0; i < 3; ++i)
    if (uint32_t(vol.dims[i]) != cfg.dims[i] || vol.data.size() != vol.size())
      throw Error("render: volume '" + vol.name + "' does not match the frame configuration's dims");
}

// One thread's share: rows r with r % stride == first.
void render_rows(const FrameConfig& cfg, const TemplateGen& tpl, const BrickMap& bricks, const AddrUnit& au,
                 const BankImage& mem, uint32_t first, uint32_t stride, BasePlaneImage& bp, FrameStats& st,
                 std::vector<uint32_t>* visits) {
  RayDispatch dispatch(cfg);
  LeapTraverser trav(cfg, tpl, bricks);
  Compositor comp(cfg);
  Beat beat;
  for (uint32_t r = first; r < cfg.bp_h; r += stride) {
    for (uint32_t n = 0; n < dispatch.bundles_per_row(); ++n) {
      const Bundle bd = dispatch.bundle(r, n);
      comp.reset(bd.live);
      trav.begin(bd);
      ++st.bundles;
      while (trav.next(comp, beat)) {
        if (beat.kind == Beat::Kind::Leap) {
          ++st.leaps;
          st.leap_steps += beat.n;
          st.voxels_visited += uint64_t(beat.n) * cfg.lanes;
          for (uint32_t l = 0; l < cfg.lanes; ++l) comp.leap(l, beat.n);
          continue;
        }
        for (uint32_t l = 0; l < cfg.lanes; ++l) {
          if (!(beat.mask >> l & 1)) continue;
          const uint32_t a = uint32_t(beat.a_lo + int32_t(l)), b = uint32_t(beat.b);
          const BankAddr ba = au.address_abk(a, b, beat.k);
          const uint32_t v = mem[ba.bank][ba.word];
          ++st.samples;
          ++st.voxels_visited;
          if (visits) {
            const auto p = au.to_xyz(a, b, beat.k);
            ++(*visits)[p[0] + size_t(cfg.dims[0]) * (p[1] + size_t(cfg.dims[1]) * p[2])];
          }
          comp.sample(l, v, beat.s, a, b, beat.k);
        }
      }
      if (trav.early_terminated()) ++st.early_term;
      for (uint32_t l = 0; l < bd.live; ++l) bp.at(int(bd.col + l), int(r)) = comp.pixel(l);
    }
  }
}

}  // namespace

BasePlaneImage render_base_plane(const FrameConfig& cfg, const Volume& vol, int threads, FrameStats& stats,
                                 const FrameDebug& debug) {
  check(cfg, vol);
  if (cfg.op != Op::Render) throw Error("render: the frame configuration is not a render (op = slice)");
  const BrickMap bricks = BrickScan::run(vol);
  const TemplateGen tpl(cfg);
  const AddrUnit au(cfg);
  const BankImage mem = au.memory_image(vol);

  BasePlaneImage bp;
  bp.w = int(cfg.bp_w);
  bp.h = int(cfg.bp_h);
  bp.px.assign(size_t(bp.w) * bp.h, BpPixel{});

  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  if (debug.visits) {
    threads = 1;
    debug.visits->assign(vol.size(), 0);
  }
  threads = std::min<int>(threads, int(cfg.bp_h));
  std::vector<FrameStats> part(static_cast<size_t>(threads));
  if (threads == 1) {
    render_rows(cfg, tpl, bricks, au, mem, 0, 1, bp, part[0], debug.visits);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back(render_rows, std::cref(cfg), std::cref(tpl), std::cref(bricks), std::cref(au), std::cref(mem),
                        uint32_t(t), uint32_t(threads), std::ref(bp), std::ref(part[size_t(t)]), static_cast<std::vector<uint32_t>*>(nullptr));
    for (auto& th : pool) th.join();
  }
  for (const FrameStats& p : part) {
    stats.samples += p.samples;
    stats.leaps += p.leaps;
    stats.leap_steps += p.leap_steps;
    stats.bundles += p.bundles;
    stats.early_term += p.early_term;
    stats.voxels_visited += p.voxels_visited;
  }
  return bp;
}

FrameResult render_frame(const FrameConfig& cfg, const Volume& vol, int threads) {
  return render_frame(cfg, vol, threads, FrameDebug{});
}

FrameResult render_frame(const FrameConfig& cfg, const Volume& vol, int threads, const FrameDebug& debug) {
  const auto t0 = std::chrono::steady_clock::now();
  FrameResult res;
  check(cfg, vol);
  if (cfg.op == Op::Slice) {
    res.image = slice_image(cfg, vol);
  } else {
    res.bp = render_base_plane(cfg, vol, threads, res.stats, debug);
    Shade(cfg).run(res.bp, vol);
    res.image = warp_image(cfg, res.bp);
  }
  res.stats.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace tvr
