#include "bench/commands/timealloc_command.h"

#include <fstream>
#include <iomanip>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench/commands/arg_parsing.h"
#include "bench/commands/exit_codes.h"
#include "core/kinematic_limits.h"
#include "core/status.h"
#include "timealloc/time_allocator_registry.h"
#include "timealloc/velocity_profile_samples.h"

namespace trajlab {
namespace {

nlohmann::json ToJson(const TimeallocArgs& args, const Eigen::Matrix2Xd& waypoints,
                      const VelocityProfileSamples& samples) {
  const AllocationResult& allocation = samples.allocation;
  nlohmann::json points = nlohmann::json::array();
  for (Eigen::Index j = 0; j < waypoints.cols(); ++j) {
    points.push_back({waypoints(0, j), waypoints(1, j)});
  }
  nlohmann::json json;
  json["type"] = args.type;
  json["status"] = ToString(samples.status);
  json["message"] = samples.message;
  json["factor"] = args.factor;
  json["limits"] = {{"v_max", args.v_max}, {"a_max", args.a_max}, {"j_max", args.j_max}};
  json["waypoints"] = points;
  json["segment_lengths"] = allocation.segment_lengths;
  json["durations"] = allocation.durations;
  json["junction_times"] = samples.junction_times;
  json["total_duration"] = allocation.total_duration;
  json["time_s"] = allocation.time_s;
  json["profile"] = {{"kind", samples.continuous ? "continuous" : "piecewise_constant"},
                     {"time", samples.time},
                     {"speed", samples.speed}};
  return json;
}

}  // namespace

int RunTimeallocCommand(const TimeallocArgs& args, std::ostream& out, std::ostream& err) {
  const Registry<TimeAllocator>& registry = TimeAllocatorRegistry();
  if (!registry.Contains(args.type)) {
    err << "timealloc: unknown time allocation type '" << args.type
        << "'; available: " << registry.NameList() << "\n";
    return kExitBadInput;
  }
  Eigen::Matrix2Xd waypoints;
  std::string error;
  // One point is accepted here so the allocator's own message explains what is missing.
  if (!ParsePointList(args.waypoints, 1, &waypoints, &error)) {
    err << "timealloc: --waypoints: " << error << "\n";
    return kExitBadInput;
  }
  if (args.samples < 2) {
    err << "timealloc: --samples must be >= 2, got " << args.samples << "\n";
    return kExitBadInput;
  }
  std::unique_ptr<TimeAllocator> allocator = registry.Create(args.type);
  allocator->set_factor(args.factor);
  KinematicLimits limits;
  limits.v_max = args.v_max;
  limits.a_max = args.a_max;
  limits.j_max = args.j_max;

  const VelocityProfileSamples samples =
      SampleVelocityProfile(*allocator, waypoints, limits, args.samples);
  if (samples.status == Status::kInvalidInput) {
    err << "timealloc: " << samples.message << "\n";
    if (allocator->needs_trajectory_cost()) {
      err << "timealloc: '" << args.type
          << "' optimises a trajectory cost; run it from a pipeline config\n";
    }
    return kExitBadInput;
  }
  if (!Succeeded(samples.status)) {
    err << "timealloc: " << ToString(samples.status) << ": " << samples.message << "\n";
    return kExitFailed;
  }

  const AllocationResult& allocation = samples.allocation;
  double length = 0.0;
  for (double d : allocation.segment_lengths) length += d;
  out << std::setprecision(9);
  out << "timealloc: " << args.type << ", " << allocation.durations.size() << " segments, length "
      << length << " m, total " << allocation.total_duration << " s\n";
  out << "durations:";
  for (std::size_t j = 0; j < allocation.durations.size(); ++j) {
    out << (j == 0 ? " " : ", ") << allocation.durations[j];
  }
  out << "\n";

  if (!args.json_path.empty()) {
    std::ofstream file(args.json_path);
    if (!file) {
      err << "timealloc: cannot write '" << args.json_path << "'\n";
      return kExitBadInput;
    }
    file << ToJson(args, waypoints, samples).dump(2) << "\n";
    if (!file) {
      err << "timealloc: writing '" << args.json_path << "' failed\n";
      return kExitBadInput;
    }
    out << "wrote " << args.json_path << "\n";
  }
  return kExitSuccess;
}

}  // namespace trajlab
