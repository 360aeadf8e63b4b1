// The readers beside each backend's Options struct, reached through the registry's factories:
// keys set in a config reach the backend, defaults stay the struct's, and out-of-range values,
// cross-key rules and unknown keys are rejected naming the key.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "core/config/config_reader.h"
#include "core/config/config_value.h"
#include "solvers/qp/admm_solver.h"
#include "solvers/qp/ipm_solver.h"
#include "solvers/qp/kkt_solver.h"
#include "solvers/qp/qp_registry.h"
#include "solvers/qp/qp_settings.h"

namespace trajlab {
namespace {

// Reads `yaml` as the `qp` section the way the pipeline does: shared settings, then the
// backend named by `type` through its registry factory, then Finish().
struct ReadSection {
  QpSettings settings;
  std::unique_ptr<QpSolver> solver;
};

ReadSection Read(const std::string& yaml, const std::string& type) {
  const ConfigValue root = ParseConfigText(yaml, "test.yaml");
  ConfigReader reader(&root, "qp");
  ReadSection out;
  out.settings = ReadQpSettings(reader);
  out.solver = QpSolverRegistry().Create(type, reader);
  reader.Finish();
  return out;
}

std::string ErrorOf(const std::string& yaml, const std::string& type) {
  try {
    Read(yaml, type);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(QpOptionsReaders, SettingsKeysReachQpSettings) {
  const ReadSection read = Read("eps_abs: 1e-9\neps_rel: 0\nmax_iter: 77\ntime_limit: 2.5\n"
                                "verbose: true\n", "admm");
  EXPECT_EQ(read.settings.eps_abs, 1e-9);
  EXPECT_EQ(read.settings.eps_rel, 0.0);
  EXPECT_EQ(read.settings.max_iter, 77);
  EXPECT_EQ(read.settings.time_limit, 2.5);
  EXPECT_TRUE(read.settings.verbose);
  EXPECT_FALSE(read.settings.warm_start);
}

TEST(QpOptionsReaders, AdmmKeysReachTheBackend) {
  const ReadSection read =
      Read("rho: 0.5\nalpha: 1.2\npolish: true\neps_prim_inf: 1e-7\ninfinity: 1e15\n", "admm");
  const auto* admm = dynamic_cast<const AdmmSolver*>(read.solver.get());
  ASSERT_NE(admm, nullptr);
  EXPECT_EQ(admm->options().rho, 0.5);
  EXPECT_EQ(admm->options().alpha, 1.2);
  EXPECT_TRUE(admm->options().polish);
  EXPECT_EQ(admm->options().eps_prim_inf, 1e-7);
  EXPECT_EQ(admm->options().infinity, 1e15);
  EXPECT_EQ(admm->options().sigma, AdmmOptions{}.sigma);  // unset: the struct's default
}

TEST(QpOptionsReaders, IpmAndKktKeysReachTheirBackends) {
  const ReadSection ipm = Read("step_fraction: 0.9\nstall_iterations: 7\n", "ipm");
  const auto* ipm_solver = dynamic_cast<const IpmSolver*>(ipm.solver.get());
  ASSERT_NE(ipm_solver, nullptr);
  EXPECT_EQ(ipm_solver->options().step_fraction, 0.9);
  EXPECT_EQ(ipm_solver->options().stall_iterations, 7);

  const ReadSection kkt = Read("equilibration_iterations: 3\n", "kkt");
  const auto* kkt_solver = dynamic_cast<const KktSolver*>(kkt.solver.get());
  ASSERT_NE(kkt_solver, nullptr);
  EXPECT_EQ(kkt_solver->options().equilibration_iterations, 3);
}

TEST(QpOptionsReaders, OutOfRangeValueNamesTheKey) {
  EXPECT_NE(ErrorOf("alpha: 2.5\n", "admm").find("alpha"), std::string::npos);
  EXPECT_NE(ErrorOf("step_fraction: 1\n", "ipm").find("step_fraction"), std::string::npos);
  EXPECT_NE(ErrorOf("max_iter: 0\n", "admm").find("max_iter"), std::string::npos);
}

TEST(QpOptionsReaders, CrossKeyRuleIsCheckedByIsValid) {
  // Each value is in its own range; together they break rho_min <= rho <= rho_max.
  const std::string error = ErrorOf("rho_min: 1\nrho_max: 2\nrho: 0.5\n", "admm");
  EXPECT_NE(error.find("rho must lie in [rho_min, rho_max]"), std::string::npos) << error;
  EXPECT_NE(error.find("test.yaml"), std::string::npos) << error;
}

TEST(QpOptionsReaders, AnotherBackendsKeyIsUnknown) {
  // `rho` is an admm key: with type ipm, Finish() rejects it.
  const std::string error = ErrorOf("rho: 0.5\n", "ipm");
  EXPECT_NE(error.find("unknown key 'rho'"), std::string::npos) << error;
}

TEST(QpOptionsReaders, SchemaRowsCarryTheBackendSection) {
  ConfigSchema schema;
  ConfigReader reader(nullptr, "qp", &schema);
  ReadQpSettings(reader);
  QpSolverRegistry().Create("admm", reader);
  bool settings_row = false, admm_row = false;
  for (const ConfigKeyDoc& doc : schema.keys()) {
    if (doc.key == "eps_abs") settings_row = doc.section == "qp";
    if (doc.key == "rho") admm_row = doc.section == "qp[admm]";
  }
  EXPECT_TRUE(settings_row);
  EXPECT_TRUE(admm_row);
}

}  // namespace
}  // namespace trajlab
