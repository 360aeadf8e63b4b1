#include "bench/runner/run_filter.h"

#include <regex>

namespace trajlab {

struct RunFilter::Pattern {
  std::regex regex;
};

RunFilter::RunFilter() = default;
RunFilter::~RunFilter() = default;
RunFilter::RunFilter(RunFilter&&) noexcept = default;
RunFilter& RunFilter::operator=(RunFilter&&) noexcept = default;

bool RunFilter::Compile(const std::string& pattern, std::string* error) {
  pattern_.reset();
  if (pattern.empty()) return true;
  try {
    auto compiled = std::make_unique<Pattern>();
    compiled->regex = std::regex(pattern, std::regex::ECMAScript);
    pattern_ = std::move(compiled);
    return true;
  } catch (const std::regex_error& e) {
    if (error) *error = "--filter '" + pattern + "' is not a valid regex: " + e.what();
    return false;
  }
}

bool RunFilter::Accepts(const std::string& run_id) const {
  return pattern_ == nullptr || std::regex_search(run_id, pattern_->regex);
}

}  // namespace trajlab
