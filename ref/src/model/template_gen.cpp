// tvr::TemplateGen (ref/README.md section 2): digital lines and crossing tables.
// Twin of tvr_template_gen.
#include "tvr/template_gen.h"

#include <cstdlib>

namespace tvr {

TemplateGen::TemplateGen(const FrameConfig& cfg)
    : nk_(int(cfg.dims[cfg.k_axis])),
      tpl_a_(line(cfg.line_a, nk_)),
      tpl_b_(line(cfg.line_b, nk_)),
      cross_a_(crossing(tpl_a_)),
      cross_b_(crossing(tpl_b_)) {}

std::vector<int> TemplateGen::line(const LineParams& p, int nk) {
  std::vector<int> tpl(static_cast<size_t>(nk));
  uint32_t e = p.init;
  int off = 0;
  for (int s = 0; s < nk; ++s) {
    tpl[size_t(s)] = off;
    e += p.num;
    if (e >= p.den) {
      e -= p.den;
      off += p.neg ? -1 : 1;
    }
  }
  return tpl;
}

CrossTable TemplateGen::crossing(const std::vector<int>& tpl) {
  CrossTable cross{};
  const int nk = int(tpl.size());
  // |tpl| is non-decreasing by one at most per step: one sweep fills the table.
  int s = 0;
  for (int t = 0; t < kCrossSize; ++t) {
    while (s < nk && std::abs(tpl[size_t(s)]) < t) ++s;
    cross[size_t(t)] = uint16_t(s);
  }
  return cross;
}

}  // namespace tvr
