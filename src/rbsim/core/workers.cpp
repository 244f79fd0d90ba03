#include "rbsim/core/workers.hpp"

#include <algorithm>
#include <system_error>
#include <thread>
#include <vector>

namespace rbsim {

void run_workers(unsigned threads, std::size_t items, const std::function<void()>& worker) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(
      {threads, max_worker_threads,
       static_cast<unsigned>(std::min<std::size_t>(std::max<std::size_t>(items, 1), max_worker_threads))});
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      break; // no more threads to be had: run with those started
    }
  }
  worker();
  for (std::thread& t : pool) t.join();
}

} // namespace rbsim
