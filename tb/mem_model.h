// MemModel: the P-bank volume memory the core reads, holding the skewed layout of the
// reference's AddrUnit::memory_image(). Per bank: valid/ready requests, in-order responses
// after a latency, no back-pressure on responses (rtl/README.md "Top-level interface").
//   latency  N: a response is valid 1 + N cycles after its request was accepted (N = 0:
//               block-RAM timing), plus a random 0..jitter per request, still in order.
//   stall    p: each cycle each bank's ready is low with probability p.
//   bandwidth B: at most B requests accepted per cycle over all banks (0: no limit);
//               fractional B accumulates credit.
#pragma once
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <vector>

namespace tvr_tb {

struct MemOptions {
  unsigned latency = 0;
  unsigned jitter = 0;
  double stall = 0.0;
  double bandwidth = 0.0;
  uint64_t seed = 1;
};

class MemModel {
 public:
  MemModel(std::vector<std::vector<uint8_t>> banks, const MemOptions& options);

  int banks() const { return int(banks_.size()); }
  // New contents (a volume reloaded between frames; nothing may be in flight).
  void replace(std::vector<std::vector<uint8_t>> banks) { banks_ = std::move(banks); }
  const std::vector<std::vector<uint8_t>>& contents() const { return banks_; }
  // A memory that stops answering: no request accepted, no response, until hang(false).
  void hang(bool on) { hung_ = on; }
  bool hung() const { return hung_; }
  // Forget the requests in flight (the memory, or the whole system, was reset).
  void drop_in_flight();
  size_t in_flight() const;
  // Start of a cycle: draws this cycle's stalls.
  void begin_cycle(uint64_t cycle);
  // Ready per bank (bit p) for this cycle, given the banks that request.
  uint32_t ready(uint32_t valid_mask);
  // At the clock edge: accept the requests of `fire_mask` (addresses per bank) and retire
  // the responses that were valid.
  void edge(uint32_t fire_mask, const std::vector<uint32_t>& addr, uint32_t rsp_valid_mask);
  // Responses valid in the cycle after begin_cycle(): bit p, and the data of bank p.
  uint32_t rsp_valid() const;
  uint8_t rsp_data(int bank) const { return queues_[bank].empty() ? 0 : queues_[bank].front().data; }

  uint64_t requests() const { return requests_; }
  size_t max_in_flight() const { return max_in_flight_; }
  // Out-of-range requests seen (first one described), empty when none.
  const std::string& error() const { return error_; }

 private:
  struct Pending {
    uint64_t due;
    uint8_t data;
  };
  std::vector<std::vector<uint8_t>> banks_;
  MemOptions opt_;
  std::mt19937_64 rng_;
  std::vector<std::deque<Pending>> queues_;
  std::vector<uint64_t> last_due_;
  uint32_t stalled_ = 0;
  bool hung_ = false;
  uint64_t cycle_ = 0;
  double credit_ = 0;
  int rr_ = 0;
  uint32_t granted_ = 0;
  uint64_t requests_ = 0;
  size_t max_in_flight_ = 0;
  std::string error_;
};

}  // namespace tvr_tb
