#include "solvers/qp/internal/nlopt_pass_through.h"

#include <functional>
#include <vector>

#include <nlopt.h>

#include "solvers/qp/internal/pass_through_options.h"

namespace trajlab {
namespace qp_internal {
namespace {

constexpr const char* kAlgorithmKey = "algorithm";

// The NLopt algorithms that accept the backend's problem form: bounds, vector-valued equality
// and inequality constraints together (NLopt's algorithm documentation).
const std::vector<nlopt::algorithm>& SupportedAlgorithms() {
  static const std::vector<nlopt::algorithm> algorithms = {nlopt::LD_SLSQP, nlopt::LN_COBYLA};
  return algorithms;
}

// One settable entry: value range and how it reaches nlopt::opt.
struct Setting {
  const char* name;
  bool integer;
  double min;
  bool min_exclusive;
  std::function<void(nlopt::opt&, double)> apply;
};

const std::vector<Setting>& Settings() {
  static const std::vector<Setting> settings = {
      {"ftol_rel", false, 0.0, false, [](nlopt::opt& o, double v) { o.set_ftol_rel(v); }},
      {"ftol_abs", false, 0.0, false, [](nlopt::opt& o, double v) { o.set_ftol_abs(v); }},
      {"xtol_rel", false, 0.0, false, [](nlopt::opt& o, double v) { o.set_xtol_rel(v); }},
      {"xtol_abs", false, 0.0, false, [](nlopt::opt& o, double v) { o.set_xtol_abs(v); }},
      {"maxtime", false, 0.0, false, [](nlopt::opt& o, double v) { o.set_maxtime(v); }},
      {"initial_step", false, 0.0, true,
       [](nlopt::opt& o, double v) { o.set_initial_step(v); }},
      {"maxeval", true, 1.0, false,
       [](nlopt::opt& o, double v) { o.set_maxeval(static_cast<int>(v)); }},
      {"population", true, 0.0, false,
       [](nlopt::opt& o, double v) { o.set_population(static_cast<unsigned>(v)); }},
  };
  return settings;
}

std::string AcceptedNames() {
  std::string names = kAlgorithmKey;
  for (const Setting& s : Settings()) names += std::string(", ") + s.name;
  return names;
}

bool Parse(const Setting& setting, const std::string& text, double* value) {
  if (!setting.integer) return ParseNumberText(text, value);
  int integer = 0;
  if (!ParseIntegerText(text, &integer)) return false;
  *value = integer;
  return true;
}

}  // namespace

bool NloptAlgorithmOf(const std::map<std::string, std::string>& options,
                      nlopt::algorithm* algorithm, std::string* why) {
  const auto it = options.find(kAlgorithmKey);
  if (it == options.end()) {
    *algorithm = nlopt::LD_SLSQP;
    return true;
  }
  const int code = nlopt_algorithm_from_string(it->second.c_str());
  if (code < 0) {
    if (why) *why = "unknown NLopt algorithm '" + it->second + "'";
    return false;
  }
  for (nlopt::algorithm supported : SupportedAlgorithms()) {
    if (static_cast<int>(supported) == code) {
      *algorithm = supported;
      return true;
    }
  }
  if (why) {
    *why = "NLopt algorithm '" + it->second +
           "' cannot take bounds, equality and inequality rows together; use LD_SLSQP or "
           "LN_COBYLA";
  }
  return false;
}

bool ApplyNloptOptions(const std::map<std::string, std::string>& options, nlopt::opt* opt,
                       std::string* why) {
  for (const auto& [name, text] : options) {
    if (name == kAlgorithmKey) continue;
    const Setting* setting = nullptr;
    for (const Setting& s : Settings()) {
      if (name == s.name) setting = &s;
    }
    if (setting == nullptr) {
      if (why) *why = "unknown NLopt option '" + name + "'; accepted: " + AcceptedNames();
      return false;
    }
    double value = 0.0;
    const bool in_range = Parse(*setting, text, &value) &&
                          (setting->min_exclusive ? value > setting->min : value >= setting->min);
    if (!in_range) {
      if (why) {
        *why = "NLopt option '" + name + "' expects " +
               (setting->integer ? "an integer" : "a number") +
               (setting->min_exclusive ? " > " : " >= ") +
               std::to_string(static_cast<int>(setting->min)) +
               ", got '" + text + "'";
      }
      return false;
    }
    if (opt != nullptr) setting->apply(*opt, value);
  }
  return true;
}

}  // namespace qp_internal
}  // namespace trajlab
