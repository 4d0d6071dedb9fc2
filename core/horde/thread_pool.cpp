#include "core/horde/thread_pool.h"

#include <stdexcept>

namespace horde {

ThreadPool::ThreadPool(std::size_t threads) {
  if (threads == 0) throw std::invalid_argument("ThreadPool: threads = 0: expected at least 1");
  for (std::size_t t = 1; t < threads; ++t) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

std::size_t ThreadPool::drain(std::uint64_t generation, const std::function<void(std::size_t)>& task,
                              std::size_t count) {
  const std::uint64_t tag = (generation & 0xffffffffull) << 32;
  std::size_t ran = 0;
  std::uint64_t seen = next_.load();
  for (;;) {
    if ((seen & ~0xffffffffull) != tag || (seen & 0xffffffffull) >= count) return ran;
    if (!next_.compare_exchange_weak(seen, seen + 1)) continue;
    const std::size_t i = static_cast<std::size_t>(seen & 0xffffffffull);
    try {
      task(i);
    } catch (...) {
      errors_[i] = std::current_exception();
    }
    ++ran;
    seen = next_.load();
  }
}

void ThreadPool::finish(std::size_t ran) {
  if (ran == 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ += ran;
  if (finished_ == count_) done_.notify_all();
}

void ThreadPool::work() {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(std::size_t)>* task;
    std::size_t count;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      task = task_;
      count = count_;
    }
    finish(drain(seen, *task, count));
  }
}

void ThreadPool::run(std::size_t count, const std::function<void(std::size_t)>& task) {
  if (count == 0) return;
  if (count >= (std::size_t{1} << 32)) throw std::invalid_argument("ThreadPool::run: too many tasks");
  errors_.assign(count, nullptr);
  std::uint64_t generation;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    count_ = count;
    finished_ = 0;
    generation = ++generation_;
    next_.store((generation & 0xffffffffull) << 32);
  }
  if (!workers_.empty() && count > 1) wake_.notify_all();
  finish(drain(generation, task, count));
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return finished_ == count_; });
  }
  for (auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace horde
