#pragma once
// One Eigen-aware assertion: sizes first, then the relative Frobenius error
// ||actual - expected||_F / max(||expected||_F, floor); on failure, prints both
// matrices and their difference.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <sstream>

namespace qsddre::testing {

template <class A, class B>
::testing::AssertionResult matrices_near(const Eigen::MatrixBase<A>& actual, const Eigen::MatrixBase<B>& expected,
                                         double relative_tolerance, double floor = 1.0) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "size " << actual.rows() << "x" << actual.cols() << " vs expected "
                                         << expected.rows() << "x" << expected.cols();
  }
  if (!actual.allFinite()) return ::testing::AssertionFailure() << "actual has non-finite entries:\n" << actual;
  const double error = (actual - expected).norm() / std::max(expected.norm(), floor);
  if (error <= relative_tolerance) return ::testing::AssertionSuccess();
  Eigen::IOFormat fmt(Eigen::FullPrecision);
  std::ostringstream os;
  os << "relative error " << error << " > " << relative_tolerance << "\nactual:\n"
     << actual.format(fmt) << "\nexpected:\n"
     << expected.format(fmt) << "\ndifference:\n"
     << (actual - expected).format(fmt);
  return ::testing::AssertionFailure() << os.str();
}

}  // namespace qsddre::testing

#define EXPECT_MATRIX_NEAR(actual, expected, tol) \
  EXPECT_TRUE(::qsddre::testing::matrices_near((actual), (expected), (tol)))
