// One registration serves both sizes: a dynamic-size solver reaches the 6 x 3
// path through DynamicSizeAdapter; solver options from the outside are
// checked against what each solver declares.
#include <gtest/gtest.h>

#include <string>

#include "solvers/riccati/solver_options.hpp"
#include "solvers/riccati/solver_registry.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

namespace rc = qsddre::riccati;

// A dynamic-size solver that delegates to the built-in closed form (so its
// answer is known) and can be told to return a K of the wrong size.
class DelegatingSolver final : public rc::DynamicRiccatiSolver {
 public:
  explicit DelegatingSolver(const rc::RiccatiSolverOptions& o)
      : inner_(rc::riccati_solver_registry().create<rc::DynamicRiccatiSolver>("lyapunov-negative", o)),
        wrong_size_(o.extra.count("wrong_size") != 0) {}
  std::string_view name() const override { return "test-delegating"; }

 protected:
  void do_solve(const Problem& p, double horizon_s, Result& r) override {
    r = inner_->solve(p, horizon_s);
    if (wrong_size_) r.K = Eigen::MatrixXd::Identity(2, 2);
  }

 private:
  std::unique_ptr<rc::DynamicRiccatiSolver> inner_;
  bool wrong_size_;
};

void register_once() {
  auto& registry = rc::riccati_solver_registry();
  if (registry.contains("test-delegating")) return;
  registry.add("test-delegating", "delegates to lyapunov-negative",
               [](const rc::RiccatiSolverOptions& o) { return std::make_unique<DelegatingSolver>(o); });
  registry.declare_options("test-delegating", {"max_error_estimate", "wrong_size"});
}

TEST(RiccatiSolverRegistry, ADynamicSolverServesTheSubsystemSizeThroughTheAdapter) {
  register_once();
  auto& registry = rc::riccati_solver_registry();
  auto adapted = registry.create<rc::SubsystemRiccatiSolver>("test-delegating");
  auto native = registry.create<rc::SubsystemRiccatiSolver>("lyapunov-negative");
  EXPECT_EQ(adapted->name(), "test-delegating");
  for (const auto& problem : {qsddre::testing::translation_problem(), qsddre::testing::orientation_hover()}) {
    for (double tau : {0.0, 0.1, 10.0}) {
      const auto a = adapted->solve(problem, tau);
      const auto n = native->solve(problem, tau);
      ASSERT_TRUE(a.ok()) << a.message;
      // The same algorithm at the two sizes, as in EverySolver.FixedSizePathAgreesWithDynamic: the
      // kernels differ (fixed: Gauss-Jordan inverses; dynamic: LU, blocked GEMM), rounding amplified
      // by cond <~ 1e3; the adapter's copies themselves are exact.
      EXPECT_LE((a.K - n.K).norm(), 1e-12 * std::max(1.0, n.K.norm())) << "tau " << tau;
    }
  }
  EXPECT_EQ(adapted->counters().calls, 6);
}

TEST(RiccatiSolverRegistry, AWrongSizedAnswerIsADimensionMismatch) {
  register_once();
  rc::RiccatiSolverOptions o;
  o.extra["wrong_size"] = "1";
  auto adapted = rc::riccati_solver_registry().create<rc::SubsystemRiccatiSolver>("test-delegating", o);
  const auto r = adapted->solve(qsddre::testing::orientation_hover(), 1.0);
  EXPECT_EQ(r.status, rc::RiccatiStatus::DimensionMismatch);
  EXPECT_NE(r.message.find("returned a 2x2 K for a 6x6 problem"), std::string::npos) << r.message;
}

TEST(RiccatiSolverRegistry, UnknownNamesSuggestTheNearest) {
  const auto& registry = rc::riccati_solver_registry();
  try {
    (void)registry.create<rc::SubsystemRiccatiSolver>("lyapunov-negativ");
    FAIL() << "expected UnknownNameError";
  } catch (const qsddre::UnknownNameError& e) {
    EXPECT_NE(std::string(e.what()).find("(did you mean \"lyapunov-negative\"?); valid choices: backward-cvode"),
              std::string::npos)
        << e.what();
  }
}

TEST(SolverOptions, DeclaredKeysAreSetAndOthersRefusedNamingTheValidOnes) {
  register_once();
  rc::RiccatiSolverOptions o;
  rc::apply_solver_options(o, {{"max_step_s", "2e-4"}, {"max_integration_steps", "1000"}}, {"backward-rk4"});
  EXPECT_EQ(o.backward.max_step_s, 2e-4);
  EXPECT_EQ(o.backward.max_integration_steps, 1000);
  rc::apply_solver_options(o, {{"care_method", "schur"}, {"warm_start", "off"}}, {"lyapunov-negative"});
  EXPECT_EQ(o.care_method, rc::CareMethod::Schur);
  EXPECT_EQ(o.warm_start, rc::WarmStart::Off);
  for (const char* solver : {"lyapunov-negative", "lyapunov-positive"}) {
    rc::apply_solver_options(o, {{"decoupling", "off"}}, {solver});
    EXPECT_EQ(o.decoupling, rc::Decoupling::Off) << solver;
    rc::apply_solver_options(o, {{"decoupling", "on"}}, {solver});
    EXPECT_EQ(o.decoupling, rc::Decoupling::On) << solver;
  }
  try {
    rc::apply_solver_options(o, {{"decoupling", "yes"}}, {"lyapunov-negative"});
    FAIL() << "decoupling=yes is no valid choice";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("valid choices: on, off"), std::string::npos) << e.what();
  }
  for (const char* solver : {"lyapunov-negative", "lyapunov-positive", "backward-rk4", "backward-cvode",
                             "state-transition", "state-transition-stepped"}) {
    rc::apply_solver_options(o, {{"verification", "always"}}, {solver});
    EXPECT_EQ(o.verification, rc::Verification::Always) << solver;
    rc::apply_solver_options(o, {{"verification", "off"}}, {solver});
    EXPECT_EQ(o.verification, rc::Verification::Off) << solver;
  }
  rc::apply_solver_options(o, {{"wrong_size", "yes"}}, {"test-delegating"});
  EXPECT_EQ(o.extra.at("wrong_size"), "yes");
  try {
    rc::apply_solver_options(o, {{"max_step_s", "1e-3"}}, {"backward-rk4", "lyapunov-negative"});
    FAIL() << "lyapunov-negative declares no max_step_s";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "solver option max_step_s=1e-3: riccati solver \"lyapunov-negative\" has no option \"max_step_s\"; "
                 "its options: care_method, decoupling, imaginary_axis_tolerance, max_error_estimate, verification, "
                 "warm_start");
  }
  for (const auto& [key, value] : std::vector<rc::SolverOptionSetting>{{"max_step_s", "-1"},
                                                                       {"max_step_s", "nan"},
                                                                       {"max_step_s", "1e-3x"},
                                                                       {"max_integration_steps", "1.5"},
                                                                       {"care_method", "qz"},
                                                                       {"verification", "sometimes"}})
    EXPECT_THROW(rc::set_solver_option(o, key, value), std::invalid_argument) << key << "=" << value;
  EXPECT_EQ(rc::parse_solver_option("max_step_s=1e-3"), (rc::SolverOptionSetting{"max_step_s", "1e-3"}));
  EXPECT_THROW((void)rc::parse_solver_option("max_step_s"), std::invalid_argument);
  EXPECT_THROW((void)rc::parse_solver_option("=1"), std::invalid_argument);
}

}  // namespace
