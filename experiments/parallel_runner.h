#pragma once
/// @file A fixed pool of worker threads over indexed jobs, with progress reporting.

#include <cstddef>
#include <functional>

namespace rcrs::experiments {

/// Called after each finished job with (jobs done, jobs total); calls are serialised.
using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

/// Runs job(i) for every i in [0, count) on `threads` workers (0 = hardware concurrency).
/// Jobs are taken in index order from a shared counter; a job writes its result into its own slot, so results
/// do not depend on the number of threads or on scheduling. The first exception thrown by a job stops the
/// remaining jobs and is rethrown here.
void run_parallel(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& job,
                  const ProgressFn& progress = {});

/// The thread count that `threads == 0` resolves to (at least 1).
unsigned resolve_thread_count(unsigned threads);

}  // namespace rcrs::experiments
