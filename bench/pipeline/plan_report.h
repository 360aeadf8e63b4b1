// Human-readable reports of one plan, written once for every command that prints a plan
// (Ceres' Summary::BriefReport / FullReport): `trajlab plan`, `trajlab reproduce`, the
// Python module and user code.
#pragma once

#include <string>

#include "bench/pipeline/pipeline.h"

namespace trajlab {

// One line: status (and failed stage), duration, cost, segments, QP iterations and retries,
// total time. E.g. "success: 83.2 s, cost 1.2e-03 (snap), 20 segments, qp 14 iterations, 4.1 ms".
std::string BriefReport(const PlanResult& result);

// The stage table (type, status, time, message per stage), then the cost, violation and
// shape figures and the QP's retries when a trajectory was produced, then the status line.
std::string FullReport(const PlanResult& result);

}  // namespace trajlab
