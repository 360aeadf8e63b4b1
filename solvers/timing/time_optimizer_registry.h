// The time optimisers by registered name (config `timeopt: {type: ...}`).
#pragma once

#include "core/registry.h"
#include "solvers/timing/time_optimizer.h"

namespace trajlab {

// single, scale_retry, min_scale, min_time (and whatever user code adds).
Registry<TimeOptimizer>& TimeOptimizerRegistry();

}  // namespace trajlab
