// A point in time by which a piece of work must end (issue 19: the per-plan time limit),
// on the steady clock. A default-constructed Deadline never expires. Copies share the same
// end point, so a caller hands one Deadline to every stage of a plan and each stage asks how
// much of the budget is left (Remaining) or whether it is gone (Expired).
//
// The clock can be injected (a plain function returning a steady_clock time point) so that
// tests can expire a deadline deterministically instead of sleeping.
#pragma once

#include <chrono>

namespace trajlab {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  using NowFunction = Clock::time_point (*)();

  // No limit: Expired() is always false, Remaining() is +∞.
  Deadline() = default;

  // `seconds` from now (as read from `now`). A limit that is +∞, NaN or longer than
  // kMaxLimitSeconds means no limit; a limit ≤ 0 has already expired. Positive limits are
  // rounded UP to the clock's tick, so a tiny limit (1e-9 s) still lies in the future when it
  // is made and has passed by any later reading.
  static Deadline After(double seconds, NowFunction now = &Clock::now);

  // Longest finite limit honoured (about 31 years); longer ones are no limit.
  static constexpr double kMaxLimitSeconds = 1e9;

  bool has_limit() const { return has_limit_; }
  // The limit it was made with, s (+∞ without one).
  double limit_s() const;
  // Seconds left, ≥ 0 (0 once expired, +∞ without a limit).
  double Remaining() const;
  // Seconds since it was made (0 without a limit).
  double Elapsed() const;
  bool Expired() const;

 private:
  bool has_limit_ = false;
  double limit_s_ = 0.0;
  NowFunction now_ = &Clock::now;
  Clock::time_point start_{};
  Clock::time_point end_{};
};

}  // namespace trajlab
