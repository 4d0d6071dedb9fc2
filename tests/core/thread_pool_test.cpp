// ThreadPool: every task of every batch runs exactly once, on any thread count, whether the
// workers are spinning (back-to-back batches) or asleep (a pause longer than the spin);
// exceptions come back by task index; bad sizes are refused with a message.
#include "core/horde/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <stdexcept>
#include <thread>
#include <vector>

namespace horde {
namespace {

// Runs `batches` batches of `count` tasks, each task adding its batch's number to its slot,
// and checks every slot holds exactly the sum of the batch numbers.
void expect_each_task_once(ThreadPool& pool, std::size_t batches, std::size_t count,
                           std::chrono::microseconds pause = std::chrono::microseconds{0}) {
  std::vector<std::atomic<std::uint64_t>> slots(count);
  std::uint64_t expected = 0;
  for (std::uint64_t b = 1; b <= batches; ++b) {
    pool.run(count, [&](std::size_t i) { slots[i].fetch_add(b); });
    expected += b;
    if (pause.count() > 0) std::this_thread::sleep_for(pause);
  }
  for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(slots[i].load(), expected) << "task " << i;
}

TEST(ThreadPool, RunsEveryTaskOnceInBackToBackBatches) {
  for (std::size_t threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (std::size_t count : {1, 2, 3, 17, 1000}) expect_each_task_once(pool, 2000, count);
  }
}

TEST(ThreadPool, WakesWorkersThatFellAsleep) {
  ThreadPool pool(3);
  // Pauses longer than the spin budget put the workers (and the caller's wait) to sleep.
  expect_each_task_once(pool, 5, 8, 2 * ThreadPool::kSpinBeforeSleep);
}

TEST(ThreadPool, WorkersShareTheTasks) {
  ThreadPool pool(2);
  std::atomic<int> both{0};
  // Each task waits (bounded) for the other task of its batch to have started: with two
  // threads, both tasks of one batch run concurrently at least once in 50 batches.
  for (int b = 0; b < 50 && both.load() == 0; ++b) {
    std::atomic<int> arrived{0};
    pool.run(2, [&](std::size_t) {
      arrived.fetch_add(1);
      for (int spin = 0; spin < 2'000'000 && arrived.load() < 2; ++spin) std::this_thread::yield();
      if (arrived.load() == 2) both.store(1);
    });
  }
  EXPECT_EQ(both.load(), 1);
}

TEST(ThreadPool, RethrowsTheFirstFailureByIndexAfterRunningAll) {
  for (std::size_t threads : {1, 2}) {
    ThreadPool pool(threads);
    std::atomic<int> ran{0};
    try {
      pool.run(10, [&](std::size_t i) {
        ran.fetch_add(1);
        if (i == 7) throw std::runtime_error("task 7");
        if (i == 3) throw std::runtime_error("task 3");
      });
      FAIL() << "expected an exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 3");
    }
    EXPECT_EQ(ran.load(), 10);
    expect_each_task_once(pool, 10, 5);  // usable after a failure
  }
}

TEST(ThreadPool, AcceptsStdFunctionAndEmptyBatches) {
  ThreadPool pool(2);
  std::vector<int> hits(4, 0);
  const std::function<void(std::size_t)> task = [&](std::size_t i) { ++hits[i]; };
  pool.run(4, task);
  pool.run(0, task);
  EXPECT_EQ(hits, (std::vector<int>{1, 1, 1, 1}));
}

TEST(ThreadPool, RefusesBadSizes) {
  EXPECT_THROW(
      {
        try {
          ThreadPool pool(0);
        } catch (const std::invalid_argument& e) {
          EXPECT_STREQ(e.what(), "ThreadPool: threads = 0: expected at least 1");
          throw;
        }
      },
      std::invalid_argument);
  ThreadPool pool(2);
  try {
    pool.run(ThreadPool::kMaxTasks + 1, [](std::size_t) {});
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "ThreadPool::run: 1048576 tasks: at most 1048575 per batch");
  }
}

}  // namespace
}  // namespace horde
