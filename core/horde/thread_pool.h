// A fixed pool of worker threads that runs a batch of independent tasks and waits for all
// of them. Results never depend on the number of threads: each task's arithmetic is fixed by
// its index, and tasks share no accumulators. With one thread the caller runs every task.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace horde {

class ThreadPool {
 public:
  explicit ThreadPool(std::size_t threads);  // threads >= 1 (the caller counts as one)
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t threads() const noexcept { return workers_.size() + 1; }
  // Runs task(0) .. task(count-1), spread over the threads; returns when all are done.
  // An exception thrown by a task is rethrown here (the first one, by task index).
  void run(std::size_t count, const std::function<void(std::size_t)>& task);

 private:
  void work();  // worker loop
  // Runs tasks of batch `generation` until none is left; returns how many it ran.
  std::size_t drain(std::uint64_t generation, const std::function<void(std::size_t)>& task, std::size_t count);
  void finish(std::size_t ran);  // adds to finished_ and wakes run() when the batch is complete

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* task_ = nullptr;
  std::size_t count_ = 0;
  // Next task index (low 32 bits) tagged with its batch number (high 32 bits), so a late
  // worker can never take a task of a newer batch.
  std::atomic<std::uint64_t> next_{0};
  std::size_t finished_ = 0;      // tasks finished in this batch (guarded by mutex_)
  std::uint64_t generation_ = 0;  // batch number, so a worker runs each batch once
  bool stopping_ = false;
  std::vector<std::exception_ptr> errors_;  // per task of the batch
};

}  // namespace horde
