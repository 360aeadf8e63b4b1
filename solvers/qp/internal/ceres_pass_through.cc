#include "solvers/qp/internal/ceres_pass_through.h"

#include <functional>
#include <vector>

#include <ceres/types.h>

#include "solvers/qp/internal/pass_through_options.h"

namespace trajlab {
namespace qp_internal {
namespace {

// One exposed field: parses `text` into `options` and returns "" or what is wrong with it.
struct Field {
  const char* name;
  std::function<std::string(const std::string& text, ceres::Solver::Options* options)> set;
};

Field Number(const char* name, double ceres::Solver::Options::*member, bool positive) {
  return {name, [=](const std::string& text, ceres::Solver::Options* o) -> std::string {
            double v = 0.0;
            if (!ParseNumberText(text, &v) || (positive ? !(v > 0.0) : !(v >= 0.0))) {
              return std::string("expects a number ") + (positive ? "> 0" : ">= 0");
            }
            o->*member = v;
            return "";
          }};
}

Field Integer(const char* name, int ceres::Solver::Options::*member, int min) {
  return {name, [=](const std::string& text, ceres::Solver::Options* o) -> std::string {
            int v = 0;
            if (!ParseIntegerText(text, &v) || v < min) {
              return "expects an integer >= " + std::to_string(min);
            }
            o->*member = v;
            return "";
          }};
}

Field Flag(const char* name, bool ceres::Solver::Options::*member) {
  return {name, [=](const std::string& text, ceres::Solver::Options* o) -> std::string {
            if (text != "true" && text != "false") return "expects true or false";
            o->*member = text == "true";
            return "";
          }};
}

// An enum field read with Ceres' own StringTo… function.
template <typename Enum>
Field Choice(const char* name, Enum ceres::Solver::Options::*member,
             bool (*parse)(std::string, Enum*)) {
  return {name, [=](const std::string& text, ceres::Solver::Options* o) -> std::string {
            Enum v;
            if (!parse(text, &v)) return "is not one of Ceres' names for it";
            o->*member = v;
            return "";
          }};
}

const std::vector<Field>& Fields() {
  using O = ceres::Solver::Options;
  static const std::vector<Field> fields = {
      Choice("linear_solver_type", &O::linear_solver_type, &ceres::StringToLinearSolverType),
      Choice("trust_region_strategy_type", &O::trust_region_strategy_type,
             &ceres::StringToTrustRegionStrategyType),
      Choice("dogleg_type", &O::dogleg_type, &ceres::StringToDoglegType),
      Choice("logging_type", &O::logging_type, &ceres::StringtoLoggingType),
      Number("function_tolerance", &O::function_tolerance, false),
      Number("gradient_tolerance", &O::gradient_tolerance, false),
      Number("parameter_tolerance", &O::parameter_tolerance, false),
      Number("initial_trust_region_radius", &O::initial_trust_region_radius, true),
      Number("max_trust_region_radius", &O::max_trust_region_radius, true),
      Integer("num_threads", &O::num_threads, 1),
      Integer("max_consecutive_nonmonotonic_steps", &O::max_consecutive_nonmonotonic_steps, 0),
      Flag("use_nonmonotonic_steps", &O::use_nonmonotonic_steps),
      Flag("minimizer_progress_to_stdout", &O::minimizer_progress_to_stdout),
  };
  return fields;
}

}  // namespace

bool ApplyCeresOptions(const std::map<std::string, std::string>& entries,
                       ceres::Solver::Options* options, std::string* why) {
  for (const auto& [name, text] : entries) {
    const Field* field = nullptr;
    for (const Field& f : Fields()) {
      if (name == f.name) field = &f;
    }
    if (field == nullptr) {
      std::string accepted;
      for (const Field& f : Fields()) {
        accepted += (accepted.empty() ? "" : ", ") + std::string(f.name);
      }
      if (why) *why = "unknown Ceres option '" + name + "'; accepted: " + accepted;
      return false;
    }
    const std::string problem = field->set(text, options);
    if (!problem.empty()) {
      if (why) *why = "Ceres option '" + name + "' " + problem + ", got '" + text + "'";
      return false;
    }
  }
  std::string error;
  if (!options->IsValid(&error)) {
    if (why) *why = "Ceres rejects ceres_options: " + error;
    return false;
  }
  return true;
}

}  // namespace qp_internal
}  // namespace trajlab
