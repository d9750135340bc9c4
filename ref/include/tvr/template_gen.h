// tvr::TemplateGen: the digital-line generator (ref/README.md section 2). From the frame's two
// line parameter sets it writes the ray template tpl_a[s], tpl_b[s] (s = 0 .. Nk-1) and the
// crossing tables cross_a[t], cross_b[t] (t = 0 .. 256). Twin of tvr_template_gen.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "tvr/frame_config.h"

namespace tvr {

constexpr int kCrossSize = 257;
using CrossTable = std::array<uint16_t, kCrossSize>;

class TemplateGen {
 public:
  explicit TemplateGen(const FrameConfig& cfg);

  // One digital line: offsets off[s] for s = 0 .. nk-1.
  static std::vector<int> line(const LineParams& p, int nk);
  // cross[t] = smallest s with |tpl[s]| >= t, or tpl.size() if none; cross[0] = 0.
  static CrossTable crossing(const std::vector<int>& tpl);

  int nk() const { return nk_; }
  const std::vector<int>& tpl_a() const { return tpl_a_; }
  const std::vector<int>& tpl_b() const { return tpl_b_; }
  const CrossTable& cross_a() const { return cross_a_; }
  const CrossTable& cross_b() const { return cross_b_; }

 private:
  int nk_;
  std::vector<int> tpl_a_, tpl_b_;
  CrossTable cross_a_, cross_b_;
};

}  // namespace tvr
