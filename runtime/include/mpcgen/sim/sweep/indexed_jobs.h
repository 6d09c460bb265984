// The local job runner of the sweeps: independent jobs 0 .. n-1 on one worker per core.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mpcgen::sim::sweep {

// Calls job(k) for every k < n on `threads` workers (0: one per core), each worker taking the next
// k; a job writes its result to slot k of the caller's storage, so what it computes does not
// depend on the scheduling. The first exception a job throws is rethrown once all workers stopped
// (the jobs not yet started are skipped).
template <typename Job>
void run_indexed_jobs(std::size_t n, unsigned threads, Job job) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned workers = static_cast<unsigned>(std::min<std::size_t>(n, threads > 0 ? threads : cores));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (std::size_t k = next++; k < n; k = next++) {
      try {
        job(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  if (n > 0) work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace mpcgen::sim::sweep
