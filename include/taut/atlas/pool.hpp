#pragma once
// A local pool: N worker threads take jobs in order and run them; each finished row is handed to
// `on_row` on the calling thread's behalf, one at a time (the store is written by one thread).

#include <functional>
#include <vector>

#include "taut/atlas/jobs.hpp"
#include "taut/atlas/store.hpp"

namespace taut::atlas {

using Runner = std::function<Row(const Job&)>;
using RowSink = std::function<void(const Row&)>;
/// Asked before each job is started; false stops handing out jobs (runs in flight finish).
using KeepGoing = std::function<bool()>;

/// Runs every job with `workers` threads (at least 1). A runner that throws fails its row
/// (termination "failed", the message in `error`), not the pool. When `on_row` throws (the store
/// cannot be written), no further job starts, the runs in flight finish unrecorded, and the
/// exception is rethrown once every worker has stopped.
void run_pool(const std::vector<Job>& jobs, int workers, const Runner& runner,
              const RowSink& on_row, const KeepGoing& keep_going = {});

}  // namespace taut::atlas
