#include "core/horde/thread_pool.h"

#include <stdexcept>
#include <string>

namespace horde {
namespace {

constexpr unsigned kTagShift = 40, kCountShift = 20;
constexpr std::uint64_t kFieldMask = (std::uint64_t{1} << 20) - 1;  // count and index fields
constexpr std::uint64_t kTagMask = (std::uint64_t{1} << 24) - 1;

// A short busy-wait hint, so a spinning thread leaves the core's pipeline to its sibling.
inline void pause() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Spins until `done()` or until ThreadPool::kSpinBeforeSleep has passed; true if done.
template <class Done>
bool spin_until(Done done) {
  const auto deadline = std::chrono::steady_clock::now() + ThreadPool::kSpinBeforeSleep;
  for (unsigned round = 1;; ++round) {
    if (done()) return true;
    pause();
    // Reading the clock costs ~20 ns; once every 64 rounds keeps the wake-up latency tiny.
    if (round % 64 == 0) {
      if (std::chrono::steady_clock::now() > deadline) return done();
      std::this_thread::yield();  // lets another runnable thread have this core
    }
  }
}

}  // namespace

ThreadPool::ThreadPool(std::size_t threads) {
  if (threads == 0) throw std::invalid_argument("ThreadPool: threads = 0: expected at least 1");
  for (std::size_t t = 1; t < threads; ++t) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  stopping_.store(true);
  {
    std::lock_guard<std::mutex> lock(mutex_);
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::wait_for_batch(std::uint64_t seen) {
  auto ready = [&] { return batch_.load() != seen || stopping_.load(); };
  if (spin_until(ready)) return;
  std::unique_lock<std::mutex> lock(mutex_);
  // Announced before the check (both sequentially consistent), so run_batch either sees a
  // sleeper and notifies, or this check sees its new batch number.
  sleeping_workers_.fetch_add(1);
  wake_.wait(lock, ready);
  sleeping_workers_.fetch_sub(1);
}

void ThreadPool::wait_for_finish(std::size_t count) {
  auto done = [&] { return finished_.load() == count; };
  if (spin_until(done)) return;
  std::unique_lock<std::mutex> lock(mutex_);
  caller_sleeping_.store(true);  // same handshake as wait_for_batch, with finish()
  done_.wait(lock, done);
  caller_sleeping_.store(false);
}

std::size_t ThreadPool::drain(std::uint64_t batch) {
  std::size_t ran = 0;
  std::uint64_t word = claim_.load(std::memory_order_acquire);
  for (;;) {
    if ((word >> kTagShift) != (batch & kTagMask)) return ran;
    const std::size_t count = (word >> kCountShift) & kFieldMask, index = word & kFieldMask;
    if (index >= count) return ran;
    if (!claim_.compare_exchange_weak(word, word + 1, std::memory_order_acq_rel, std::memory_order_acquire))
      continue;
    // Read after the claim: the batch cannot finish before this task does, so these are its.
    const Invoke invoke = invoke_.load(std::memory_order_acquire);
    void* const task = task_.load(std::memory_order_acquire);
    try {
      invoke(task, index);
    } catch (...) {
      errors_[index] = std::current_exception();
    }
    ++ran;
    word = claim_.load(std::memory_order_acquire);
  }
}

void ThreadPool::finish(std::size_t ran) {
  if (ran == 0) return;
  const std::size_t total = finished_.fetch_add(ran) + ran;
  const std::size_t count = (claim_.load() >> kCountShift) & kFieldMask;
  if (total == count && caller_sleeping_.load()) {
    std::lock_guard<std::mutex> lock(mutex_);
    done_.notify_one();
  }
}

void ThreadPool::work() {
  std::uint64_t seen = 0;
  for (;;) {
    wait_for_batch(seen);
    if (stopping_.load()) return;
    seen = batch_.load();
    finish(drain(seen));
  }
}

void ThreadPool::run_batch(std::size_t count, void* task, Invoke invoke) {
  if (count == 0) return;
  if (count > kMaxTasks)
    throw std::invalid_argument("ThreadPool::run: " + std::to_string(count) + " tasks: at most " +
                                std::to_string(kMaxTasks) + " per batch");
  errors_.assign(count, nullptr);  // reuses its storage once it has held the largest batch
  if (workers_.empty() || count == 1) {
    for (std::size_t i = 0; i < count; ++i) try {
        invoke(task, i);
      } catch (...) {
        errors_[i] = std::current_exception();
      }
  } else {
    finished_.store(0, std::memory_order_relaxed);
    task_.store(task, std::memory_order_relaxed);
    invoke_.store(invoke, std::memory_order_relaxed);
    const std::uint64_t batch = batch_.load(std::memory_order_relaxed) + 1;
    claim_.store(((batch & kTagMask) << kTagShift) | (std::uint64_t{count} << kCountShift), std::memory_order_release);
    batch_.store(batch);
    if (sleeping_workers_.load() > 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      wake_.notify_all();
    }
    finish(drain(batch));
    wait_for_finish(count);
  }
  for (auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

}  // namespace horde
