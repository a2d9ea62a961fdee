// File: runtime/include/cgaprt/rotation/parallel.hpp
// Purpose: the one thread-pool-free parallel loop of the runtime (projection, bake): static chunking
// over std::thread, so results are deterministic for a given thread count.
#pragma once
#include <cstddef>
#include <functional>

namespace cgaprt {

// Number of worker threads to use when the caller passes 0 (hardware concurrency, at least 1).
int default_thread_count();

// Calls body(begin, end, thread_index) on contiguous chunks of [0, n); chunk boundaries depend only on
// n and threads. Exceptions thrown by a body are rethrown (the first one) after all threads join.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t, std::size_t, int)>& body);

}  // namespace cgaprt
