#pragma once
// Parallel loops of independent work items (sweep points, study pairs): `worker` pulls items until none is left.
#include <cstddef>
#include <functional>

namespace rbsim {

inline constexpr unsigned max_worker_threads = 256; ///< more threads than this is an input error (--threads)

/// Runs `worker` on up to `threads` threads (0: all cores; never more than max_worker_threads or `items`), the
/// calling thread among them. A thread the system refuses to create (a memory or process limit) is not started;
/// the others take its share, so the loop still completes.
void run_workers(unsigned threads, std::size_t items, const std::function<void()>& worker);

} // namespace rbsim
