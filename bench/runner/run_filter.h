// The sweep's --filter: an ECMAScript regular expression searched in each run id
// ("variant/map/query/repeat"). Kept in its own translation unit because GCC 12 warns
// (-Wmaybe-uninitialized, a false positive inside libstdc++'s <regex>) when it compiles
// std::regex with the sanitizer flags; bench/CMakeLists.txt silences that one warning for this
// file only.
#pragma once

#include <memory>
#include <string>

namespace trajlab {

class RunFilter {
 public:
  RunFilter();
  ~RunFilter();
  RunFilter(RunFilter&&) noexcept;
  RunFilter& operator=(RunFilter&&) noexcept;

  // An empty pattern accepts every run. False with a message when the pattern is invalid.
  bool Compile(const std::string& pattern, std::string* error);
  bool Accepts(const std::string& run_id) const;

 private:
  struct Pattern;
  std::unique_ptr<Pattern> pattern_;  // null: accept everything
};

}  // namespace trajlab
