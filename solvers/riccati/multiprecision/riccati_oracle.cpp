// The multiprecision Riccati oracle (see riccati_oracle.hpp).
#include "solvers/riccati/multiprecision/riccati_oracle.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "solvers/riccati/care/care_solver.hpp"

namespace qsddre::riccati::multiprecision {
namespace {

MpMatrix symmetric_part(const MpMatrix& X) {
  return 0.5 * (X + X.transpose());
}

struct MpProblem {
  MpMatrix A, S, Q, F;
};

MpProblem to_mp_problem(const DynamicProblem& p) {
  MpProblem mp{to_mp(p.A), MpMatrix(), to_mp(p.Q), to_mp(p.F)};
  const MpMatrix B = to_mp(p.B);
  const MpMatrix R = to_mp(p.R);
  mp.S = symmetric_part(B * Eigen::LLT<MpMatrix>(R).solve(MpMatrix(B.transpose())));
  return mp;
}

mpreal power_of_two(long k) {
  return mpfr::pow(mpreal(2), k);
}

// Method 1: one exponential of the Hamiltonian over h = tau / 2^k, then k
// doublings of the linear fractional map K -> H + A^T K (I + G K)^-1 A.
MpMatrix doubling_solution(const MpProblem& p, double horizon_s, int& doublings) {
  doublings = 0;
  if (horizon_s == 0.0) return p.F;
  const Eigen::Index n = p.A.rows();
  MpMatrix ham(2 * n, 2 * n);
  ham << -p.A, p.S, p.Q, p.A.transpose();
  const mpreal tau(horizon_s);
  const mpreal growth = one_norm(ham) * tau;
  if (growth > mpreal(0.5)) doublings = static_cast<int>(mpfr::ceil(mpfr::log2(growth / mpreal(0.5))).toLong());
  const MpMatrix phi = exponential(MpMatrix(ham * (tau / power_of_two(doublings))));
  const Eigen::PartialPivLU<MpMatrix> p11(phi.topLeftCorner(n, n));
  MpMatrix a = p11.inverse();
  MpMatrix g = symmetric_part(a * phi.topRightCorner(n, n));
  MpMatrix h = symmetric_part(phi.bottomLeftCorner(n, n) * a);
  const MpMatrix identity = MpMatrix::Identity(n, n);
  for (int i = 0; i < doublings; ++i) {
    const MpMatrix m = Eigen::PartialPivLU<MpMatrix>(MpMatrix(identity + g * h)).inverse();  // (I + G H)^-1
    const MpMatrix am = a * m;
    const MpMatrix g_next = symmetric_part(g + am * g * a.transpose());
    const MpMatrix h_next = symmetric_part(h + a.transpose() * h * m * a);
    a = am * a;
    g = g_next;
    h = h_next;
  }
  // K = H + A^T F (I + G F)^-1 A; F (I + G F)^-1 = ((I + F G)^-1 F) with F, G symmetric.
  const MpMatrix f_m = Eigen::PartialPivLU<MpMatrix>(MpMatrix(identity + p.F * g)).solve(p.F);
  return symmetric_part(h + a.transpose() * f_m * a);
}

// Method 2's per-problem part: K+ by Newton–Kleinman and the Lyapunov
// operator of its closed loop.
struct StabilisingRoot {
  MpMatrix K_plus, closed_loop;
  std::unique_ptr<KroneckerLyapunov> gramian;  ///< Acl W + W Acl^T = C
  std::string message;                         ///< why unavailable (empty: available)
};

double spectral_abscissa(const Eigen::MatrixXd& M) {
  Eigen::EigenSolver<Eigen::MatrixXd> eig(M, false);
  if (eig.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return eig.eigenvalues().real().maxCoeff();
}

// A, Q in double (the Schur start) and A, S, Q in multiprecision.
StabilisingRoot stabilising_root(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q, const MpProblem& mp) {
  StabilisingRoot root;
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd S = to_double(mp.S);
  Eigen::MatrixXd X0 = Eigen::MatrixXd::Zero(n, n);
  CareSolver care(n);
  const CareReport report = care.solve_schur(A, S, Q, CareOptions{}, X0);
  if (!(report.ok() || report.status == CareStatus::InaccurateResult) || !X0.allFinite() ||
      !(spectral_abscissa(A - S * X0) < 0.0)) {
    root.message = "no stabilising start for Newton-Kleinman (double CARE: " + std::string(to_string(report.status)) +
                   (report.message.empty() ? "" : ", " + report.message) + ")";
    return root;
  }
  const long bits = static_cast<long>(mpreal::get_default_prec());
  const double converged = std::ldexp(1.0, -static_cast<int>(bits) + 24);
  MpMatrix X = to_mp(X0);
  double last_step = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < 80; ++iteration) {
    const MpMatrix closed_loop = mp.A - mp.S * X;
    const KroneckerLyapunov newton_step(closed_loop.transpose());  // Acl^T X1 + X1 Acl = -(Q + X S X)
    if (!(newton_step.pivot_ratio() > 0.0)) {
      root.message = "Newton-Kleinman: singular Lyapunov operator";
      return root;
    }
    const MpMatrix X_next = newton_step.solve(MpMatrix(-(mp.Q + X * mp.S * X)));
    const double step = relative_difference(X_next, X);
    X = X_next;
    // Quadratic convergence: stop at the precision, or when steps stop shrinking below 1e-40.
    if (step <= converged || (step < 1e-40 && step >= last_step)) break;
    last_step = step;
    if (iteration == 79) {
      root.message = "Newton-Kleinman did not converge (last relative step " + std::to_string(step) + ")";
      return root;
    }
  }
  root.K_plus = X;
  root.closed_loop = mp.A - mp.S * X;
  root.gramian = std::make_unique<KroneckerLyapunov>(root.closed_loop);
  if (!(root.gramian->pivot_ratio() > 0.0)) root.message = "closed loop's Lyapunov operator is singular";
  return root;
}

// Method 2: the closed form about K+.
MpMatrix closed_form_solution(const StabilisingRoot& root, const MpProblem& p, double horizon_s) {
  const Eigen::Index n = p.A.rows();
  const MpMatrix E = exponential(MpMatrix(root.closed_loop * mpreal(horizon_s)));  // exp(Acl tau)
  const MpMatrix W = root.gramian->solve(MpMatrix(E * p.S * E.transpose() - p.S));
  const MpMatrix pi0 = p.F - root.K_plus;
  // Pi0 (I + W Pi0)^-1 = ((I + Pi0 W)^-1 Pi0)
  const MpMatrix pi0_m = Eigen::PartialPivLU<MpMatrix>(MpMatrix(MpMatrix::Identity(n, n) + pi0 * W)).solve(pi0);
  return symmetric_part(root.K_plus + E.transpose() * pi0_m * E);
}

std::vector<OracleSolution> solve_at_precision(const DynamicProblem& problem, const std::vector<double>& horizons_s,
                                               const OracleOptions& options, int bits) {
  const ScopedPrecision precision(bits);
  const MpProblem mp = to_mp_problem(problem);
  std::optional<StabilisingRoot> root;
  if (options.cross_check) root = stabilising_root(problem.A, problem.Q, mp);
  const double agreement = std::pow(10.0, -options.agreement_digits);
  std::vector<OracleSolution> out;
  out.reserve(horizons_s.size());
  for (const double tau : horizons_s) {
    OracleSolution s;
    s.precision_bits = bits;
    s.K_mp = doubling_solution(mp, tau, s.doublings);
    s.K = to_double(s.K_mp);
    s.ok = s.K.allFinite();
    if (!s.ok) s.message = "doubling: K is not finite";
    if (s.ok && root && root->message.empty()) {
      s.method_difference = relative_difference(s.K_mp, closed_form_solution(*root, mp, tau));
      s.cross_checked = s.method_difference <= agreement;
      if (!s.cross_checked) {
        s.ok = false;
        s.message = "doubling and closed form differ by " + std::to_string(s.method_difference);
      }
    } else if (s.ok && root) {
      s.message = "not cross-checked: " + root->message;
    }
    out.push_back(std::move(s));
  }
  return out;
}

void check_horizon(double horizon_s) {
  if (!std::isfinite(horizon_s) || horizon_s < 0.0)
    throw std::invalid_argument("oracle_riccati_solution: horizon_s = " + std::to_string(horizon_s) +
                                " must be finite and >= 0");
}

}  // namespace

std::vector<OracleSolution> oracle_riccati_solutions(const DynamicProblem& problem,
                                                     const std::vector<double>& horizons_s,
                                                     const OracleOptions& options) {
  for (const double tau : horizons_s) check_horizon(tau);
  std::vector<OracleSolution> out = solve_at_precision(problem, horizons_s, options, options.precision_bits);
  std::vector<double> retry_horizons_s;
  std::vector<std::size_t> retry_index;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!out[i].ok) {
      retry_horizons_s.push_back(horizons_s[i]);
      retry_index.push_back(i);
    }
  if (retry_index.empty()) return out;
  std::vector<OracleSolution> again =
      solve_at_precision(problem, retry_horizons_s, options, 2 * options.precision_bits);
  for (std::size_t j = 0; j < retry_index.size(); ++j) out[retry_index[j]] = std::move(again[j]);
  return out;
}

OracleCareRoot oracle_stabilising_care_root(const Eigen::MatrixXd& A, const Eigen::MatrixXd& S,
                                            const Eigen::MatrixXd& Q, int precision_bits) {
  const ScopedPrecision precision(precision_bits);
  const MpProblem mp{to_mp(A), symmetric_part(to_mp(S)), to_mp(Q), MpMatrix()};
  StabilisingRoot root = stabilising_root(A, Q, mp);
  OracleCareRoot out;
  out.message = root.message;
  out.ok = root.message.empty();
  if (out.ok) {
    out.X_mp = root.K_plus;
    out.X = to_double(root.K_plus);
    const MpMatrix residual =
        mp.A.transpose() * root.K_plus + root.K_plus * mp.A - root.K_plus * mp.S * root.K_plus + mp.Q;
    out.relative_residual = mpreal(residual.norm() / mpfr::max(root.K_plus.norm(), mpreal(1e-300))).toDouble();
  }
  return out;
}

OracleSolution oracle_riccati_solution(const DynamicProblem& problem, double horizon_s, const OracleOptions& options) {
  return std::move(oracle_riccati_solutions(problem, {horizon_s}, options).front());
}

}  // namespace qsddre::riccati::multiprecision
