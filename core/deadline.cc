#include "core/deadline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajlab {

Deadline Deadline::After(double seconds, NowFunction now) {
  Deadline d;
  if (std::isnan(seconds) || seconds > kMaxLimitSeconds) return d;  // no limit
  d.has_limit_ = true;
  d.now_ = now != nullptr ? now : &Clock::now;
  d.start_ = d.now_();
  d.limit_s_ = seconds;
  if (seconds <= 0.0) {
    d.end_ = d.start_;
  } else {
    const auto ticks =
        std::chrono::ceil<Clock::duration>(std::chrono::duration<double>(seconds));
    d.end_ = d.start_ + std::max(ticks, Clock::duration(1));
  }
  return d;
}

double Deadline::limit_s() const {
  return has_limit_ ? limit_s_ : std::numeric_limits<double>::infinity();
}

double Deadline::Remaining() const {
  if (!has_limit_) return std::numeric_limits<double>::infinity();
  const Clock::time_point now = now_();
  if (now >= end_) return 0.0;
  return std::chrono::duration<double>(end_ - now).count();
}

double Deadline::Elapsed() const {
  if (!has_limit_) return 0.0;
  return std::chrono::duration<double>(now_() - start_).count();
}

bool Deadline::Expired() const { return has_limit_ && now_() >= end_; }

}  // namespace trajlab
