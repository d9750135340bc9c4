// tvr::RayDispatch: bundles in row order (ref/README.md section 3). Twin of tvr_ray_dispatch.
#include "tvr/ray_dispatch.h"

#include <algorithm>

namespace tvr {

Bundle RayDispatch::bundle(uint32_t row, uint32_t n) const {
  Bundle b;
  b.row = row;
  b.col = n * cfg_.lanes;
  b.i_lo = cfg_.i0 + int32_t(b.col);
  b.j = cfg_.j0 + int32_t(row);
  b.live = std::min(cfg_.lanes, cfg_.bp_w - b.col);
  return b;
}

bool RayDispatch::next(Bundle& out) {
  if (row_ >= cfg_.bp_h) return false;
  out = bundle(bp_stream_row(cfg_, row_), n_);
  if (++n_ == bundles_per_row()) {
    n_ = 0;
    ++row_;
  }
  return true;
}

}  // namespace tvr
