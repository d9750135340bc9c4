// MemModel: see mem_model.h.
#include "mem_model.h"

#include <algorithm>

namespace tvr_tb {

MemModel::MemModel(std::vector<std::vector<uint8_t>> banks, const MemOptions& options)
    : banks_(std::move(banks)), opt_(options), rng_(options.seed), queues_(banks_.size()), last_due_(banks_.size(), 0) {}

void MemModel::begin_cycle(uint64_t cycle) {
  cycle_ = cycle;
  stalled_ = 0;
  if (opt_.stall > 0) {
    std::bernoulli_distribution stall(opt_.stall);
    for (int p = 0; p < banks(); ++p)
      if (stall(rng_)) stalled_ |= 1u << p;
  }
  if (opt_.bandwidth > 0) credit_ = std::min(credit_ + opt_.bandwidth, std::max(opt_.bandwidth, 1.0));
  granted_ = 0;
}

uint32_t MemModel::ready(uint32_t valid_mask) {
  const uint32_t all = banks() >= 32 ? ~0u : ((1u << banks()) - 1);
  uint32_t r = hung_ ? 0 : all & ~stalled_;
  if (opt_.bandwidth > 0) {
    // Grant the requesting banks in round-robin order while credit lasts.
    double credit = credit_;
    uint32_t g = 0;
    for (int i = 0; i < banks(); ++i) {
      const int p = (rr_ + i) % banks();
      if ((r >> p & 1u) && (valid_mask >> p & 1u) && credit >= 1.0) {
        g |= 1u << p;
        credit -= 1.0;
      }
    }
    r = g;
  }
  granted_ = r;
  return r;
}

void MemModel::edge(uint32_t fire_mask, const std::vector<uint32_t>& addr, uint32_t rsp_valid_mask) {
  for (int p = 0; p < banks(); ++p)
    if (rsp_valid_mask >> p & 1u) queues_[p].pop_front();
  int fired = 0;
  for (int p = 0; p < banks(); ++p) {
    if (!(fire_mask >> p & 1u)) continue;
    ++fired;
    ++requests_;
    uint8_t data = 0;
    if (addr[p] < banks_[p].size()) {
      data = banks_[p][addr[p]];
    } else if (error_.empty()) {
      error_ = "memory: bank " + std::to_string(p) + " read at word " + std::to_string(addr[p]) + " beyond its " +
               std::to_string(banks_[p].size()) + " words (cycle " + std::to_string(cycle_) + ")";
    }
    uint64_t due = cycle_ + 1 + opt_.latency;
    if (opt_.jitter) due += std::uniform_int_distribution<unsigned>(0, opt_.jitter)(rng_);
    due = std::max(due, last_due_[p]);
    last_due_[p] = due;
    queues_[p].push_back({due, data});
    max_in_flight_ = std::max(max_in_flight_, queues_[p].size());
  }
  if (opt_.bandwidth > 0) {
    credit_ -= fired;
    rr_ = (rr_ + 1) % banks();
  }
}

void MemModel::drop_in_flight() {
  for (auto& q : queues_) q.clear();
  std::fill(last_due_.begin(), last_due_.end(), 0);
}

size_t MemModel::in_flight() const {
  size_t n = 0;
  for (const auto& q : queues_) n += q.size();
  return n;
}

uint32_t MemModel::rsp_valid() const {
  if (hung_) return 0;
  uint32_t v = 0;
  for (int p = 0; p < banks(); ++p)
    if (!queues_[p].empty() && queues_[p].front().due <= cycle_) v |= 1u << p;
  return v;
}

}  // namespace tvr_tb
