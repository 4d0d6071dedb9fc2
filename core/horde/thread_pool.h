// A fixed pool of worker threads that runs a batch of independent tasks and waits for all
// of them. Results never depend on the number of threads: each task's arithmetic is fixed by
// its index, and tasks share no accumulators. With one thread the caller runs every task.
//
// A Horde step runs two or three short batches, so the cost of starting and ending one
// matters. Idle threads first spin on an atomic batch number for up to kSpinBeforeSleep, and
// only then sleep on a condition variable; the caller likewise spins, then sleeps, while it
// waits for the batch's last task. Measured on the project's VM (2 threads, two ~1 µs tasks
// per batch, 50 µs of serial work between batches): 3.1 µs per batch, against 9.4 µs when
// every batch woke sleeping workers through the condition variable.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace horde {

class ThreadPool {
 public:
  // How long an idle thread spins before it sleeps: longer than the gaps between the batches
  // of consecutive steps, short enough that an idle run does not hold a core for long.
  static constexpr std::chrono::microseconds kSpinBeforeSleep{2000};
  static constexpr std::size_t kMaxTasks = (std::size_t{1} << 20) - 1;  // tasks per batch

  explicit ThreadPool(std::size_t threads);  // threads >= 1 (the caller counts as one)
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t threads() const noexcept { return workers_.size() + 1; }
  // Runs task(0) .. task(count-1), spread over the threads; returns when all are done.
  // An exception thrown by a task is rethrown here (the first one, by task index).
  // `task` is called through a plain function pointer: no std::function, no allocation.
  template <class Task>
  void run(std::size_t count, Task&& task) {
    using Stored = std::remove_reference_t<Task>;
    void* address = const_cast<void*>(static_cast<const void*>(std::addressof(task)));
    run_batch(count, address, [](void* t, std::size_t i) { (*static_cast<Stored*>(t))(i); });
  }

 private:
  using Invoke = void (*)(void* task, std::size_t index);

  void run_batch(std::size_t count, void* task, Invoke invoke);
  void work();                               // worker loop
  void wait_for_batch(std::uint64_t seen);   // until the batch number differs from `seen`
  void wait_for_finish(std::size_t count);   // until `count` tasks of this batch finished
  std::size_t drain(std::uint64_t batch);    // runs tasks of `batch` until none is left
  void finish(std::size_t ran);              // counts finished tasks, wakes the caller if last

  std::vector<std::thread> workers_;
  // Batch number (how many batches were started); workers wait for it to change.
  std::atomic<std::uint64_t> batch_{0};
  // The open batch's claim word: batch tag (bits 40–63), task count (20–39), next index (0–19).
  // A task is claimed by a CAS on this word, so a late worker can never run a task of another
  // batch, and while a claimed task runs its batch (and its task object) is still alive.
  std::atomic<std::uint64_t> claim_{0};
  std::atomic<void*> task_{nullptr};       // the open batch's task object
  std::atomic<Invoke> invoke_{nullptr};    // calls task_ with an index
  std::atomic<std::size_t> finished_{0};   // tasks finished in the open batch
  std::atomic<bool> stopping_{false};      // set by the destructor
  std::atomic<int> sleeping_workers_{0};   // workers asleep (or about to be) on wake_
  std::atomic<bool> caller_sleeping_{false};  // the caller is asleep (or about to be) on done_
  std::mutex mutex_;                       // guards the two condition variables' sleeps
  std::condition_variable wake_, done_;
  std::vector<std::exception_ptr> errors_;  // per task of the open batch
};

}  // namespace horde
