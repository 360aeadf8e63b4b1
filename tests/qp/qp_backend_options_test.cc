// The third-party backends' own options passed through from a config (ipopt_options,
// nlopt_options, ceres_options): a valid entry changes the backend's behaviour observably, an
// unknown name or a bad value is rejected with a message naming it, by IsValid, by Solve() and
// by the config reader.
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/config/config_reader.h"
#include "core/config/config_value.h"
#include "solvers/qp/ceres_solver.h"
#include "solvers/qp/ipopt_solver.h"
#include "solvers/qp/nlopt_solver.h"
#include "tests/qp/qp_backends_test_util.h"

namespace trajlab {
namespace {

using testing_util::DenseQp;
using testing_util::TightSettings;

// min (x1 − 2)² + (x2 − 1)² s.t. x1 + x2 ≤ 2, 2x1 ≥ 3.2 (qp_backends_test's hand-derived
// problem, rows 0 and 1): optimum (1.6, 0.4).
QpProblem TwoActiveRows() {
  Eigen::MatrixXd A(2, 2);
  A << 1, 1, -2, 0;
  return DenseQp(2.0 * Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(-4.0, -2.0), A,
                 Eigen::Vector2d(-INFINITY, -INFINITY), Eigen::Vector2d(2.0, -3.2));
}

template <typename Options>
std::string WhyInvalid(const Options& options) {
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  return why;
}

// ------------------------------------------------------------------------------------ ipopt

TEST(IpoptPassThrough, MaxIterFromTheMapLimitsIpopt) {
  const QpProblem problem = TwoActiveRows();
  const QpSolution free_run = MakeIpoptSolver()->Solve(problem, TightSettings());
  ASSERT_EQ(free_run.status, Status::kSuccess) << free_run.message;
  ASSERT_GT(free_run.iterations, 1);

  IpoptOptions options;
  options.ipopt_options = {{"max_iter", "1"}};
  const QpSolution limited = MakeIpoptSolver(options)->Solve(problem, TightSettings());
  EXPECT_EQ(limited.status, Status::kIterationLimit) << limited.message;
  EXPECT_LE(limited.iterations, 1);
}

TEST(IpoptPassThrough, AdaptiveMuStrategyIsAccepted) {
  IpoptOptions options;
  options.ipopt_options = {{"mu_strategy", "adaptive"}, {"linear_solver", "mumps"}};
  std::string why;
  EXPECT_TRUE(options.IsValid(&why)) << why;
  const QpSolution s = MakeIpoptSolver(options)->Solve(TwoActiveRows(), TightSettings());
  ASSERT_EQ(s.status, Status::kSuccess) << s.message;
  EXPECT_NEAR(s.x[0], 1.6, 1e-6);
  EXPECT_NEAR(s.x[1], 0.4, 1e-6);
}

TEST(IpoptPassThrough, UnknownNamesAndBadValuesAreRejectedByName) {
  IpoptOptions unknown;
  unknown.ipopt_options = {{"no_such_option", "1"}};
  EXPECT_NE(WhyInvalid(unknown).find("unknown Ipopt option 'no_such_option'"), std::string::npos);

  IpoptOptions out_of_range;
  out_of_range.ipopt_options = {{"tol", "-1"}};  // Ipopt registers tol > 0
  EXPECT_NE(WhyInvalid(out_of_range).find("'tol'"), std::string::npos);

  IpoptOptions not_an_integer;
  not_an_integer.ipopt_options = {{"max_iter", "many"}};
  EXPECT_NE(WhyInvalid(not_an_integer).find("'max_iter' expects an integer"), std::string::npos);

  IpoptOptions bad_string;
  bad_string.ipopt_options = {{"mu_strategy", "probing"}};
  const std::string why = WhyInvalid(bad_string);
  EXPECT_NE(why.find("'mu_strategy'"), std::string::npos) << why;
  EXPECT_NE(why.find("adaptive"), std::string::npos) << why;  // lists what Ipopt allows

  IpoptOptions hsl;
  hsl.ipopt_options = {{"linear_solver", "ma27"}};  // registered by Ipopt, not built by Debian
  EXPECT_NE(WhyInvalid(hsl).find("'linear_solver' accepts only mumps"), std::string::npos);

  const QpSolution s = MakeIpoptSolver(unknown)->Solve(TwoActiveRows(), TightSettings());
  EXPECT_EQ(s.status, Status::kInvalidInput);
  EXPECT_NE(s.message.find("no_such_option"), std::string::npos) << s.message;
}

// ------------------------------------------------------------------------------------ nlopt

TEST(NloptPassThrough, AlgorithmAndMaxevalReachNlopt) {
  const QpProblem problem = TwoActiveRows();
  const QpSolution slsqp = MakeNloptSolver()->Solve(problem, TightSettings());
  ASSERT_EQ(slsqp.status, Status::kSuccess) << slsqp.message;

  NloptOptions cobyla;
  cobyla.nlopt_options = {{"algorithm", "LN_COBYLA"}, {"xtol_rel", "1e-10"}};
  const QpSolution derivative_free = MakeNloptSolver(cobyla)->Solve(problem, TightSettings());
  EXPECT_NE(derivative_free.status, Status::kInvalidInput) << derivative_free.message;
  // COBYLA builds linear models from function values: it needs more evaluations than SLSQP.
  EXPECT_GT(derivative_free.iterations, slsqp.iterations);

  NloptOptions capped;
  capped.nlopt_options = {{"maxeval", "2"}};
  const QpSolution limited = MakeNloptSolver(capped)->Solve(problem, TightSettings());
  EXPECT_EQ(limited.status, Status::kIterationLimit) << limited.message;
  EXPECT_LE(limited.iterations, 2);
}

TEST(NloptPassThrough, UnknownNamesAndBadValuesAreRejectedByName) {
  NloptOptions unknown_algorithm;
  unknown_algorithm.nlopt_options = {{"algorithm", "LD_NONESUCH"}};
  EXPECT_NE(WhyInvalid(unknown_algorithm).find("unknown NLopt algorithm 'LD_NONESUCH'"),
            std::string::npos);

  NloptOptions inequality_only;
  inequality_only.nlopt_options = {{"algorithm", "LD_MMA"}};  // no equality constraints
  EXPECT_NE(WhyInvalid(inequality_only).find("'LD_MMA'"), std::string::npos);

  NloptOptions unknown_name;
  unknown_name.nlopt_options = {{"stopval", "0"}};  // the backend's own unboundedness test
  EXPECT_NE(WhyInvalid(unknown_name).find("unknown NLopt option 'stopval'"), std::string::npos);

  NloptOptions bad_value;
  bad_value.nlopt_options = {{"maxeval", "0"}};
  EXPECT_NE(WhyInvalid(bad_value).find("'maxeval' expects an integer >= 1"), std::string::npos);

  const QpSolution s = MakeNloptSolver(bad_value)->Solve(TwoActiveRows(), TightSettings());
  EXPECT_EQ(s.status, Status::kInvalidInput);
  EXPECT_NE(s.message.find("maxeval"), std::string::npos) << s.message;
}

// ------------------------------------------------------------------------------------ ceres

TEST(CeresPassThrough, ProgressToStdoutReachesCeres) {
  const QpProblem problem = TwoActiveRows();
  testing::internal::CaptureStdout();
  const QpSolution quiet = MakeCeresSolver()->Solve(problem, TightSettings());
  const std::string quiet_output = testing::internal::GetCapturedStdout();
  ASSERT_EQ(quiet.status, Status::kSuccess) << quiet.message;
  EXPECT_TRUE(quiet_output.empty()) << quiet_output;

  CeresOptions options;
  options.ceres_options = {{"logging_type", "PER_MINIMIZER_ITERATION"},
                           {"minimizer_progress_to_stdout", "true"},
                           {"linear_solver_type", "DENSE_QR"}};
  testing::internal::CaptureStdout();
  const QpSolution loud = MakeCeresSolver(options)->Solve(problem, TightSettings());
  const std::string loud_output = testing::internal::GetCapturedStdout();
  ASSERT_EQ(loud.status, Status::kSuccess) << loud.message;
  EXPECT_NE(loud_output.find("iter"), std::string::npos) << loud_output;  // Ceres' table
  EXPECT_NEAR(loud.x[0], 1.6, 1e-5);
}

TEST(CeresPassThrough, UnknownNamesAndBadValuesAreRejectedByName) {
  CeresOptions unknown;
  unknown.ceres_options = {{"max_num_iterations", "5"}};  // set by max_inner_iterations
  EXPECT_NE(WhyInvalid(unknown).find("unknown Ceres option 'max_num_iterations'"),
            std::string::npos);

  CeresOptions bad_enum;
  bad_enum.ceres_options = {{"linear_solver_type", "FASTEST"}};
  EXPECT_NE(WhyInvalid(bad_enum).find("'linear_solver_type'"), std::string::npos);

  CeresOptions bad_number;
  bad_number.ceres_options = {{"function_tolerance", "-1"}};
  EXPECT_NE(WhyInvalid(bad_number).find("'function_tolerance' expects a number >= 0"),
            std::string::npos);

  const QpSolution s = MakeCeresSolver(bad_enum)->Solve(TwoActiveRows(), TightSettings());
  EXPECT_EQ(s.status, Status::kInvalidInput);
  EXPECT_NE(s.message.find("linear_solver_type"), std::string::npos) << s.message;
}

// ----------------------------------------------------------------------------- config reader

ConfigValue Section(const std::string& yaml) { return ParseConfigText(yaml, "backend.yaml"); }

TEST(BackendOptionReaders, MapsComeFromTheConfig) {
  const ConfigValue ipopt = Section("ipopt_options: {mu_strategy: adaptive, max_iter: 40}\n");
  ConfigReader ipopt_reader(&ipopt, "qp");
  const IpoptOptions i = ReadIpoptOptions(ipopt_reader);
  ipopt_reader.Finish();
  EXPECT_EQ(i.ipopt_options.at("mu_strategy"), "adaptive");
  EXPECT_EQ(i.ipopt_options.at("max_iter"), "40");

  const ConfigValue nlopt = Section("nlopt_options: {algorithm: LN_COBYLA}\n");
  ConfigReader nlopt_reader(&nlopt, "qp");
  EXPECT_EQ(ReadNloptOptions(nlopt_reader).nlopt_options.at("algorithm"), "LN_COBYLA");

  const ConfigValue ceres = Section("initial_penalty: 5\nceres_options: {num_threads: 2}\n");
  ConfigReader ceres_reader(&ceres, "qp");
  const CeresOptions c = ReadCeresOptions(ceres_reader);
  EXPECT_EQ(c.initial_penalty, 5.0);
  EXPECT_EQ(c.ceres_options.at("num_threads"), "2");
}

TEST(BackendOptionReaders, BadEntriesAreConfigErrorsNamingThem) {
  auto error_of = [](const std::string& yaml, auto read) {
    const ConfigValue section = ParseConfigText(yaml, "backend.yaml");
    ConfigReader reader(&section, "qp");
    try {
      read(reader);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string ipopt = error_of("ipopt_options: {mu_strategy: probing}\n",
                                     [](ConfigReader& r) { ReadIpoptOptions(r); });
  EXPECT_NE(ipopt.find("mu_strategy"), std::string::npos) << ipopt;
  EXPECT_NE(ipopt.find("backend.yaml"), std::string::npos) << ipopt;
  const std::string nlopt = error_of("nlopt_options: {algorithm: GN_DIRECT}\n",
                                     [](ConfigReader& r) { ReadNloptOptions(r); });
  EXPECT_NE(nlopt.find("GN_DIRECT"), std::string::npos) << nlopt;
  const std::string ceres = error_of("ceres_options: {num_threads: 0}\n",
                                     [](ConfigReader& r) { ReadCeresOptions(r); });
  EXPECT_NE(ceres.find("num_threads"), std::string::npos) << ceres;
}

}  // namespace
}  // namespace trajlab
