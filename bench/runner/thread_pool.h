// A fixed set of worker threads that take items from a shared counter until none are left
// (dynamic scheduling: a slow run does not hold up the items behind it). Each call of
// `work` gets the index of its worker, so callers can keep per-worker state (e.g. one
// PlanWorkspace per worker) without locks.
#pragma once

#include <cstddef>
#include <functional>

namespace trajlab {

// Runs work(worker, item) for every item in [0, count) on `threads` threads (at least 1;
// never more than count). Returns when every item is done. An exception escaping `work`
// stops the hand-out of new items and is rethrown here after the workers have joined.
void RunParallel(int threads, std::size_t count,
                 const std::function<void(int worker, std::size_t item)>& work);

}  // namespace trajlab
