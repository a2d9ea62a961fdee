// File: runtime/src/parallel.cpp
// Purpose: implementation of cgaprt::parallel_for (see parallel.hpp).
#include "cgaprt/rotation/parallel.hpp"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace cgaprt {

int default_thread_count() { return std::max(1u, std::thread::hardware_concurrency()); }

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t, std::size_t, int)>& body) {
  if (threads <= 0) threads = default_thread_count();
  const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(n, 1));
  if (t <= 1) {
    body(0, n, 0);
    return;
  }
  std::exception_ptr first_error;
  std::mutex error_mutex;
  auto run = [&](std::size_t i) {
    try {
      body(n * i / t, n * (i + 1) / t, static_cast<int>(i));
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!first_error) first_error = std::current_exception();
    }
  };
  // A thread that cannot start (address space or thread limits) must not end the process: its chunk
  // and every later one run on the calling thread, with the same boundaries, so results do not change.
  std::vector<std::thread> pool;
  std::size_t started = 0;
  try {
    pool.reserve(t);
    for (; started < t; ++started) pool.emplace_back(run, started);
  } catch (const std::exception&) {
  }
  for (std::size_t i = started; i < t; ++i) run(i);
  for (auto& th : pool) th.join();
  if (first_error) std::rethrow_exception(first_error);
}

}  // namespace cgaprt
