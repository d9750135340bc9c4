// tvr: the command line of the reference renderer. `tvr render SOURCE [flags]` renders a
// frame exactly as the core does; `tvr slice SOURCE [flags]` extracts a slice. Flags and exit
// codes: ref/README.md, "Usage". Twin: tb/tvr_sim.cpp (the same command line on the RTL).
#include <cstdio>
#include <iostream>

#include "tvr/cli_options.h"
#include "tvr/ideal.h"
#include "tvr/image_io.h"
#include "tvr/renderer.h"

namespace {

bool gray_mode(const tvr::FrameConfig& cfg) { return cfg.op == tvr::Op::Slice || (cfg.mode != tvr::Mode::Composite && !cfg.shade); }

tvr::ImageKind color_kind(const tvr::FrameConfig& cfg) {
  if (gray_mode(cfg)) return tvr::ImageKind::Gray8;
  return cfg.mode == tvr::Mode::Composite ? tvr::ImageKind::Rgba8 : tvr::ImageKind::Rgb8;
}

int run(int argc, char** argv) {
  tvr::CliParser parser("tvr");
  const tvr::CliOptions o = parser.parse(argc, argv);
  if (o.help) {
    std::cout << parser.usage();
    return 0;
  }
  const tvr::Volume vol = tvr::load_source(o);
  const tvr::FrameConfig cfg = tvr::make_config(o, vol);
  const tvr::FrameResult res = tvr::render_frame(cfg, vol, o.threads);

  double psnr = 0;
  if (o.stats && cfg.op == tvr::Op::Render) psnr = tvr::psnr(res.image, tvr::ideal_render(vol, o.view, o.render));

  if (!o.out.empty()) tvr::write_image(o.out, res.image, color_kind(cfg));
  if (!o.depth_out.empty()) tvr::write_image(o.depth_out, res.image, tvr::ImageKind::Depth16);
  if (!o.base_plane_out.empty()) {
    if (cfg.mode == tvr::Mode::Average) {
      std::vector<uint16_t> mean(res.bp.px.size());
      for (size_t i = 0; i < mean.size(); ++i) mean[i] = res.bp.px[i].mean88;
      tvr::write_gray16(o.base_plane_out, res.bp.w, res.bp.h, mean);
    } else {
      tvr::Image bp;
      bp.w = res.bp.w;
      bp.h = res.bp.h;
      for (const tvr::BpPixel& p : res.bp.px) {
        bp.rgba.push_back(p.rgba);
        bp.depth.push_back(p.depth);
      }
      tvr::write_image(o.base_plane_out, bp, color_kind(cfg));
    }
  }

  if (o.stats) {
    const tvr::FrameStats& s = res.stats;
    std::printf("image          %dx%d\n", res.image.w, res.image.h);
    if (cfg.op == tvr::Op::Render) {
      std::printf("base plane     %ux%u, P = %u, k axis %c%s\n", cfg.bp_w, cfg.bp_h, cfg.lanes, "xyz"[cfg.k_axis],
                  cfg.k_dir ? " (descending)" : "");
      std::printf("bundles        %llu (%llu ended early)\n", (unsigned long long)s.bundles, (unsigned long long)s.early_term);
      std::printf("samples        %llu\n", (unsigned long long)s.samples);
      std::printf("bricks leaped  %llu (%llu steps)\n", (unsigned long long)s.leaps, (unsigned long long)s.leap_steps);
      std::printf("voxels visited %llu of %zu\n", (unsigned long long)s.voxels_visited, vol.size());
    }
    std::printf("time           %.2f ms\n", s.ms);
    if (cfg.op == tvr::Op::Render) std::printf("psnr vs ideal  %.2f dB\n", psnr);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const tvr::UsageError& e) {
    std::cerr << "tvr: " << e.what() << "\n(tvr --help lists the flags)\n";
    return 2;
  } catch (const tvr::Error& e) {
    std::cerr << "tvr: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "tvr: internal error: " << e.what() << "\n";
    return 1;
  }
}
