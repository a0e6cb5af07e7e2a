#pragma once
// One row of the CAREX table: the CARE driver (care_driver.hpp) on a CAREX
// example against SLICOT's SB02MD (Hamiltonian Schur) and SB02OD (extended
// pencil), all measured against a reference the code under test did not
// produce: the collection's analytic X, or else the binary128-refined
// reference (care_reference.hpp) started from the candidate root with the
// smallest binary128 residual. SLICOT's SB02QD evaluated on our root gives
// its own condition and FERR estimates for the same root. Errors are
// max-entry relative, max|X - X_ref| / max|X_ref|, the quantity FERR bounds.
// Test-and-experiment-only.

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "solvers/riccati/care/care_driver.hpp"
#include "tests/common/care_reference.hpp"
#include "tests/common/carex_collection.hpp"
#include "tests/common/slicot.hpp"
#include "tests/common/slicot_care.hpp"

namespace qsddre::testing {

struct CarexRow {
  std::string id;
  Eigen::Index n = 0, m = 0;
  std::string reference = "none";  ///< analytic | refined | none
  double reference_steps = 0;
  std::string status, method, message;
  double our_error = std::numeric_limits<double>::quiet_NaN();
  double ferr = std::numeric_limits<double>::quiet_NaN();
  double condition = std::numeric_limits<double>::quiet_NaN();
  double residual = std::numeric_limits<double>::quiet_NaN();
  double slicot_ferr = std::numeric_limits<double>::quiet_NaN();       ///< SB02QD on our root
  double slicot_condition = std::numeric_limits<double>::quiet_NaN();  ///< 1 / SB02QD's RCOND on our root
  double sb02md_error = std::numeric_limits<double>::quiet_NaN();      ///< NaN when SB02MD failed (info != 0)
  double sb02od_error = std::numeric_limits<double>::quiet_NaN();
  int sb02md_info = 0, sb02od_info = 0;
  bool ok = false;
  Eigen::MatrixXd X_ref;  ///< the reference root (empty: none)
  [[nodiscard]] double best_peer_error() const {
    double best = std::numeric_limits<double>::infinity();
    for (double e : {sb02md_error, sb02od_error})
      if (e == e) best = std::min(best, e);
    return best;
  }
};

inline double max_relative_error(const Eigen::MatrixXd& X, const Eigen::MatrixXd& X_ref) {
  if (X.size() == 0 || !X.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  return (X - X_ref).cwiseAbs().maxCoeff() / X_ref.cwiseAbs().maxCoeff();
}

inline CarexRow evaluate_carex(const CarexExample& c, const qsddre::riccati::CareDriverOptions& options = {}) {
  CarexRow row;
  row.id = c.id;
  row.n = c.A.rows();
  row.m = c.B.cols();
  qsddre::riccati::CareDriver driver;
  const qsddre::riccati::CareSolution ours = driver.solve(c.A, c.B, c.Q, c.R, options);
  row.status = std::string(qsddre::riccati::to_string(ours.report.status));
  row.method = std::string(qsddre::riccati::to_string(ours.method));
  row.message = ours.report.message;
  row.ok = ours.ok();
  row.ferr = ours.forward_error_bound();
  row.condition = ours.condition_number();
  row.residual = ours.report.relative_residual;
  // Peers.
  const Eigen::MatrixXd S = c.B * c.R.lu().solve(c.B.transpose());
  const SlicotResult md = slicot_care(c.A, S, c.Q, true);
  row.sb02md_info = md.info;
  const Sb02odResult od = slicot_sb02od(c.A, c.B, c.Q, c.R, true);
  row.sb02od_info = od.info;
  if (ours.has_root()) {
    const Sb02qdResult qd = slicot_sb02qd(c.A, S, c.Q, ours.X);
    if (qd.info == 0) {
      row.slicot_ferr = qd.ferr;
      row.slicot_condition = 1.0 / qd.rcond;
    }
  }
  // Reference.
  Eigen::MatrixXd X_ref;
  if (c.X_exact.size() > 0) {
    X_ref = c.X_exact;
    row.reference = "analytic";
  } else {
    std::vector<Eigen::MatrixXd> candidates;
    if (ours.has_root() && ours.X.allFinite()) candidates.push_back(ours.X);
    if (md.info == 0 && md.X.allFinite()) candidates.push_back(md.X);
    if (od.info == 0 && od.X.allFinite()) candidates.push_back(od.X);
    double best_residual = std::numeric_limits<double>::infinity();
    const Eigen::MatrixXd* start = nullptr;
    for (const auto& X : candidates) {
      const double r = quad_care_residual(c.A, c.B, c.Q, c.R, X).norm();
      if (r < best_residual) {
        best_residual = r;
        start = &X;
      }
    }
    if (start != nullptr) {
      const CareReference ref = refine_care_reference(c.A, c.B, c.Q, c.R, *start);
      if (ref.converged) {
        X_ref = ref.X;
        row.reference = "refined";
        row.reference_steps = ref.steps;
      }
    }
  }
  if (X_ref.size() == 0) return row;
  row.X_ref = X_ref;
  if (ours.has_root()) row.our_error = max_relative_error(ours.X, X_ref);
  if (md.info == 0) row.sb02md_error = max_relative_error(md.X, X_ref);
  if (od.info == 0) row.sb02od_error = max_relative_error(od.X, X_ref);
  return row;
}

}  // namespace qsddre::testing
