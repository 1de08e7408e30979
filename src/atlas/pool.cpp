#include "taut/atlas/pool.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace taut::atlas {

void run_pool(const std::vector<Job>& jobs, int workers, const Runner& runner,
              const RowSink& on_row, const KeepGoing& keep_going) {
  std::atomic<size_t> next{0};
  std::mutex sink;
  std::exception_ptr sink_failure;  // the first row the sink could not take (a full disk)
  auto work = [&] {
    for (;;) {
      {
        std::lock_guard lock(sink);
        if (sink_failure || (keep_going && !keep_going())) return;
      }
      const size_t i = next++;
      if (i >= jobs.size()) return;
      Row row;
      try {
        row = runner(jobs[i]);
      } catch (const std::exception& e) {
        row.input = jobs[i].input;
        row.name = jobs[i].name;
        row.termination = "failed";
        row.error = e.what();
      }
      std::lock_guard lock(sink);
      if (sink_failure) return;
      try {
        on_row(row);
      } catch (...) {
        sink_failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  const int n = std::max(1, std::min(workers, static_cast<int>(jobs.size())));
  for (int k = 0; k < n; ++k) threads.emplace_back(work);
  for (auto& t : threads) t.join();
  if (sink_failure) std::rethrow_exception(sink_failure);
}

}  // namespace taut::atlas
