// Backward integration and Davison–Maki against the scalar DRE's closed form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "solvers/riccati/finite_horizon/backward_integration_solver.hpp"
#include "solvers/riccati/finite_horizon/riccati_ode.hpp"
#include "solvers/riccati/finite_horizon/state_transition_solver.hpp"
#include "tests/solvers/riccati_finite_horizon/scalar_dre.hpp"

namespace qsddre::riccati {
namespace {

using testing::kScalarCases;
using testing::kScalarHorizons;
constexpr int Dyn = Eigen::Dynamic;

TEST(ScalarAnalytic, ClosedFormSatisfiesTheDre) {
  // The reference itself: k(0) = f (rounding of (k+ - k- e)/(1 - e) with
  // |k+-| <~ 2 f: 1e-13 relative), and dk/dtau = q + 2ak - s k^2 by a
  // fourth-order central difference, h = 1e-4: truncation h^4 |k^(5)| / 30
  // and rounding eps |k| / h, together <~ 1e-8 |rhs| at the fastest rate
  // here (s k ~ 40 /s).
  for (const auto& c : kScalarCases) {
    EXPECT_NEAR(c.exact(0.0), c.f, 1e-13 * std::max(1.0, c.f));
    for (double tau : {0.05, 0.5, 3.0}) {
      const double h = 1e-4, k = c.exact(tau);
      const double dk =
          (8 * (c.exact(tau + h) - c.exact(tau - h)) - (c.exact(tau + 2 * h) - c.exact(tau - 2 * h))) / (12 * h);
      const double rhs = c.q + 2 * c.a * k - c.b * c.b / c.r * k * k;
      EXPECT_NEAR(dk, rhs, 1e-8 * std::max(1.0, std::abs(rhs))) << "a=" << c.a << " tau=" << tau;
    }
  }
}

double relative_error(double value, double exact) {
  return std::abs(value - exact) / std::max(std::abs(exact), std::numeric_limits<double>::min());
}

TEST(ScalarAnalytic, DavisonMakiOneShotAndSteppedTo1e12) {
  for (auto variant : {DavisonMaki::OneShot, DavisonMaki::Stepped}) {
    StateTransitionSolver<Dyn, Dyn> solver(variant, {});
    for (const auto& c : kScalarCases) {
      for (double tau : kScalarHorizons) {
        const auto r = solver.solve(c.problem(), tau);
        ASSERT_TRUE(r.ok()) << solver.name() << " tau " << tau << ": " << r.message;
        const double exact = c.exact(tau);
        // Exact for frozen matrices: only rounding in exp and one division
        // remain; 1e-12 relative (~5000 eps) leaves room for the rounding of
        // exp at the longest horizons.
        EXPECT_NEAR(r.K(0, 0), exact, 1e-12 * std::abs(exact)) << solver.name() << " a=" << c.a << " tau=" << tau;
        EXPECT_LE(r.diagnostics.error_estimate, 1e-12) << solver.name();
      }
    }
  }
}

TEST(ScalarAnalytic, BackwardRk4To1e12AtAFineStep) {
  // max_step_s = 1e-4 and rates s k <= 40 /s: (40 h)^4 / 120 ~ 2e-13 local
  // truncation per unit decay; rounding over <= 1e5 steps ~ sqrt(1e5) eps.
  RiccatiSolverOptions options;
  options.backward.max_step_s = 1e-4;
  BackwardIntegrationSolver<Dyn, Dyn> solver(BackwardIntegrator::Rk4, options);
  for (const auto& c : kScalarCases) {
    for (double tau : kScalarHorizons) {
      const auto r = solver.solve(c.problem(), tau);
      ASSERT_TRUE(r.ok()) << "tau " << tau << ": " << r.message;
      EXPECT_LE(relative_error(r.K(0, 0), c.exact(tau)), 1e-12) << "a=" << c.a << " tau=" << tau;
    }
  }
}

// Explicit Euler (order 1), registered for the test below like an outside
// integrator would be: the backward solver takes it by name.
class ExplicitEuler final : public ode::Integrator {
 public:
  explicit ExplicitEuler(const ode::IntegratorOptions& o) : h_(o.max_step_s) {}
  std::string_view name() const override { return "test-explicit-euler"; }
  int order() const override { return 1; }

 protected:
  ode::IntegrationResult do_integrate(const ode::OdeSystem& system, double t0, double t1,
                                      Eigen::Ref<Eigen::VectorXd> x) override {
    ode::IntegrationResult result;
    const long steps = std::max(1L, static_cast<long>(std::ceil(std::abs(t1 - t0) / h_ - 1e-12)));
    const double h = (t1 - t0) / static_cast<double>(steps);
    Eigen::VectorXd dxdt(x.size());
    for (long i = 0; i < steps; ++i) {
      system.rhs(t0 + h * static_cast<double>(i), x, dxdt);
      x += h * dxdt;
    }
    result.stats.steps = steps;
    result.stats.rhs_evaluations = steps;
    return result;
  }

 private:
  double h_;
};

TEST(ScalarAnalytic, BackwardIntegrationTakesAnyRegisteredIntegratorByName) {
  auto& integrators = ode::integrator_registry();
  if (!integrators.contains("test-explicit-euler"))
    integrators.add("test-explicit-euler", "explicit Euler, for this test",
                    [](const ode::IntegratorOptions& o) { return std::make_unique<ExplicitEuler>(o); });
  ode::IntegratorOptions step;
  step.max_step_s = 1e-4;
  RiccatiSolverOptions options;
  options.max_error_estimate = 1.0;  // Euler is inaccurate: the test reads its estimate, not its status
  BackwardIntegrationSolver<Dyn, Dyn> solver("backward-euler", "test-explicit-euler", step, options);
  EXPECT_EQ(solver.name(), "backward-euler");
  int transients = 0;
  for (const auto& c : kScalarCases) {
    for (double tau : {0.01, 0.1, 0.5}) {
      const auto r = solver.solve(c.problem(), tau);
      ASSERT_TRUE(r.ok()) << "tau " << tau << ": " << r.message;
      const double error = relative_error(r.K(0, 0), c.exact(tau));
      // Once converged to the CARE root Euler's error decays away (its fixed
      // point is the root): the estimate is checked where the error is real.
      if (error < 1e-10) continue;
      ++transients;
      // Step doubling with order 1 (Richardson: err(h) ~ ||K_h - K_2h|| / (2^1 - 1)): the estimate
      // is the error to first order in h = 1e-4, so within a factor 2 of it.
      EXPECT_GT(r.diagnostics.error_estimate, 0.5 * error) << "a=" << c.a << " tau=" << tau;
      EXPECT_LT(r.diagnostics.error_estimate, 2.0 * error) << "a=" << c.a << " tau=" << tau;
    }
  }
  EXPECT_GE(transients, 3);  // Euler at h = 1e-4 is visibly inexact on the transients
  EXPECT_THROW((BackwardIntegrationSolver<Dyn, Dyn>("x", "no-such-integrator", step, options)), UnknownNameError);
}

TEST(ScalarAnalytic, BackwardRk4ErrorEstimateIsHonestAtACoarseStep) {
  // At max_step_s = 1e-3 RK4 is not 1e-12 accurate on the fast transient of
  // f = 20 (7.8e-10), but its step-doubling estimate says so.
  RiccatiSolverOptions options;
  options.backward.max_step_s = 1e-3;
  BackwardIntegrationSolver<Dyn, Dyn> solver(BackwardIntegrator::Rk4, options);
  for (const auto& c : kScalarCases) {
    for (double tau : kScalarHorizons) {
      const auto r = solver.solve(c.problem(), tau);
      ASSERT_TRUE(r.ok()) << "tau " << tau << ": " << r.message;
      // Richardson is asymptotically exact: 3x margin, plus a rounding floor
      // (random-walk accumulation over <= 1e4 steps: ~100 x 5 eps = 1e-13).
      EXPECT_LE(relative_error(r.K(0, 0), c.exact(tau)), 3.0 * r.diagnostics.error_estimate + 1e-13)
          << "a=" << c.a << " tau=" << tau;
    }
  }
}

TEST(ScalarAnalytic, BackwardCvodeToItsTolerance) {
  // CVODE controls the local error to rtol |k| + atol per step, not the
  // global error (worst case: the sum over ~200-800 steps); on this
  // contractive flow it stays a small multiple, observed <= 15x: bound 30x.
  // 1e-12 relative is out of reach; at rtol = 1e-10 the 1e-8
  // acceptance of its own estimate is marginal (1.6e-8 on a = 0), so 1e-11.
  RiccatiSolverOptions options;
  options.backward.relative_tolerance = 1e-11;
  options.backward.absolute_tolerance = 1e-13;
  BackwardIntegrationSolver<Dyn, Dyn> solver(BackwardIntegrator::Cvode, options);
  for (const auto& c : kScalarCases) {
    for (double tau : kScalarHorizons) {
      const auto r = solver.solve(c.problem(), tau);
      ASSERT_TRUE(r.ok()) << "tau " << tau << ": " << r.message;
      const double exact = c.exact(tau);
      const double bound =
          30.0 * (options.backward.relative_tolerance * std::abs(exact) + options.backward.absolute_tolerance);
      EXPECT_NEAR(r.K(0, 0), exact, bound) << "a=" << c.a << " tau=" << tau;
      // Its own estimate (tight vs 10x loose) bounds the actual error.
      EXPECT_LE(relative_error(r.K(0, 0), exact), r.diagnostics.error_estimate + 1e-14)
          << "a=" << c.a << " tau=" << tau;
    }
  }
}

TEST(ScalarAnalytic, BackwardCvodeErrorShrinksWithTheTolerance) {
  const auto& c = kScalarCases[0];
  double previous = 1.0;
  for (double rtol : {1e-6, 1e-8, 1e-10}) {
    RiccatiSolverOptions options;
    options.backward.relative_tolerance = rtol;
    options.backward.absolute_tolerance = 1e-2 * rtol;
    options.max_error_estimate = 1e-3;
    BackwardIntegrationSolver<Dyn, Dyn> solver(BackwardIntegrator::Cvode, options);
    const auto r = solver.solve(c.problem(), 1.0);
    ASSERT_TRUE(r.ok()) << r.message;
    const double error = std::abs(r.K(0, 0) - c.exact(1.0));
    EXPECT_LT(error, 0.1 * previous) << "rtol " << rtol;  // >= 10x per 100x in rtol
    previous = error;
  }
}

TEST(RiccatiOde, PacksTheUpperTriangleAndEvaluatesEq15) {
  Eigen::MatrixXd A(3, 3), S(3, 3), Q(3, 3), P(3, 3);
  A << 0.1, 2, -1, 0.5, -0.3, 0.7, 1.1, 0.2, 0.4;
  S << 2, 0.3, 0.1, 0.3, 1, 0.2, 0.1, 0.2, 0.5;
  Q << 1, 0.1, 0, 0.1, 2, 0.3, 0, 0.3, 3;
  P << 4, 1, 0.5, 1, 3, 0.2, 0.5, 0.2, 2;
  RiccatiOde<Dyn> ode(3);
  ode.set_coefficients(A, S, Q);
  ASSERT_EQ(ode.dimension(), 6);
  Eigen::VectorXd packed(6), dpacked(6);
  RiccatiOde<Dyn>::pack(P, packed);
  EXPECT_EQ(packed, (Eigen::VectorXd(6) << 4, 1, 3, 0.5, 0.2, 2).finished());
  Eigen::MatrixXd round_trip(3, 3);
  RiccatiOde<Dyn>::unpack(packed, round_trip);
  EXPECT_EQ(round_trip, P);
  ode.rhs(0.0, packed, dpacked);
  Eigen::MatrixXd dP(3, 3);
  RiccatiOde<Dyn>::unpack(dpacked, dP);
  const Eigen::MatrixXd expected = Q + P * A + A.transpose() * P - P * S * P;
  // Same products, different association: a few ulps of the largest term.
  EXPECT_LE((dP - expected).norm(), 1e-13 * (P * S * P).norm());
}

}  // namespace
}  // namespace qsddre::riccati
