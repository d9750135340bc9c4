// tvr::ThreadPool (thread_pool.h).
#include "thread_pool.h"

namespace tvr {

ThreadPool::ThreadPool(int threads) {
  for (int w = 1; w < threads; ++w) workers_.emplace_back(&ThreadPool::work, this, w);
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::run(const std::function<void(Team&)>& fn) {
  next_.store(0);
  arrived_.store(0);
  if (!workers_.empty()) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      job_ = &fn;
      busy_ = int(workers_.size());
      ++generation_;
    }
    wake_.notify_all();
  }
  Team team(*this, 0);
  fn(team);
  if (workers_.empty()) return;
  std::unique_lock<std::mutex> lock(mu_);
  done_.wait(lock, [this] { return busy_ == 0; });
  job_ = nullptr;
}

void ThreadPool::work(int worker) {
  uint64_t seen = 0;
  for (;;) {
    const std::function<void(Team&)>* job;
    {
      std::unique_lock<std::mutex> lock(mu_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    Team team(*this, worker);
    (*job)(team);
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (--busy_ == 0) done_.notify_one();
    }
  }
}

// The last thread to arrive starts the next round of tasks and lets the others pass; they
// spin a little (phases end close together), then sleep.
void ThreadPool::barrier() {
  const int n = threads();
  if (n == 1) {
    next_.store(0);
    return;
  }
  const uint32_t pass = passes_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == n) {
    arrived_.store(0, std::memory_order_relaxed);
    next_.store(0, std::memory_order_relaxed);
    {
      std::lock_guard<std::mutex> lock(mu_);
      passes_.store(pass + 1, std::memory_order_release);
    }
    passed_.notify_all();
    return;
  }
  for (int spin = 0; spin < 2000; ++spin) {
    if (passes_.load(std::memory_order_acquire) != pass) return;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  std::unique_lock<std::mutex> lock(mu_);
  passed_.wait(lock, [&] { return passes_.load(std::memory_order_acquire) != pass; });
}

}  // namespace tvr
