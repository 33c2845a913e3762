// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <functional>

namespace auvplan {

/// Number of worker threads to use when the user asked for `requested` (0 = all cores).
unsigned resolve_thread_count(unsigned requested);

/// Calls task(i) for every i in [0, count) on up to `threads` threads (0 = all cores). Tasks are
/// handed out in index order; each task must write only its own slot of the output, so the result
/// is the same for any thread count. The first exception thrown by a task is rethrown after all
/// threads stop; the remaining tasks are skipped.
void parallel_for(std::size_t count, unsigned threads,
                  const std::function<void(std::size_t)>& task);

}  // namespace auvplan
