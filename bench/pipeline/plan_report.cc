#include "bench/pipeline/plan_report.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace trajlab {
namespace {

std::string Number(double value, int precision = 4) {
  if (std::isnan(value)) return "n/a";
  std::ostringstream os;
  os << std::setprecision(precision) << value;
  return os.str();
}

std::string Millis(double seconds) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f ms", seconds * 1e3);
  return text;
}

const char* OrderName(int order) {
  static const char* const kNames[] = {"position", "velocity", "acceleration", "jerk", "snap"};
  return order >= 0 && order <= 4 ? kNames[order] : "?";
}

std::string StatusText(const PlanResult& r) {
  return std::string(ToString(r.status)) +
         (r.failed_stage.empty() ? "" : " (stage " + r.failed_stage + ")");
}

}  // namespace

std::string BriefReport(const PlanResult& r) {
  std::ostringstream os;
  os << StatusText(r);
  if (r.has_trajectory()) {
    const PlanMetrics& m = r.metrics;
    os << ": " << Number(m.duration_s) << " s, cost " << Number(m.cost) << " ("
       << OrderName(m.cost_order) << "), " << m.segments << " segments";
  }
  if (!r.qp.solution.backend.empty()) {
    os << ", qp " << r.qp.solution.iterations << " iterations";
    if (r.qp.tries > 0) os << " (" << r.qp.tries + 1 << " solves)";
  }
  os << ", " << Millis(r.total_time_s);
  return os.str();
}

std::string FullReport(const PlanResult& r) {
  std::ostringstream out;
  for (const StageRecord& s : r.stages) {
    out << "  " << std::left << std::setw(13) << s.stage << std::setw(17)
        << (s.type.empty() ? "-" : s.type) << std::setw(16)
        << (s.ran ? ToString(s.status) : "not run") << std::right << std::setw(12)
        << (s.ran ? Millis(s.time_s) : "") << (s.message.empty() ? "" : "  " + s.message)
        << "\n";
  }
  out << "total: " << Millis(r.total_time_s) << "\n";
  const PlanMetrics& m = r.metrics;
  if (r.has_trajectory()) {
    out << "cost: " << Number(m.cost, 6) << " (∫‖p^(" << m.cost_order << ")‖² dt, "
        << OrderName(m.cost_order) << "); snap energy " << Number(m.snap_energy)
        << ", jerk energy " << Number(m.jerk_energy) << "; duration " << Number(m.duration_s)
        << " s, length " << Number(m.length_m) << " m, " << m.segments << " segments\n";
    out << "violations: corridor " << Number(m.corridor_violation_m, 3)
        << " m (exact), v/v_max " << Number(m.velocity_axis_ratio_exact) << " per axis (exact), "
        << Number(m.velocity_norm_ratio_exact) << " Euclidean (exact), "
        << Number(m.velocity_norm_ratio) << " Euclidean (sampled); a/a_max "
        << Number(m.acceleration_axis_ratio_exact) << " per axis (exact), "
        << Number(m.acceleration_norm_ratio_exact) << " Euclidean (exact), "
        << Number(m.acceleration_norm_ratio) << " Euclidean (sampled); limits "
        << LimitNormName(r.verification.exact.velocity.norm) << "; min clearance "
        << Number(m.min_clearance_m) << " m; continuity jump " << Number(m.continuity_max_jump, 3)
        << "; boundary error " << Number(m.boundary_error, 3) << "\n";
    out << "shape: " << m.steep_turns << " steep turns (path), " << m.smooth_turns
        << " smooth turns (trajectory), overshoot " << Number(m.overshoot_m) << " m\n";
    if (r.qp.tries > 0) {
      out << "qp: " << r.qp.tries + 1 << " solves (retries or time optimisation); final "
          << "durations × " << Number(r.qp.time_scale) << " of the allocated, "
          << r.qp.lengthened_segments << " segments lengthened\n";
    }
  }
  out << "status: " << StatusText(r) << "\n";
  return out.str();
}

}  // namespace trajlab
