// The sweep's --filter (bench/runner/run_filter.h): ECMAScript search in run ids.
#include <string>

#include <gtest/gtest.h>

#include "bench/runner/run_filter.h"

namespace trajlab {
namespace {

TEST(RunFilter, EmptyAcceptsEverythingAndPatternsSearchTheId) {
  RunFilter filter;
  std::string error;
  ASSERT_TRUE(filter.Compile("", &error));
  EXPECT_TRUE(filter.Accepts("paper/complex_home_s1/q0/r0"));
  EXPECT_TRUE(filter.Accepts(""));

  ASSERT_TRUE(filter.Compile("^qp_ipm/", &error)) << error;
  EXPECT_TRUE(filter.Accepts("qp_ipm/simple_home_s1/q3/r0"));
  EXPECT_FALSE(filter.Accepts("qp_ipm_implicated_retry/simple_home_s1/q3/r0"));
  EXPECT_FALSE(filter.Accepts("paper/qp_ipm/q0/r0"));  // anchored at the start

  ASSERT_TRUE(filter.Compile("/q(1|2)/", &error)) << error;  // a search, not a full match
  EXPECT_TRUE(filter.Accepts("paper/turtlebot3_world/q2/r0"));
  EXPECT_FALSE(filter.Accepts("paper/turtlebot3_world/q3/r0"));

  // A moved-from filter keeps working in its new place.
  RunFilter moved = std::move(filter);
  EXPECT_TRUE(moved.Accepts("paper/turtlebot3_world/q1/r0"));
}

TEST(RunFilter, InvalidPatternSaysWhy) {
  RunFilter filter;
  std::string error;
  EXPECT_FALSE(filter.Compile("paper/(q1", &error));
  EXPECT_NE(error.find("--filter 'paper/(q1' is not a valid regex"), std::string::npos) << error;
}

}  // namespace
}  // namespace trajlab
