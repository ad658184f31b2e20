#pragma once
/// @file parallel_for.h
/// Independent work items on several threads: each worker takes the next index until none is
/// left; the first exception any item throws is rethrown once all workers have stopped.
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "stop.h"

namespace guardspeed {

/// Calls work(index, worker) for every index in [0, count), on `workers` threads (the calling
/// thread is worker 0). Items must not depend on each other; results go where each index says.
/// The caller's StopToken (stop.h) goes to every worker, and is checked before each item.
template <typename Work>
void parallel_for(int count, int workers, Work&& work) {
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const StopToken* stop = current_stop();
  const auto run = [&](int worker) {
    const StopScope scope(stop);
    try {
      for (int i = next++; i < count; i = next++) {
        check_stop();
        work(i, worker);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = count;  // the others stop at their next item
    }
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < workers && w < count; ++w) threads.emplace_back(run, w);
  run(0);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace guardspeed
