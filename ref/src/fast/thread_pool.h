// tvr::ThreadPool: a fixed set of worker threads that run one job at a time on every thread at
// once (the calling thread too, so a pool of 1 runs everything on the caller). Inside a job the
// threads share tasks (Team::tasks) and wait for each other (Team::barrier): a frame's stages
// run as phases of one job, so the workers wake once per frame.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tvr {

class ThreadPool {
 public:
  // One thread's view of the running job.
  class Team {
   public:
    int worker() const { return worker_; }  // 0 .. threads()-1; 0 is the calling thread
    // fn(task) for task = 0 .. tasks-1, each once, taken in order by whichever thread is free;
    // every thread of the team must call it, and it returns when all the tasks are done.
    template <class Fn>
    void tasks(size_t tasks, Fn&& fn) {
      for (size_t t = pool_.next_.fetch_add(1); t < tasks; t = pool_.next_.fetch_add(1)) fn(t);
      barrier();
    }
    // Returns when every thread of the team has called it.
    void barrier() { pool_.barrier(); }

   private:
    friend class ThreadPool;
    Team(ThreadPool& pool, int worker) : pool_(pool), worker_(worker) {}
    ThreadPool& pool_;
    int worker_;
  };

  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return int(workers_.size()) + 1; }
  // fn(team) on every thread at once; returns when all have returned.
  void run(const std::function<void(Team&)>& fn);

 private:
  void work(int worker);
  void barrier();

  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable wake_, done_, passed_;
  const std::function<void(Team&)>* job_ = nullptr;
  uint64_t generation_ = 0;
  int busy_ = 0;
  bool stop_ = false;
  // Team::tasks' next task, and the barrier: threads arrived, barriers passed.
  alignas(64) std::atomic<size_t> next_{0};
  alignas(64) std::atomic<int> arrived_{0};
  std::atomic<uint32_t> passes_{0};
};

}  // namespace tvr
