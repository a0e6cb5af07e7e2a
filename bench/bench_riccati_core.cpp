// Riccati building blocks and every registered finite-horizon solver, with
// SLICOT's SB02MD / SB02OD / SB03MD on the same inputs in the same binary (so ratios
// are measured in one run; the host switches speed states, see README.md).
// The peers' whole finite-horizon step in C + SLICOT (SB02MD + SB03MD +
// MB05OD), rows slicot-step-{negative,positive}/..., is registered by
// bench_riccati_peer_step.cpp, linked into the same binary.
//
// Suites are stamped per registered solver at start-up (iterating the
// registry), so a newly registered solver appears without editing this file:
//   <solver>/<subsystem>/<mode>/tau:<s>
// subsystem: translation | orientation (fixed 6x3) | n:<N> (dynamic, random)
// mode: cold (reset() before every call: no warm start, no reuse)
//       warm (orientation along a smooth attitude trajectory sampled at 1 kHz:
//             a different frozen problem at every call, warm start on)
//       same-problem (only tau changes between calls)
//       n:<N>/warm: a random system drifting smoothly (warm start on)
// The dynamic-size adapter (a solver registered for Dynamic x Dynamic only,
// served in the 6x3 SDDRE loop): adapter/<solver>/orientation/warm/tau:1 is
// the dynamic instantiation of a built-in behind DynamicSizeAdapter<6, 3>, to
// compare with <solver>/orientation/warm/tau:1 (the native 6x3 one);
// adapter-overhead/{native,adapted} is a solver that returns K = F at each
// size, so their difference is the adapter's own cost (copies and the second
// validation).
// Kernel sets (solvers/riccati/dense/kernels): kernels:<set>/... repeats the
// hot rows with the baseline and the AVX2 + FMA kernels chosen explicitly, in
// the same run (interleaved with --benchmark_enable_random_interleaving), and
// kernels:<set>/{invert-12x12,multiply-6x6,expm-6x6} the kernels alone;
// inline/multiply-6x6 is Eigen's inline lazy product (what a dispatched 6 x 6
// product replaces: the price of its indirect call).
// Counters: residual (diagnostics.relative_residual), error_estimate,
// iterations (per call), fallbacks (per call), failures (per call).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "solvers/riccati/care/care_driver.hpp"
#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/care/extended_pencil_care.hpp"
#include "solvers/riccati/dense/kernels/kernel_dispatch.hpp"
#include "solvers/riccati/dense/small_inverse.hpp"
#include "solvers/riccati/dense/small_product.hpp"
#include "solvers/riccati/exponential/matrix_exponential.hpp"
#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/lyapunov/lyapunov_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"
#include "tests/common/slicot.hpp"
#include "tests/common/slicot_care.hpp"
#include "tests/support/quadrotor_problems.hpp"

namespace {

namespace rc = qsddre::riccati;
namespace qt = qsddre::testing;
using Eigen::MatrixXd;

const std::vector<double> kHorizons = {0.1, 1.0, 10.0, 100.0};
const std::vector<int> kDynamicSizes = {6, 12, 24, 48};

template <class Solver, class Result>
void record(benchmark::State& state, const Solver& solver, const Result& last, double iterations_total) {
  const double calls = static_cast<double>(state.iterations());
  state.counters["residual"] = last.diagnostics.relative_residual;
  state.counters["error_estimate"] = last.diagnostics.error_estimate;
  state.counters["iterations"] = iterations_total / calls;
  state.counters["fallbacks"] = static_cast<double>(solver.counters().fallbacks) / calls;
  state.counters["failures"] = static_cast<double>(solver.counters().failures) / calls;
  if (!last.ok()) state.SetLabel(std::string(rc::to_string(last.status)));
}

// One cold solve per iteration (solver state reset before each), any size.
template <class Solver, class Problem>
void cold_repeated(benchmark::State& state, Solver& solver, const Problem& problem, double tau) {
  typename Solver::Result last;
  double iterations = 0;
  for (auto _ : state) {
    solver.reset();
    last = solver.solve(problem, tau);
    iterations += last.diagnostics.iterations;
    benchmark::DoNotOptimize(last.K.data());
  }
  record(state, solver, last, iterations);
}

rc::RiccatiSolverOptions with_decoupling(rc::Decoupling decoupling) {
  rc::RiccatiSolverOptions options;
  options.decoupling = decoupling;
  return options;
}

void solver_cold_fixed(benchmark::State& state, std::string name, rc::SubsystemProblem problem, double tau,
                       rc::Decoupling decoupling) {
  auto solver = rc::riccati_solver_registry().create<rc::SubsystemRiccatiSolver>(name, with_decoupling(decoupling));
  cold_repeated(state, *solver, problem, tau);
}

// One solve per iteration on the next of `samples` (cycling), warm start on;
// the first call, cold, is outside the timed region.
template <class Solver, class Problem>
void warm_along(benchmark::State& state, Solver& solver, const std::vector<Problem>& samples, double tau) {
  (void)solver.solve(samples[0], tau);
  typename Solver::Result last;
  double iterations = 0;
  std::size_t k = 1;
  for (auto _ : state) {
    last = solver.solve(samples[k], tau);
    iterations += last.diagnostics.iterations;
    k = k + 1 < samples.size() ? k + 1 : 0;
    benchmark::DoNotOptimize(last.K.data());
  }
  record(state, solver, last, iterations);
}

void solver_warm_trajectory(benchmark::State& state, std::string name, double tau, rc::Verification verification,
                            rc::Decoupling decoupling, rc::WarmStart warm_start) {
  rc::RiccatiSolverOptions options = with_decoupling(decoupling);
  options.verification = verification;
  options.warm_start = warm_start;
  auto solver = rc::riccati_solver_registry().create<rc::SubsystemRiccatiSolver>(name, options);
  // Precomputed 1 kHz samples (set-up outside the timed region).
  std::vector<rc::SubsystemProblem> samples;
  for (int k = 0; k < 4000; ++k) samples.push_back(qt::orientation_along_trajectory(1e-3 * k));
  warm_along(state, *solver, samples, tau);
}

void solver_same_problem(benchmark::State& state, std::string name, rc::SubsystemProblem problem,
                         rc::Decoupling decoupling) {
  auto solver = rc::riccati_solver_registry().create<rc::SubsystemRiccatiSolver>(name, with_decoupling(decoupling));
  (void)solver->solve(problem, 1.0);
  rc::SubsystemRiccatiSolver::Result last;
  double tau = 1.0;
  for (auto _ : state) {
    tau = tau < 5.0 ? tau + 1e-3 : 1.0;  // only the horizon changes
    last = solver->solve(problem, tau);
    benchmark::DoNotOptimize(last.K.data());
  }
  record(state, *solver, last, 0.0);
}

void solver_cold_dynamic(benchmark::State& state, std::string name, int n, double tau) {
  auto solver = rc::riccati_solver_registry().create<rc::DynamicRiccatiSolver>(name);
  cold_repeated(state, *solver, qt::random_stabilizable_problem(n, n / 2, 42u + static_cast<unsigned>(n)), tau);
}

// A random system drifting smoothly: A_k = A + 0.05 sin(2 pi k / 256) dA, a
// new frozen problem at every call (periodic, so cycling has no jump), warm
// start on: the dynamic-size analogue of orientation/warm.
void solver_warm_dynamic(benchmark::State& state, std::string name, int n, double tau) {
  auto solver = rc::riccati_solver_registry().create<rc::DynamicRiccatiSolver>(name);
  const auto base = qt::random_stabilizable_problem(n, n / 2, 42u + static_cast<unsigned>(n));
  const MatrixXd drift = qt::random_stabilizable_problem(n, n / 2, 1042u + static_cast<unsigned>(n)).A;
  constexpr int kSamples = 256;
  std::vector<rc::DynamicProblem> samples(kSamples, base);
  for (int k = 0; k < kSamples; ++k) samples[k].A += 0.05 * std::sin(2.0 * 3.141592653589793 * k / kSamples) * drift;
  warm_along(state, *solver, samples, tau);
}

// ---- the dynamic-size adapter ----

// K = F: no numerical work, so a benchmark of it measures the plumbing.
template <int N, int M>
class TerminalWeightSolver final : public rc::FiniteHorizonRiccatiSolver<N, M> {
 public:
  std::string_view name() const override { return "terminal-weight"; }

 protected:
  void do_solve(const typename rc::FiniteHorizonRiccatiSolver<N, M>::Problem& p, double,
                typename rc::FiniteHorizonRiccatiSolver<N, M>::Result& r) override {
    r.K = p.F;
  }
};

void adapter_warm_trajectory(benchmark::State& state, std::string name) {
  rc::DynamicSizeAdapter<6, 3> solver(rc::riccati_solver_registry().create<rc::DynamicRiccatiSolver>(name));
  std::vector<rc::SubsystemProblem> samples;
  for (int k = 0; k < 4000; ++k) samples.push_back(qt::orientation_along_trajectory(1e-3 * k));
  warm_along(state, solver, samples, 1.0);
}

void adapter_overhead(benchmark::State& state, bool adapted) {
  std::unique_ptr<rc::SubsystemRiccatiSolver> solver;
  if (adapted)
    solver = std::make_unique<rc::DynamicSizeAdapter<6, 3>>(
        std::make_unique<TerminalWeightSolver<Eigen::Dynamic, Eigen::Dynamic>>());
  else
    solver = std::make_unique<TerminalWeightSolver<6, 3>>();
  std::vector<rc::SubsystemProblem> samples;
  for (int k = 0; k < 4000; ++k) samples.push_back(qt::orientation_along_trajectory(1e-3 * k));
  warm_along(state, *solver, samples, 1.0);
}

// ---- building blocks and SLICOT on the same inputs ----

struct CareInput {
  MatrixXd A, S, Q, B, R;
};
CareInput care_input(const std::string& which) {
  const auto p = which == "translation"   ? qt::to_dynamic(qt::translation_problem())
                 : which == "orientation" ? qt::to_dynamic(qt::orientation_hover())
                                          : qt::random_stabilizable_problem(std::stoi(which), std::stoi(which) / 2, 7);
  return {p.A, qt::input_weight_s(p.B, p.R), p.Q, p.B, p.R};
}

// care-schur: the defaults (dgebal/dgebak around dgees; a problem of
// uncoupled groups of states split into one CARE per group: the translation
// subsystem is three 2-state CAREs). care-schur-coupled: the whole 2n x 2n
// Hamiltonian whatever its structure, which is what SB02MD orders.
// care-schur-unbalanced: that, without balancing, as SB02MD (SCAL = 'N').
void care_schur(benchmark::State& state, std::string which, rc::Balancing balancing, rc::Decoupling decoupling) {
  const CareInput in = care_input(which);
  rc::CareSolver care(in.A.rows());
  MatrixXd X(in.A.rows(), in.A.rows());
  rc::CareReport report;
  rc::CareOptions options;
  options.balancing = balancing;
  options.decoupling = decoupling;
  for (auto _ : state) {
    report = care.solve_schur(in.A, in.S, in.Q, options, X);
    benchmark::DoNotOptimize(X.data());
  }
  state.counters["residual"] = report.relative_residual;
  state.counters["groups"] = report.decoupled_groups;
  state.counters["repeated"] = report.repeated_groups;
}

void care_newton_trajectory(benchmark::State& state) {
  std::vector<CareInput> samples;
  for (int k = 0; k < 4000; ++k) {
    const auto p = qt::to_dynamic(qt::orientation_along_trajectory(1e-3 * k));
    samples.push_back({p.A, qt::input_weight_s(p.B, p.R), p.Q, p.B, p.R});
  }
  rc::CareSolver care(6);
  MatrixXd X(6, 6), X_previous(6, 6);
  (void)care.solve_schur(samples[0].A, samples[0].S, samples[0].Q, {}, X_previous);
  rc::CareReport report;
  double iterations = 0, fallbacks = 0;
  std::size_t k = 1;
  for (auto _ : state) {
    report = care.solve_newton(samples[k].A, samples[k].S, samples[k].Q, X_previous, {}, X);
    X_previous = X;
    iterations += report.iterations;
    fallbacks += report.fell_back ? 1 : 0;
    k = k + 1 < samples.size() ? k + 1 : 0;
  }
  state.counters["residual"] = report.relative_residual;
  state.counters["iterations"] = iterations / static_cast<double>(state.iterations());
  state.counters["fallbacks"] = fallbacks / static_cast<double>(state.iterations());
}

void slicot_sb02md(benchmark::State& state, std::string which) {
  const CareInput in = care_input(which);
  qt::SlicotCareWorkspace ws(static_cast<int>(in.A.rows()));
  double rcond = 0;
  rc::CareSolver check;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ws.solve(in.A, in.S, in.Q, true, rcond));
  }
  state.counters["residual"] = check.relative_residual(in.A, in.S, in.Q, ws.q);
}

// care-pencil: the extended (2n + m) pencil, QZ by dgges with ordering
// (extended_pencil_care.hpp); slicot-sb02od: SLICOT's extended-pencil method
// on the same B, R (JOBB = 'B'). Both allocate their workspace per call.
void care_pencil(benchmark::State& state, std::string which) {
  const CareInput in = care_input(which);
  rc::ExtendedPencilCare pencil;
  MatrixXd X(in.A.rows(), in.A.rows());
  rc::CareReport report;
  for (auto _ : state) {
    report = pencil.solve(in.A, in.B, in.Q, in.R, {}, X);
    benchmark::DoNotOptimize(X.data());
  }
  rc::CareSolver check;
  state.counters["residual"] = check.relative_residual(in.A, in.S, in.Q, X);
  if (!report.ok()) state.SetLabel(report.message);
}

void slicot_sb02od(benchmark::State& state, std::string which) {
  const CareInput in = care_input(which);
  qt::Sb02odResult result;
  for (auto _ : state) {
    result = qt::slicot_sb02od(in.A, in.B, in.Q, in.R, true);
    benchmark::DoNotOptimize(result.X.data());
  }
  rc::CareSolver check;
  state.counters["residual"] = check.relative_residual(in.A, in.S, in.Q, result.X);
}

// care-driver: the CARE driver with method auto (Schur here: R = I is well
// conditioned) plus the condition number and FERR estimate it attaches to the root.
void care_driver(benchmark::State& state, std::string which) {
  const CareInput in = care_input(which);
  rc::CareDriver driver;
  rc::CareSolution solution;
  for (auto _ : state) {
    solution = driver.solve(in.A, in.B, in.Q, in.R, {});
    benchmark::DoNotOptimize(solution.X.data());
  }
  state.counters["ferr"] = solution.forward_error_bound();
  state.counters["lyapunov_solves"] = solution.condition.lyapunov_solves;
}

MatrixXd lyapunov_matrix(const std::string& which) {  // the closed-loop matrix of the CARE input
  const CareInput in = care_input(which);
  rc::CareSolver care;
  MatrixXd X(in.A.rows(), in.A.rows());
  (void)care.solve_schur(in.A, in.S, in.Q, {}, X);
  return in.A - in.S * X;
}

void lyapunov_bartels_stewart(benchmark::State& state, std::string which) {
  const MatrixXd A = lyapunov_matrix(which);
  const MatrixXd C = care_input(which).S;
  rc::LyapunovSolver lyapunov(A.rows());
  MatrixXd X(A.rows(), A.rows());
  for (auto _ : state) {
    benchmark::DoNotOptimize(lyapunov.solve(A, C, X).scale);
  }
}

void slicot_sb03md(benchmark::State& state, std::string which) {
  const MatrixXd A = lyapunov_matrix(which);
  const MatrixXd C = care_input(which).S;
  qt::SlicotLyapunovWorkspace ws(static_cast<int>(A.rows()));
  double scale = 1, sep = 0, ferr = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ws.solve(A, C, scale, sep, ferr, false));
  }
}

// Runs body(state, args...) with kernel set `set` active, then restores the
// automatic choice.
template <class Body, class... Args>
void with_kernel_set(benchmark::State& state, rc::kernels::KernelSet set, Body body, Args... args) {
  rc::kernels::set_kernel_set(set);
  body(state, args...);
  rc::kernels::set_kernel_set(rc::kernels::best_kernel_set());
}

// The sign iteration's matrix: the orientation subsystem's Hamiltonian at hover.
Eigen::Matrix<double, 12, 12> orientation_hamiltonian() {
  const auto p = qt::orientation_hover();
  const Eigen::Matrix<double, 6, 6> S = p.B * p.R.llt().solve(p.B.transpose());
  Eigen::Matrix<double, 12, 12> H;
  H << p.A, -S, -p.Q, -p.A.transpose();
  return H;
}

void invert_12x12(benchmark::State& state) {
  const Eigen::Matrix<double, 12, 12> H = orientation_hamiltonian();
  Eigen::Matrix<double, 12, 12> inverse;
  for (auto _ : state) {
    inverse = H;
    benchmark::DoNotOptimize(rc::invert_in_place(inverse));
    benchmark::DoNotOptimize(inverse.data());
  }
}

// dispatched: the kernel set's 6 x 6 product through its table; else Eigen's
// inline lazy product on the same operands.
void multiply_6x6(benchmark::State& state, bool dispatched) {
  const Eigen::Matrix<double, 12, 12> H = orientation_hamiltonian();
  Eigen::Matrix<double, 6, 6> a = H.topLeftCorner<6, 6>(), b = H.topRightCorner<6, 6>(), c;
  for (auto _ : state) {
    benchmark::DoNotOptimize(a.data());
    if (dispatched)
      rc::kernels::active_kernels().multiply_6(c.data(), a.data(), b.data());
    else
      c.noalias() = a.lazyProduct(b);
    benchmark::DoNotOptimize(c.data());
    benchmark::ClobberMemory();
  }
}

// exp(-Acl tau) of Eq. (21) at tau = 1 s: the orientation closed loop's scale.
void expm_6x6(benchmark::State& state) {
  const Eigen::Matrix<double, 12, 12> H = orientation_hamiltonian();
  const Eigen::Matrix<double, 6, 6> M = H.topLeftCorner<6, 6>() + H.topRightCorner<6, 6>();
  Eigen::Matrix<double, 6, 6> result;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rc::matrix_exponential<6>(M, 1.0, result));
    benchmark::DoNotOptimize(result.data());
  }
}

std::string tau_label(double tau) {
  std::ostringstream os;
  os << tau;
  return os.str();
}

const bool registered = [] {
  for (const std::string& name : rc::riccati_solver_registry().names()) {
    for (double tau : kHorizons) {
      benchmark::RegisterBenchmark((name + "/translation/cold/tau:" + tau_label(tau)).c_str(), solver_cold_fixed, name,
                                   qt::translation_problem(), tau, rc::Decoupling::On);
      benchmark::RegisterBenchmark((name + "/orientation/cold/tau:" + tau_label(tau)).c_str(), solver_cold_fixed, name,
                                   qt::orientation_hover(), tau, rc::Decoupling::On);
      benchmark::RegisterBenchmark((name + "/orientation/warm/tau:" + tau_label(tau)).c_str(), solver_warm_trajectory,
                                   name, tau, rc::Verification::Auto, rc::Decoupling::On, rc::WarmStart::On);
    }
    // The same row without the perturbation check's indicators (as before
    // they existed): the in-loop cost of Verification::Auto is the ratio.
    benchmark::RegisterBenchmark((name + "/orientation/warm/tau:1/verification:off").c_str(), solver_warm_trajectory,
                                 name, 1.0, rc::Verification::Off, rc::Decoupling::On, rc::WarmStart::On);
    benchmark::RegisterBenchmark((name + "/translation/same-problem").c_str(), solver_same_problem, name,
                                 qt::translation_problem(), rc::Decoupling::On);
    benchmark::RegisterBenchmark((name + "/orientation/same-problem").c_str(), solver_same_problem, name,
                                 qt::orientation_hover(), rc::Decoupling::On);
    // The closed forms solve these uncoupled problems group by group
    // (decoupled_closed_form.hpp); the same rows solved coupled:
    if (name.rfind("lyapunov-", 0) == 0) {
      benchmark::RegisterBenchmark((name + "/translation/cold/tau:1/decoupling:off").c_str(), solver_cold_fixed, name,
                                   qt::translation_problem(), 1.0, rc::Decoupling::Off);
      benchmark::RegisterBenchmark((name + "/orientation/cold/tau:1/decoupling:off").c_str(), solver_cold_fixed, name,
                                   qt::orientation_hover(), 1.0, rc::Decoupling::Off);
      benchmark::RegisterBenchmark((name + "/translation/same-problem/decoupling:off").c_str(), solver_same_problem,
                                   name, qt::translation_problem(), rc::Decoupling::Off);
      // coupled either way: the price of the group search on a coupled problem
      benchmark::RegisterBenchmark((name + "/orientation/warm/tau:1/decoupling:off").c_str(), solver_warm_trajectory,
                                   name, 1.0, rc::Verification::Auto, rc::Decoupling::Off, rc::WarmStart::On);
    }
    // The sign-function CARE warm-started by the chord iteration
    // (chord_care_roots.hpp) on the rows above; the same row solving every
    // problem by the sign function:
    if (name.rfind("lyapunov-", 0) == 0 || name == "steady-state")
      benchmark::RegisterBenchmark((name + "/orientation/warm/tau:1/warm_start:off").c_str(), solver_warm_trajectory,
                                   name, 1.0, rc::Verification::Auto, rc::Decoupling::On, rc::WarmStart::Off);
    // backward-*: dense DRE integration costs O(n^3) per RHS (CVODE's
    // finite-difference Jacobian O(n^2) RHS more) and grows linearly with
    // tau: the size sweep runs at the shortest horizon only (n = 48 at
    // 100 s would take most of an hour), and without warm start (they have none).
    const bool integrating = name.rfind("backward-", 0) == 0;
    for (int n : kDynamicSizes) {
      for (double tau : integrating ? std::vector<double>{kHorizons.front()} : kHorizons)
        benchmark::RegisterBenchmark((name + "/n:" + std::to_string(n) + "/cold/tau:" + tau_label(tau)).c_str(),
                                     solver_cold_dynamic, name, n, tau);
      if (!integrating)
        benchmark::RegisterBenchmark((name + "/n:" + std::to_string(n) + "/warm/tau:1").c_str(), solver_warm_dynamic,
                                     name, n, 1.0);
    }
  }
  std::vector<std::string> inputs = {"translation", "orientation"};
  for (int n : kDynamicSizes) inputs.push_back(std::to_string(n));
  for (const auto& which : inputs) {
    const std::string suffix = which == "translation" || which == "orientation" ? which : "n:" + which;
    benchmark::RegisterBenchmark(("care-schur/" + suffix).c_str(), care_schur, which, rc::Balancing::On,
                                 rc::Decoupling::On);
    benchmark::RegisterBenchmark(("care-schur-coupled/" + suffix).c_str(), care_schur, which, rc::Balancing::On,
                                 rc::Decoupling::Off);
    benchmark::RegisterBenchmark(("care-schur-unbalanced/" + suffix).c_str(), care_schur, which, rc::Balancing::Off,
                                 rc::Decoupling::Off);
    benchmark::RegisterBenchmark(("slicot-sb02md/" + suffix).c_str(), slicot_sb02md, which);
    benchmark::RegisterBenchmark(("care-pencil/" + suffix).c_str(), care_pencil, which);
    benchmark::RegisterBenchmark(("slicot-sb02od/" + suffix).c_str(), slicot_sb02od, which);
    benchmark::RegisterBenchmark(("care-driver/" + suffix).c_str(), care_driver, which);
    benchmark::RegisterBenchmark(("lyapunov-bartels-stewart/" + suffix).c_str(), lyapunov_bartels_stewart, which);
    benchmark::RegisterBenchmark(("slicot-sb03md/" + suffix).c_str(), slicot_sb03md, which);
  }
  benchmark::RegisterBenchmark("inline/multiply-6x6", multiply_6x6, false);
  for (rc::kernels::KernelSet set : rc::kernels::supported_kernel_sets()) {
    const std::string prefix = "kernels:" + std::string(rc::kernels::to_string(set)) + "/";
    benchmark::RegisterBenchmark((prefix + "lyapunov-negative/orientation/warm/tau:1").c_str(),
                                 with_kernel_set<decltype(&solver_warm_trajectory), std::string, double,
                                                 rc::Verification, rc::Decoupling, rc::WarmStart>,
                                 set, &solver_warm_trajectory, std::string("lyapunov-negative"), 1.0,
                                 rc::Verification::Auto, rc::Decoupling::On, rc::WarmStart::On);
    benchmark::RegisterBenchmark(
        (prefix + "lyapunov-negative/translation/cold/tau:1").c_str(),
        with_kernel_set<decltype(&solver_cold_fixed), std::string, rc::SubsystemProblem, double, rc::Decoupling>, set,
        &solver_cold_fixed, std::string("lyapunov-negative"), qt::translation_problem(), 1.0, rc::Decoupling::On);
    benchmark::RegisterBenchmark((prefix + "invert-12x12").c_str(), with_kernel_set<decltype(&invert_12x12)>, set,
                                 &invert_12x12);
    benchmark::RegisterBenchmark((prefix + "multiply-6x6").c_str(), with_kernel_set<decltype(&multiply_6x6), bool>, set,
                                 &multiply_6x6, true);
    benchmark::RegisterBenchmark((prefix + "expm-6x6").c_str(), with_kernel_set<decltype(&expm_6x6)>, set, &expm_6x6);
  }
  benchmark::RegisterBenchmark("care-newton/orientation/warm", care_newton_trajectory);
  for (const char* name : {"lyapunov-negative", "steady-state", "state-transition-stepped"})
    benchmark::RegisterBenchmark((std::string("adapter/") + name + "/orientation/warm/tau:1").c_str(),
                                 adapter_warm_trajectory, name);
  benchmark::RegisterBenchmark("adapter-overhead/native", adapter_overhead, false);
  benchmark::RegisterBenchmark("adapter-overhead/adapted", adapter_overhead, true);
  return true;
}();

}  // namespace
