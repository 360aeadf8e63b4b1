// The segment-by-segment types against their closed forms, the safety factor, input
// validation shared by every registered type, the registry and the Fig. 3 speed samples.
#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "timealloc/equal_allocator.h"
#include "timealloc/nfabian_allocator.h"
#include "timealloc/ramp_per_segment_allocator.h"
#include "timealloc/time_allocator_registry.h"
#include "timealloc/uniform_allocator.h"
#include "timealloc/velocity_profile_samples.h"

namespace trajlab {
namespace {

KinematicLimits Limits(double v, double a, double j = 0.0) {
  KinematicLimits limits;
  limits.v_max = v;
  limits.a_max = a;
  limits.j_max = j;
  return limits;
}

// Segments of exactly 0.5, 8, 2 and 1 m (3-4-5 triangles keep the lengths exact).
Eigen::Matrix2Xd ExactPolyline() {
  Eigen::Matrix2Xd points(2, 5);
  points << 0.0, 0.3, 0.3 + 4.8, 0.3 + 4.8 + 1.2, 0.3 + 4.8 + 1.2,  //
      0.0, 0.4, 0.4 + 6.4, 0.4 + 6.4 + 1.6, 0.4 + 6.4 + 1.6 + 1.0;
  return points;
}
const std::vector<double> kExactLengths{0.5, 8.0, 2.0, 1.0};

void ExpectDurations(const AllocationResult& result, const std::vector<double>& expected) {
  ASSERT_EQ(result.status, Status::kSuccess) << result.message;
  ASSERT_EQ(result.durations.size(), expected.size());
  for (std::size_t j = 0; j < expected.size(); ++j) {
    EXPECT_NEAR(result.durations[j], expected[j], 1e-12 * expected[j]) << "segment " << j;
  }
  EXPECT_NEAR(result.total_duration, std::accumulate(expected.begin(), expected.end(), 0.0),
              1e-12 * result.total_duration);
}

TEST(UniformAllocatorTest, DurationsInProportionToLength) {
  const AllocationResult result = UniformAllocator().Allocate(ExactPolyline(), Limits(0.25, 1.0));
  ExpectDurations(result, {2.0, 32.0, 8.0, 4.0});  // d / 0.25
  for (std::size_t j = 1; j < kExactLengths.size(); ++j) {
    EXPECT_NEAR(result.durations[j] / result.durations[0], kExactLengths[j] / kExactLengths[0],
                1e-14);
  }
}

TEST(EqualAllocatorTest, SameDurationWithTheConstantSpeedTotal) {
  const AllocationResult result = EqualAllocator().Allocate(ExactPolyline(), Limits(0.25, 1.0));
  ExpectDurations(result, {11.5, 11.5, 11.5, 11.5});  // 11.5 m / 0.25 m/s / 4
  const AllocationResult uniform = UniformAllocator().Allocate(ExactPolyline(), Limits(0.25, 1.0));
  EXPECT_NEAR(result.total_duration, uniform.total_duration, 1e-12);
}

TEST(RampPerSegmentAllocatorTest, ClosedForm) {
  // v = 1, a = 0.5: v²/a = 2 m. 0.5 m: 2√(0.5/0.5) = 2; 8 m: 2·1/0.5 + (8 − 2)/1 = 10;
  // 2 m (the switch): both branches give 4; 1 m: 2√2.
  ExpectDurations(RampPerSegmentAllocator().Allocate(ExactPolyline(), Limits(1.0, 0.5)),
                  {2.0, 10.0, 4.0, 2.0 * std::sqrt(2.0)});
}

TEST(NfabianAllocatorTest, ClosedForm) {
  // v = 1, a = 0.5: T = 2d(1 + 13 e^(−2d)); values computed by hand / independently.
  ExpectDurations(NfabianAllocator().Allocate(ExactPolyline(), Limits(1.0, 0.5)),
                  {5.782432735228751, 16.0 * (1.0 + 13.0 * std::exp(-16.0)),
                   4.0 * (1.0 + 13.0 * std::exp(-4.0)), 5.5187173641519305});
}

TEST(TimeAllocatorFactorTest, FactorScalesTheLimitsOfEverySimpleType) {
  TimeAllocatorOptions options;
  options.factor = 0.5;
  // Constant speed: halving v doubles every duration.
  const AllocationResult slow =
      UniformAllocator(options).Allocate(ExactPolyline(), Limits(0.25, 1.0));
  ExpectDurations(slow, {4.0, 64.0, 16.0, 8.0});
  // ramp_per_segment with factor 0.5 on (2, 1) is ramp_per_segment on (1, 0.5).
  ExpectDurations(RampPerSegmentAllocator(options).Allocate(ExactPolyline(), Limits(2.0, 1.0)),
                  {2.0, 10.0, 4.0, 2.0 * std::sqrt(2.0)});
  const AllocationResult nfabian =
      NfabianAllocator(options).Allocate(ExactPolyline(), Limits(2.0, 1.0));
  EXPECT_NEAR(nfabian.durations[0], 5.782432735228751, 1e-12);
}

// ---------------------------------------------------------------- validation

// Every registered type rejects bad input the same way (refine gets a cost so that the
// check under test is the input's, not the missing cost's).
class ValidationTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<TimeAllocator> Make() const {
    std::unique_ptr<TimeAllocator> allocator = TimeAllocatorRegistry().Create(GetParam());
    allocator->set_trajectory_cost([](const std::vector<double>& t) {
      double sum = 0.0;
      for (double d : t) sum += 1.0 / d;
      return std::optional<double>(sum);
    });
    return allocator;
  }
  void ExpectInvalid(const AllocationResult& result, const std::string& fragment) const {
    EXPECT_EQ(result.status, Status::kInvalidInput);
    EXPECT_NE(result.message.find(fragment), std::string::npos)
        << "message: '" << result.message << "' lacks '" << fragment << "'";
    EXPECT_NE(result.message.find(GetParam()), std::string::npos) << result.message;
    EXPECT_TRUE(result.durations.empty());
  }
};

TEST_P(ValidationTest, AcceptsAValidPath) {
  const AllocationResult result = Make()->Allocate(ExactPolyline(), Limits(0.25, 0.25, 1.0));
  ASSERT_EQ(result.status, Status::kSuccess) << result.message;
  ASSERT_EQ(result.durations.size(), 4u);
  for (double d : result.durations) EXPECT_GT(d, 0.0);
  EXPECT_EQ(result.allocator, GetParam());
}

TEST_P(ValidationTest, RejectsDegenerateInput) {
  const auto allocator = Make();
  const KinematicLimits good = Limits(0.25, 0.25);
  Eigen::Matrix2Xd one(2, 1);
  one << 1.0, 2.0;
  ExpectInvalid(allocator->Allocate(one, good), "need at least two waypoints, got 1");
  ExpectInvalid(allocator->Allocate(Eigen::MatrixXd(0, 3), good), "no coordinates");

  Eigen::Matrix2Xd repeated = ExactPolyline();
  repeated.col(2) = repeated.col(1);
  ExpectInvalid(allocator->Allocate(repeated, good), "waypoints 1 and 2 coincide");

  Eigen::Matrix2Xd with_nan = ExactPolyline();
  with_nan(1, 3) = std::nan("");
  ExpectInvalid(allocator->Allocate(with_nan, good), "waypoint 3 has a non-finite coordinate");
  Eigen::Matrix2Xd with_inf = ExactPolyline();
  with_inf(0, 0) = INFINITY;
  ExpectInvalid(allocator->Allocate(with_inf, good), "waypoint 0 has a non-finite coordinate");

  ExpectInvalid(allocator->Allocate(ExactPolyline(), Limits(0.0, 0.25)), "v_max must be positive");
  ExpectInvalid(allocator->Allocate(ExactPolyline(), Limits(-1.0, 0.25)), "v_max must be positive");
  ExpectInvalid(allocator->Allocate(ExactPolyline(), Limits(0.25, 0.0)), "a_max must be positive");
  ExpectInvalid(allocator->Allocate(ExactPolyline(), Limits(0.25, NAN)), "a_max must be positive");
  ExpectInvalid(allocator->Allocate(ExactPolyline(), Limits(0.25, 0.25, -1.0)), "j_max must be");

  allocator->set_factor(0.0);
  ExpectInvalid(allocator->Allocate(ExactPolyline(), good),
                "factor must be positive and finite, got 0");
  allocator->set_factor(-0.5);
  ExpectInvalid(allocator->Allocate(ExactPolyline(), good), "factor must be positive");
}

TEST_P(ValidationTest, WorksInThreeDimensions) {
  Eigen::Matrix3Xd points(3, 3);
  points << 0, 1, 1, 0, 0, 2, 0, 0, 2;  // segments of 1 and √8
  const AllocationResult result = Make()->Allocate(points, Limits(0.5, 0.5));
  ASSERT_EQ(result.status, Status::kSuccess) << result.message;
  EXPECT_NEAR(result.segment_lengths[1], std::sqrt(8.0), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(AllTypes, ValidationTest,
                         ::testing::ValuesIn(TimeAllocatorRegistry().Names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(TimeAllocatorRegistryTest, ListsEveryTypeAndRejectsUnknownNames) {
  // The paper's allocators and the ablations' are built in (others may be added).
  for (const std::string& name : {"uniform", "equal", "trapezoidal", "cosine",
                                  "ramp_per_segment", "nfabian", "refine"}) {
    EXPECT_TRUE(TimeAllocatorRegistry().Contains(name)) << name;
  }
  for (const std::string& name : TimeAllocatorRegistry().Names()) {
    EXPECT_EQ(TimeAllocatorRegistry().Create(name)->name(), name);
    EXPECT_EQ(TimeAllocatorRegistry().Create(name)->factor(), 1.0);
  }
  try {
    TimeAllocatorRegistry().Create("linear");
    FAIL() << "no exception for an unknown type";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("available: uniform, equal, trapezoidal"),
              std::string::npos);
  }
}

TEST(TimeAllocatorTest, RefineWithoutACostIsInvalidInput) {
  const auto refine = TimeAllocatorRegistry().Create("refine");
  EXPECT_TRUE(refine->needs_trajectory_cost());
  const AllocationResult result = refine->Allocate(ExactPolyline(), Limits(0.25, 0.25));
  EXPECT_EQ(result.status, Status::kInvalidInput);
  EXPECT_NE(result.message.find("needs a trajectory cost"), std::string::npos) << result.message;
}

TEST(KinematicLimitsTest, ScaledKeepsAnUnsetJerkLimitUnset) {
  const KinematicLimits scaled = Limits(0.25, 0.5).Scaled(0.6);
  EXPECT_DOUBLE_EQ(scaled.v_max, 0.15);
  EXPECT_DOUBLE_EQ(scaled.a_max, 0.3);
  EXPECT_FALSE(scaled.has_jerk_limit());
  EXPECT_DOUBLE_EQ(Limits(1, 1, 2).Scaled(0.5).j_max, 1.0);
}

// ---------------------------------------------------------------- Fig. 3 samples

TEST(VelocityProfileSamplesTest, UniformIsPiecewiseConstantAtVmax) {
  const UniformAllocator uniform;
  const VelocityProfileSamples samples =
      SampleVelocityProfile(uniform, ExactPolyline(), Limits(0.25, 0.25));
  ASSERT_EQ(samples.status, Status::kSuccess) << samples.message;
  EXPECT_FALSE(samples.continuous);
  ASSERT_EQ(samples.time.size(), samples.speed.size());
  ASSERT_EQ(samples.time.size(), 2 * 4 + 2u);
  EXPECT_EQ(samples.speed.front(), 0.0);
  EXPECT_EQ(samples.speed.back(), 0.0);
  for (std::size_t i = 1; i + 1 < samples.speed.size(); ++i)
    EXPECT_NEAR(samples.speed[i], 0.25, 1e-15);
  EXPECT_NEAR(samples.time.back(), 46.0, 1e-12);  // 11.5 m at 0.25 m/s
  EXPECT_EQ(samples.junction_times.size(), 5u);
}

TEST(VelocityProfileSamplesTest, TrapezoidalSamplesTheProfile) {
  const auto trapezoidal = TimeAllocatorRegistry().Create("trapezoidal");
  const VelocityProfileSamples samples =
      SampleVelocityProfile(*trapezoidal, ExactPolyline(), Limits(0.25, 0.25), 101);
  ASSERT_EQ(samples.status, Status::kSuccess) << samples.message;
  EXPECT_TRUE(samples.continuous);
  ASSERT_EQ(samples.time.size(), samples.speed.size());
  EXPECT_GE(samples.time.size(), 101u);
  EXPECT_EQ(samples.time.front(), 0.0);
  EXPECT_NEAR(samples.time.back(), 11.5 / 0.25 + 1.0, 1e-12);  // L/v + v/a
  EXPECT_NEAR(samples.speed.front(), 0.0, 1e-15);
  EXPECT_NEAR(samples.speed.back(), 0.0, 1e-12);
  double peak = 0.0;
  for (std::size_t i = 0; i < samples.time.size(); ++i) {
    peak = std::max(peak, samples.speed[i]);
    if (i > 0) {
      EXPECT_GE(samples.time[i], samples.time[i - 1]);
    }
    // Every sample lies on the trapezoid min(a t, v, a (T − t)).
    const double t = samples.time[i];
    EXPECT_NEAR(samples.speed[i], std::min({0.25 * t, 0.25, 0.25 * (samples.time.back() - t)}),
                1e-12);
  }
  EXPECT_NEAR(peak, 0.25, 1e-15);  // the corner at t = v/a is sampled exactly
}

TEST(VelocityProfileSamplesTest, ReportsInvalidInput) {
  const UniformAllocator uniform;
  const VelocityProfileSamples samples =
      SampleVelocityProfile(uniform, ExactPolyline(), Limits(-1, 1));
  EXPECT_EQ(samples.status, Status::kInvalidInput);
  EXPECT_TRUE(samples.time.empty());
}

}  // namespace
}  // namespace trajlab
