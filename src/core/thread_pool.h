#pragma once
// A fixed pool of worker threads for data-parallel loops over image rows. Results never depend
// on the thread count: work is split into index ranges and every index is computed the same way.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mm {

class ThreadPool {
 public:
  // threads <= 0: one per hardware thread (or $MM_THREADS when set).
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Calls fn(begin, end) over [0, n) in chunks of at least `grain` indices, on the workers and
  // the calling thread; returns when all are done. Nested calls from inside fn run inline.
  // The first exception thrown by fn is rethrown here.
  void parallel_for(int64_t n, const std::function<void(int64_t, int64_t)>& fn, int64_t grain = 1);

  // The process-wide pool used by the engine unless one is passed explicitly.
  static ThreadPool& global();
  // Replaces the global pool's size (call before heavy work; not thread-safe with running jobs).
  static void set_global_threads(int threads);

 private:
  struct Job;
  void worker_loop();
  void run_chunks(Job& job);

  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable cv_;
  Job* job_ = nullptr;
  uint64_t generation_ = 0;
  bool stop_ = false;
  std::mutex submit_mu_;
};

// Convenience: rows [0, height) in bands, fn(y0, y1).
inline void parallel_rows(ThreadPool& pool, int height, const std::function<void(int, int)>& fn) {
  pool.parallel_for(
      height, [&fn](int64_t a, int64_t b) { fn(static_cast<int>(a), static_cast<int>(b)); }, 1);
}

}  // namespace mm
