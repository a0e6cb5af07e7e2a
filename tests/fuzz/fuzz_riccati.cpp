// Fuzz entry point: the Riccati solvers' input path (see fuzz_entry_points.hpp).
//
// Byte layout (every field optional: missing bytes read as 0):
//   byte 0: n = 1 + b % 8;  byte 1: m = 1 + b % n
//   byte 2: flags; bit k set (k = 0 Q, 1 R, 2 F): that weight is built as
//           L L^T (+ I for R) from the next entries, so it passes the
//           symmetric-(semi)definite checks and the solvers themselves run;
//           clear: the raw entries (mostly rejected by validation, which is
//           the other path to exercise)
//   then the entries of A (n x n), B (n x m), Q (or L), R (or L), F (or L),
//   the horizon, a shift d, each decoded by next_double() below.
// Each solver solves the problem, then (same object: the warm-start and reuse
// paths) the same problem at half the horizon, then A + d I.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "solvers/riccati/finite_horizon/finite_horizon_riccati_solver.hpp"
#include "solvers/riccati/solver_registry.hpp"
#include "tests/fuzz/fuzz_entry_points.hpp"

namespace qsddre::fuzz {
namespace {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return position_ < size_ ? data_[position_++] : 0; }

  /// One tag byte: 0x00-0x7f a small exact value (t - 64) / 8 in [-8, 7.875];
  /// 0x80-0x8f a special (signed zero, tiny, huge, max, min, denormal, Inf,
  /// NaN, eps); otherwise the next 8 bytes as a raw IEEE double.
  double next_double() {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    static const double kSpecials[16] = {0.0,
                                         -0.0,
                                         1e-300,
                                         -1e-300,
                                         1e300,
                                         -1e300,
                                         std::numeric_limits<double>::max(),
                                         std::numeric_limits<double>::min(),
                                         std::numeric_limits<double>::denorm_min(),
                                         kInf,
                                         -kInf,
                                         std::numeric_limits<double>::quiet_NaN(),
                                         std::numeric_limits<double>::epsilon(),
                                         1e8,
                                         -1e8,
                                         1e-8};
    const std::uint8_t tag = byte();
    if (tag < 0x80) return (static_cast<int>(tag) - 64) / 8.0;
    if (tag < 0x90) return kSpecials[tag - 0x80];
    std::uint8_t raw[8] = {};
    for (auto& b : raw) b = byte();
    double value;
    std::memcpy(&value, raw, sizeof value);
    return value;
  }

  Eigen::MatrixXd matrix(Eigen::Index rows, Eigen::Index cols) {
    Eigen::MatrixXd m(rows, cols);
    for (Eigen::Index c = 0; c < cols; ++c)
      for (Eigen::Index r = 0; r < rows; ++r) m(r, c) = next_double();
    return m;
  }

  /// L L^T (+ shift I): symmetric PSD by construction (up to rounding and overflow).
  Eigen::MatrixXd weight(Eigen::Index size, bool constructed, double shift) {
    const Eigen::MatrixXd raw = matrix(size, size);
    if (!constructed) return raw;
    Eigen::MatrixXd w = raw * raw.transpose();
    w.diagonal().array() += shift;
    return 0.5 * (w + w.transpose());
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
};

riccati::RiccatiSolverOptions fuzz_options() {
  riccati::RiccatiSolverOptions o;
  // One input must stay fast (libFuzzer's hang detector is per input; every
  // solve of every solver counts): the backward-* solvers stop with
  // IntegratorFailure past 200 steps, and backward-rk4 steps up to 50 ms, so
  // horizons up to ~10 s are integrated; state-transition-stepped stops with
  // NotConverged past 2000 sub-intervals (1e7 by default: ~30 s under ASan).
  o.backward.max_integration_steps = 200;
  o.backward.max_step_s = 5e-2;
  o.stepped.max_subintervals = 2000;
  return o;
}

/// QSDDRE_FUZZ_SKIP_SOLVERS=a,b: solvers left out (to fuzz the others past a
/// known finding that awaits its fix; see tests/fuzz/known/README.md).
std::set<std::string> skipped_solvers() {
  std::set<std::string> out;
  const char* list = std::getenv("QSDDRE_FUZZ_SKIP_SOLVERS");
  std::stringstream in(list ? list : "");
  for (std::string name; std::getline(in, name, ',');)
    if (!name.empty()) out.insert(name);
  return out;
}

}  // namespace

int fuzz_riccati(const std::uint8_t* data, std::size_t size) {
  ByteReader in(data, size);
  const Eigen::Index n = 1 + in.byte() % 8;
  const Eigen::Index m = 1 + in.byte() % n;
  const std::uint8_t flags = in.byte();
  riccati::DynamicProblem problem;
  problem.A = in.matrix(n, n);
  problem.B = in.matrix(n, m);
  problem.Q = in.weight(n, flags & 1, 0.0);
  problem.R = in.weight(m, flags & 2, 1.0);
  problem.F = in.weight(n, flags & 4, 0.0);
  const double horizon_s = in.next_double();
  riccati::DynamicProblem shifted = problem;
  shifted.A.diagonal().array() += in.next_double();

  static const riccati::RiccatiSolverOptions options = fuzz_options();
  auto& registry = riccati::riccati_solver_registry();
  static const std::set<std::string> skipped = skipped_solvers();
  for (const auto& name : registry.names()) {
    if (skipped.count(name) != 0) continue;
    const auto solver = registry.create<riccati::DynamicRiccatiSolver>(name, options);
    const std::string what = name + ": success status carries a finite n x n K";
    for (const auto& [p, tau] :
         {std::pair{&problem, horizon_s}, std::pair{&problem, 0.5 * horizon_s}, std::pair{&shifted, horizon_s}}) {
      const auto result = solver->solve(*p, tau);
      if (!result.ok()) {
        fuzz_require(!result.message.empty(), "a failure status carries a message");
        continue;
      }
      fuzz_require(result.K.rows() == n && result.K.cols() == n && result.K.allFinite(), what.c_str());
    }
  }
  return 0;
}

}  // namespace qsddre::fuzz
