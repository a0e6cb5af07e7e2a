// An outside project's own Riccati solver: explicit Euler in tau on the DRE
// (paper Eq. 15), registered under a new name next to the built-ins, checked
// against the analytic solution of a scalar DRE.
#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <solvers/riccati/dense/kernels/kernel_dispatch.hpp>
#include <solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp>

// README-EXAMPLE-BEGIN (README.md shows this block; the readme_example test compares)
#include <solvers/riccati/solver_registry.hpp>
namespace qr = qsddre::riccati;

class EulerBackwardSolver final : public qr::DynamicRiccatiSolver {
 public:
  std::string_view name() const override { return "consumer-euler"; }

 protected:
  void do_solve(const Problem& p, double horizon_s, Result& r) override {
    const Eigen::MatrixXd S = p.B * p.R.llt().solve(p.B.transpose());
    const int steps = 200000;
    const double h = horizon_s / steps;
    Eigen::MatrixXd K = p.F;
    for (int i = 0; i < steps; ++i) K += h * (p.Q + K * p.A + p.A.transpose() * K - K * S * K);  // dK/dtau
    r.K = 0.5 * (K + K.transpose());
    r.diagnostics.iterations = steps;
  }
};

void register_solver() {  // in a plugin: the body of QSDDRE_PLUGIN("my-plugin") { ... }
  qr::riccati_solver_registry().add(
      "consumer-euler", "explicit Euler, for the package test",
      [](const qr::RiccatiSolverOptions&) { return std::make_unique<EulerBackwardSolver>(); });
}
// README-EXAMPLE-END

int main() {
  register_solver();
  auto& registry = qr::riccati_solver_registry();
  bool listed = false;
  for (const auto& n : registry.names()) listed = listed || n == "consumer-euler";
  if (!listed) {
    std::puts("consumer-euler is not listed by the registry");
    return 1;
  }
  // Scalar DRE dk/dtau = q + 2ak - (b^2/r)k^2, k(0) = f. With s = b^2/r,
  // roots k+- = (a +- beta)/s, beta = sqrt(a^2 + q s); the solution is
  // k = k+ + (k- - k+) c e^{-2 beta tau} / (1 - c e^{-2 beta tau})... written
  // below in the equivalent form with c = (f - k+)/(f - k-).
  const double a = 0.5, b = 1.0, q = 2.0, rr = 1.0, f = 0.3, tau = 1.0;
  const double s = b * b / rr, beta = std::sqrt(a * a + q * s);
  const double kp = (a + beta) / s, km = (a - beta) / s, c = (f - kp) / (f - km);
  const double e = c * std::exp(-2.0 * beta * tau);
  const double k_exact = (kp - km * e) / (1.0 - e);
  qr::DynamicProblem problem{Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
                             Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, rr),
                             Eigen::MatrixXd::Constant(1, 1, f)};
  auto solver = registry.create<qr::DynamicRiccatiSolver>("consumer-euler");
  const auto result = solver->solve(problem, tau);
  // Explicit Euler with h = 5e-6 has a global error of order h * |k''| ~ 1e-5.
  const double error = std::abs(result.K(0, 0) - k_exact);
  std::printf("consumer-euler: status %s, K = %.12g, exact %.12g, error %.3g\n",
              std::string(qr::to_string(result.status)).c_str(), result.K(0, 0), k_exact, error);
  if (!result.ok() || error >= 1e-4) return 1;

  // A fixed-size problem built here, with this project's flags (no ISA
  // flag), solved by the library's lyapunov-negative with each kernel set
  // (the AVX2 one is compiled into the library): the layout of
  // SubsystemProblem and RiccatiResult<6> must agree across the boundary.
  // Reference: this file's own explicit Euler on the same DRE.
  qr::SubsystemProblem subsystem;
  subsystem.A.setZero();
  subsystem.A.topRightCorner<3, 3>().setIdentity();  // a double integrator per axis
  subsystem.B.setZero();
  subsystem.B.bottomRows<3>().setIdentity();
  subsystem.Q.setIdentity();
  subsystem.R.setIdentity();
  subsystem.F.setIdentity();
  qr::DynamicProblem dynamic{subsystem.A, subsystem.B, subsystem.Q, subsystem.R, subsystem.F};
  const Eigen::MatrixXd K_euler = registry.create<qr::DynamicRiccatiSolver>("consumer-euler")->solve(dynamic, 1.0).K;
  for (auto set : qr::kernels::supported_kernel_sets()) {
    qr::kernels::set_kernel_set(set);
    const auto fixed = registry.create<qr::SubsystemRiccatiSolver>("lyapunov-negative")->solve(subsystem, 1.0);
    const double relative_error = (fixed.K - K_euler).norm() / K_euler.norm();
    std::printf("lyapunov-negative with the %s kernels: status %s, ||K - K_euler|| / ||K|| = %.3g\n",
                std::string(qr::kernels::to_string(set)).c_str(), std::string(qr::to_string(fixed.status)).c_str(),
                relative_error);
    // Euler's global error, h = 5e-6 times |K''| = O(1) here, is ~1e-5.
    if (!fixed.ok() || !(relative_error < 1e-4)) return 1;
  }
  return 0;
}
