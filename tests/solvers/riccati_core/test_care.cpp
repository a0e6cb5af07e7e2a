// CARE (Schur, Newton–Kleinman, sign function) against the CAREX benchmark collection as
// SciPy's test suite runs it, both spellings of the negative root, and every
// failure status the CARE produces.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <utility>
#include <vector>

#include "solvers/riccati/care/care_solver.hpp"
#include "solvers/riccati/care/sign_function_care.hpp"
#include "tests/common/eigen_matchers.hpp"
#include "tests/common/quadrotor_problems.hpp"

namespace {

using Eigen::MatrixXd;
using qsddre::riccati::Balancing;
using qsddre::riccati::CareOptions;
using qsddre::riccati::CareSolver;
using qsddre::riccati::RiccatiStatus;
using qsddre::riccati::RootSign;

struct CarexCase {
  const char* name;
  MatrixXd A, B, Q, R;
  int scipy_min_decimal;  ///< SciPy's demanded decimals of |residual| entries; -1 = SciPy marks it failing
};

// gtest prints a failing parameter with this instead of its bytes.
void PrintTo(const CarexCase& c, std::ostream* os) {
  *os << c.name;
}

MatrixXd diag(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v(i++) = x;
  return v.asDiagonal();
}
MatrixXd mat(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> row_major) {
  MatrixXd m(rows, cols);
  auto it = row_major.begin();
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = *it++;
  return m;
}

// ---- The CAREX cases SciPy loads from .npz files ------------------------
// Built as SLICOT's CAREX generator BB01AD builds them with its default
// parameters (Abels & Benner, CAREX 2.0, SLICOT Working Note 1999-14: the
// numbering there is 1.6, 3.1, 4.2, 4.3, 4.4); each construction reproduces
// SciPy's carex_N_data.npz to rounding (compared when these were written:
// exactly, or to <= 1e-14 relative per entry where SciPy's data hold
// computed inverses).

// Davison/Gesing 1978, J-100 jet engine: n = 30, m = 3, Q = C^T C with 5 outputs.
CarexCase carex6_jet_engine() {
  MatrixXd A = MatrixXd::Zero(30, 30);
  // clang-format off
  A.topLeftCorner(16, 21) = mat(16, 21, {
      -4.328, 0.1714, 5.376, 401.6, -724.6, -1.933, 1.02, -0.982, 0.999, 1.521, -4.062, 9.567, 10.08, -0.6017, -0.1312,
      0.09602, -0.0457, -451.6, 0, 0, -105.8,
      -0.4402, -5.643, 127.5, -233.5, -434.3, 26.59, 2.04, -2.592, 11.32, 10.9, -4.071, -0.05739, -0.6063, -0.07488,
      -0.5936, -0.09602, 0.1114, -546.1, 0, 0, -6.575,
      1.038, 6.073, -165, -4.483, 1049, -82.45, -5.314, 5.097, -0.009389, 0.1352, 5.638, 0.02246, 0.1797, 0.02407, 1.1,
      0.02743, 0.2153, 1362, 0, 0, 13.46,
      0.5304, -0.1086, 131.3, -578.3, 102, -9.24, -1.146, -2.408, -3.081, -4.529, 5.707, -0.2346, -2.111, -0.246,
      -0.4686, -0.3223, 0.3262, 208, 0, 0, -2.888,
      0.008476, -0.01563, 0.05602, 1.573, -10.05, 0.1952, -0.008804, -0.0211, 0.00209, -0.05256, -0.04077, -0.009182,
      -0.05178, 0.03425, 0.004995, -0.01256, 0.009948, -98.39, 0, 0, 0.5069,
      0.835, -0.01249, -0.03567, -0.6074, 37.65, -19.79, -0.1813, -0.02952, -0.01953, -0.1622, -0.006439, -0.02346,
      -0.2201, -0.02514, -0.003749, -0.03351, 0.02728, 71.62, 0, 0, 9.608,
      0.6768, -0.01264, -0.09683, -0.3567, 80.24, -0.08239, -20.47, -0.03928, 0.01878, -0.2129, -0.009337, -0.03144,
      -0.2919, -0.0337, 0.08873, -0.04458, 0.01716, 71.71, 0, 0, 8.571,
      -0.09696, 0.8666, 16.87, 1.051, -102.3, 29.66, 0.5943, -19.97, 0.02253, 0.1701, 0.008371, 0.02645, 0.256,
      0.02835, -0.03749, 0.03635, -0.07741, -141.2, 0, 0, -0.8215,
      -0.008785, -0.01636, 0.1847, 0.2169, -8.42, 0.7003, 0.05666, 6.623, -49.99, 0.0676, 39.46, 0.004991, 0.08983,
      0.005349, 0, 0.01372, 0.03855, -7.71, 0, 0, -0.04371,
      -0.0001298, -0.000243, 0.002718, 0.003214, -0.1246, 0.01037, 0.0008395, 0.09812, -0.6666, -0.6657, 0.5847,
      6.654e-5, 0.001347, 7.131e-5, 0, 0.0002057, 0.0005707, -0.1144, 0, 0, -0.0006359,
      -1.207, -6.717, 26.26, 12.49, -1269, 103, 7.48, 36.84, 0.2854, 2.332, -47.65, 0.3406, 3.065, 0.3624, -0.4343,
      0.4681, 5.727, -1745, 0, 0, -8.94,
      -0.0273, -0.4539, -52.72, 198.8, -28.09, 2.243, 0.1794, 9.75, -9.627, -9.557, 38.48, -50.01, 0.1011, 0.01203,
      -0.04686, 0.01715, 0.1392, -24.3, 0, 0, -0.2736,
      -0.001206, -0.02017, -2.343, 8.835, -1.248, 0.09975, 0.008059, 0.4333, -0.4278, -0.4245, 1.71, -2, -1.996,
      0.0005349, -0.001999, 0.0007544, 0.006172, -1.082, 0, 0, -0.01183,
      -0.1613, -0.2469, -24.05, 23.38, 148.3, 1.638, 0.1385, 4.488, -4.414, -4.354, 17.66, -3.113, -3.018, -19.77,
      -0.04999, 0.01509, 0.06777, 16.6, 0, 0, 0.398,
      -0.01244, 0.0302, -0.1198, -0.04821, 5.575, -0.4525, 19.81, 0.1249, -0.001127, -0.00676, 0.01835, -0.0009981,
      -0.01347, -0.00107, -20, -0.002057, 0.00188, 9.147, 0, 0, -0.8241,
      -1.653, 1.831, -3.822, 113.4, 341.4, -27.34, -2.04, -0.6166, 0.5004, -0.1437, -2.416, -0.1073, -1.078, 30.53,
      19.89, -50.16, 0.1677, 435.8, 0, 0, -59.94});
  A(16, 17) = 1;
  A(17, 16) = -500; A(17, 17) = -60;
  A(18, 19) = 1;
  A(19, 20) = 1;
  A(20, 18) = -3600; A(20, 19) = -708; A(20, 20) = -106.72;
  A(21, 22) = 1;
  A(22, 23) = 1;
  A(23, 21) = -12000; A(23, 22) = -5240; A(23, 23) = -150;
  A(24, 0) = 33.3; A(24, 24) = -33.3;
  A(25, 1) = 20; A(25, 25) = -20;
  A(26, 2) = 20; A(26, 26) = -20;
  A(27, 4) = 20; A(27, 27) = -20;
  A(28, 11) = 0.645; A(28, 12) = 0.645; A(28, 29) = 1;
  A(29, 11) = -0.894; A(29, 12) = -0.894; A(29, 28) = -0.306; A(29, 29) = -1.86;
  MatrixXd B = MatrixXd::Zero(30, 3);
  B(17, 0) = 500;
  B(20, 1) = 3600;
  B(23, 2) = 12000;
  MatrixXd C = MatrixXd::Zero(5, 30);
  C.leftCols(22) = mat(5, 22, {
      0.4865, -0.6741, 5.392, 95.42, 24.03, 10.52, 0.819, -0.4492, 0.5195, 0.8437, -1.863, 0.05709, 0.4815, 3.428,
      2.161, 0.07681, -0.06777, 0, -420.5, 0, 0, 32.97,
      0.01383, 2.789e-6, 0, 0, -0.01081, -5.545e-5, 4.722e-5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0.0001282, 0, 0.3353, 0, 0,
      0.6804,
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
      7.418e-5, 5.496e-6, 4.79e-6, 0.0001478, -0.01504, -6.503e-5, 8.82e-5, 4.999e-6, 3.434e-6, 2.727e-5, 1.128e-6,
      4.002e-6, 3.673e-5, 4.29e-6, -4.958e-6, 5.609e-6, 1.03e-6, 0, -0.01193, 0, 0, -0.005806,
      1.538e-5, 0.0001201, -0.002579, -0.0001609, 0.01618, -0.001071, -9.561e-5, -5.503e-6, -3.732e-6, -2.996e-5,
      -1.234e-6, -4.38e-6, -4.024e-5, -4.721e-6, 5.324e-6, -6.103e-6, 8.109e-6, 0, 0.02328, 0, 0, 0.0001178});
  // clang-format on
  return {"carex6", A, B, C.transpose() * C, MatrixXd::Identity(3, 3), 6};
}

// Laub 1979 Ex. 4, a string of l = 20 high-speed vehicles: n = 2l - 1 = 39,
// m = l, Q = 10 C^T C with C picking the l - 1 distances.
CarexCase carex15_vehicle_string() {
  const int vehicles = 20, n = 2 * vehicles - 1;
  MatrixXd A = MatrixXd::Zero(n, n), B = MatrixXd::Zero(n, vehicles), C = MatrixXd::Zero(vehicles - 1, n);
  for (int i = 0; i < n; ++i) {
    if (i % 2 == 0) {  // a velocity
      A(i, i) = -1;
      B(i, i / 2) = 1;
    } else {  // the distance between vehicles (i - 1) / 2 and (i + 1) / 2
      A(i, i - 1) = 1;
      A(i, i + 1) = -1;
      C(i / 2, i) = 1;
    }
  }
  return {"carex15", A, B, 10.0 * C.transpose() * C, MatrixXd::Identity(vehicles, vehicles), 13};
}

// Integral over [lo, hi] of the finite-element hat function centred at i h (support [(i-1) h, (i+1) h]).
double hat_integral(int i, double h, double lo, double hi) {
  const auto rising = [&](double a, double b) { return (b * b - a * a) / (2 * h) - (i - 1) * (b - a); };
  const auto falling = [&](double a, double b) { return (i + 1) * (b - a) - (b * b - a * a) / (2 * h); };
  double integral = 0;
  if (const double a = std::max(lo, (i - 1) * h), b = std::min(hi, i * h); a < b) integral += rising(a, b);
  if (const double a = std::max(lo, i * h), b = std::min(hi, (i + 1) * h); a < b) integral += falling(a, b);
  return integral;
}

// Rosen/Wang 1992, LQ control of 1-D heat flow, linear finite elements on
// N = 100 interior nodes: A = M^-1 K (mass M, stiffness K for conductivity
// 0.01), B = M^-1 b, Q = c c^T, input and output both on [0.2, 0.3].
CarexCase carex18_heat_flow() {
  const int nodes = 100;
  const double h = 1.0 / (nodes + 1), conductivity = 0.01;
  MatrixXd mass = MatrixXd::Zero(nodes, nodes), stiffness = MatrixXd::Zero(nodes, nodes);
  Eigen::VectorXd b(nodes);
  for (int i = 0; i < nodes; ++i) {
    mass(i, i) = 4 * h / 6;
    stiffness(i, i) = -2 * conductivity / h;
    if (i + 1 < nodes) {
      mass(i, i + 1) = mass(i + 1, i) = h / 6;
      stiffness(i, i + 1) = stiffness(i + 1, i) = conductivity / h;
    }
    b(i) = hat_integral(i + 1, h, 0.2, 0.3);
  }
  const Eigen::VectorXd c = b;  // the output is measured on the input's interval
  const Eigen::LLT<MatrixXd> mass_factor(mass);
  return {"carex18", mass_factor.solve(stiffness), mass_factor.solve(b), c * c.transpose(), mat(1, 1, {1}), 12};
}

// Hench et al. 1995, l = 30 coupled masses (mass 4, damping 4, spring 1):
// n = 2l = 60, forces on the first and the last mass, Q = I, R = I.
CarexCase carex19_coupled_springs() {
  const int masses = 30, n = 2 * masses;
  const double mass = 4, damping = 4, spring = 1, k = spring / mass;
  MatrixXd A = MatrixXd::Zero(n, n), B = MatrixXd::Zero(n, 2);
  A.topRightCorner(masses, masses).setIdentity();
  A.bottomRightCorner(masses, masses).diagonal().setConstant(-damping / mass);
  A(masses, 0) = -k;
  A(masses, 1) = k;
  A(n - 1, masses - 2) = k;
  A(n - 1, masses - 1) = -k;
  for (int i = 1; i + 1 < masses; ++i) {
    A(masses + i, i - 1) = k;
    A(masses + i, i) = -2 * k;
    A(masses + i, i + 1) = k;
  }
  B(masses, 0) = 1 / mass;
  B(n - 1, 1) = -1 / mass;
  return {"carex19", A, B, MatrixXd::Identity(n, n), MatrixXd::Identity(2, 2), -1};
}

// Lang/Penzl 1994, rotating axle (BB01404.dat): l = 211 disks, n = 2l - 1 = 421, m = p = l.
// The data file holds mu and delta (l values each), then gamma and kappa (l - 1 each).
// clang-format off
const std::array<double, 211> kAxleMu = {
      2.955, 3.522, 0.571, 0.5748, 3.526, 4.687, 10.93, 29.28, 40.6, 63.2, 162.5, 148.2, 109.5, 151.5, 136.6, 93.21,
      136, 213.9, 135.9, 62.02, 135.9, 213.9, 136, 93.21, 136.6, 151.5, 109.5, 148.2, 162.5, 63.2, 40.6, 29.28, 14.93,
      13.9, 16.31, 8.175, 13.92, 66.29, 93.49, 56.39, 86.55, 142.5, 142.5, 142.5, 128.7, 1355, 1545, 1133, 1145, 808.5,
      702.3, 1161, 1735, 1081, 1079, 1733, 1161, 702.3, 808.5, 1145, 1133, 1545, 1355, 129.3, 143.3, 142.9, 142.9,
      91.94, 20.53, 15.44, 51.35, 77.03, 56.39, 86.55, 142.5, 142.5, 142.5, 128.7, 1355, 1545, 1133, 1145, 808.5,
      702.3, 1161, 1735, 1081, 1079, 1733, 1161, 702.3, 808.5, 1145, 1133, 1545, 1355, 129.3, 143.3, 142.9, 142.9,
      91.94, 20.53, 15.44, 51.35, 77.03, 56.39, 86.55, 142.5, 142.5, 142.5, 128.7, 1355, 1545, 1133, 1145, 808.5,
      702.3, 1161, 1735, 1081, 1079, 1733, 1080, 621.4, 808.5, 1145, 1133, 1545, 1355, 129.3, 143.3, 142.9, 142.9,
      91.94, 20.53, 15.44, 51.35, 77.03, 53.43, 28.93, 28.7, 12.17, 10.49, 20.91, 14.17, 18.1, 193.4, 358, 365.5, 215,
      57.92, 58.83, 58.71, 522.4, 1111, 1236, 1236, 1236, 1236, 1236, 1236, 1236, 1236, 1236, 1111, 531.1, 75.98,
      52.15, 78.27, 73.89, 13.49, 23.64, 19.96, 15.25, 25.6, 20.25, 17.6, 14.67, 13.86, 16.42, 10.73, 195.4, 195.1,
      4.505, 4.505, 201.5, 201.8, 10.77, 22.21, 20.81, 9.892, 5.976, 22.66, 47.66, 58.4, 58.4, 58.4, 46.45, 18.09,
      2.701, 2.663, 1.183, 0.3758, 0.3789, 1.091, 2.854, 2.689, 1.102, 3.91, 6.718, 3.359};
const std::array<double, 211> kAxleDelta = {
      192.38, 36.315, 47.517, 163.35, 151.09, 43.267, 189.37, 37.326, 17.896, 174.13, 6.766, 152.01, 196.13, 167.1,
      48.82, 195.4, 192.85, 46.122, 26.812, 151.25, 6.8707, 22.951, 167.95, 182.93, 172.76, 14.878, 49.082, 188.01,
      189.19, 185.91, 167.66, 15.213, 35.992, 180.5, 160.6, 8.4097, 12.996, 161.7, 188.51, 175.33, 27.095, 185.18,
      192.39, 11.417, 35.198, 6.6343, 198.85, 33.45, 26.675, 43.575, 167.47, 198.31, 26.289, 166.67, 170.21, 153.72,
      9.0594, 170.2, 179.37, 25.006, 41.631, 170.3, 166.82, 191.83, 190.64, 23.481, 178.17, 197.02, 193.35, 0.1892,
      30.443, 30.077, 35.862, 19.506, 198.47, 15.119, 182.39, 46.14, 155.4, 185.06, 177.53, 186.12, 174.12, 197.33,
      26.134, 9.9049, 12.642, 183.29, 24.384, 178.4, 25.351, 191.18, 179.83, 197.18, 17.521, 161.72, 152.84, 166.81,
      158.63, 163.05, 158.17, 21.338, 178.23, 164.06, 5.4544, 4.5576, 0.06237, 4.3802, 31.098, 172.49, 28.568, 6.6547,
      5.8487, 13.915, 180.36, 168.1, 153.1, 41.672, 27.644, 17.064, 166.78, 198.01, 15.956, 42.715, 154, 10.345,
      3.8248, 43.148, 190.73, 32.006, 8.3148, 176.62, 6.4585, 28.963, 185.43, 42.003, 194.18, 4.222, 42.741, 151.59,
      176.58, 197.38, 23.626, 155.92, 45.147, 8.0555, 26.912, 152.29, 186.45, 13.804, 180.03, 47.601, 0.7965, 4.4751,
      47.443, 162.74, 12.855, 168.73, 198.93, 155.87, 161.37, 189.96, 47.426, 27.964, 182.97, 39.547, 10.834, 183.5,
      49.398, 36.386, 7.3201, 170.57, 6.3739, 4.0509, 150.37, 168.99, 192.44, 39.725, 20.234, 45.742, 13.059, 41.785,
      168.69, 174.63, 12.709, 42.516, 34.237, 155.19, 192.22, 187.93, 167.93, 194.64, 160.68, 37.76, 24.005, 11.795,
      31.123, 173.77, 0.1556, 167.82, 199.81, 166.26, 156.6, 45.001, 12.195, 151.92, 197.7, 194.7, 32.964, 196.21,
      157.96};
const std::array<double, 210> kAxleGamma = {
      1.1174, 2.6801, 2.7096, 1.235, 2.947, 2.623, 2.7711, 1.2201, 2.5364, 2.9768, 2.9783, 2.7861, 2.5543, 2.8597,
      1.45, 1.0907, 1.3592, 2.997, 1.4492, 1.1918, 2.8851, 2.5735, 2.7799, 1.097, 1.2393, 1.2415, 1.3658, 2.5831,
      2.7609, 1.0859, 1.127, 1.2696, 2.8901, 2.6439, 1.0347, 1.4846, 1.1322, 1.0912, 1.2275, 2.7355, 2.8856, 2.8081,
      1.1063, 2.8387, 1.3266, 1.2365, 2.9889, 2.9255, 2.6296, 1.4455, 1.2367, 1.0633, 2.8015, 2.6669, 2.968, 2.8141,
      2.9371, 1.0517, 2.6601, 2.7449, 1.0258, 1.4307, 2.9317, 1.1359, 1.3285, 2.8134, 1.304, 1.3049, 2.629, 2.8316,
      2.9673, 1.2211, 2.5416, 1.0901, 2.6388, 1.456, 1.3363, 1.0081, 1.3459, 1.0743, 1.0016, 1.3541, 2.966, 1.3737,
      1.2595, 2.7387, 2.8745, 1.4971, 2.8246, 1.1113, 2.6093, 1.4248, 2.714, 1.0152, 1.1875, 2.7333, 2.5131, 2.9279,
      1.2667, 1.0718, 2.7685, 1.4374, 1.1874, 1.4937, 1.4818, 1.382, 2.9445, 2.6594, 1.3545, 1.4864, 1.4257, 2.7693,
      2.9487, 2.6158, 2.7605, 1.3918, 2.8155, 1.0879, 2.7937, 1.1873, 2.7189, 2.9178, 1.2006, 2.9836, 1.0986, 1.013,
      1.4041, 1.3504, 1.2546, 1.485, 2.7999, 2.7611, 2.813, 1.3885, 1.4319, 1.3827, 2.8198, 1.0304, 2.9609, 2.9144,
      1.3731, 1.3285, 1.0274, 2.7656, 2.8193, 2.9153, 1.2339, 2.5363, 1.0626, 2.7146, 2.9224, 2.6348, 2.5823, 1.4515,
      2.7762, 1.02, 1.2205, 2.6964, 1.1805, 1.1392, 1.3832, 1.0066, 2.7906, 2.8989, 1.4231, 1.1972, 1.3212, 2.6349,
      1.4823, 1.4615, 2.9703, 2.7019, 1.3364, 1.3257, 1.2995, 1.2982, 2.5427, 2.7056, 2.9918, 2.5784, 1.2453, 1.1891,
      2.566, 1.3947, 1.3114, 1.4196, 2.5289, 1.44, 2.6184, 2.5096, 1.0799, 1.0875, 2.5014, 1.2124, 2.9088, 1.3743,
      1.3992, 2.6545, 2.8616, 2.7189, 1.1648, 2.9727, 2.7438, 2.9488, 1.414, 1.1471, 1.0455, 1.4344, 2.9155, 1.1845};
const std::array<double, 210> kAxleKappa = {
      3.823e9, 5.055e8, 7.532e10, 5.001e8, 1.888e9, 1.096e9, 6.473e9, 7.684e9, 7.412e9, 2.143e10, 2.133e10, 4.064e10,
      3.801e10, 2.331e10, 3.755e10, 5.683e10, 2.17e10, 2.148e10, 2.778e10, 2.778e10, 2.148e10, 2.17e10, 5.683e10,
      3.755e10, 2.331e10, 3.801e10, 4.064e10, 2.133e10, 2.143e10, 7.412e9, 7.684e9, 1.603e10, 2.938e10, 3.427e9,
      3.472e9, 7.493e11, 2.061e9, 1.08e10, 7.784e9, 2.463e9, 1.004e10, 1.074e10, 1.127e10, 1.127e10, 7.409e10,
      8.043e10, 4.456e10, 1.591e11, 1.159e11, 2.26e11, 2.805e11, 9.08e10, 1.32e11, 6.213e10, 1.32e11, 9.08e10,
      2.805e11, 2.26e11, 1.159e11, 1.591e11, 4.456e10, 8.043e10, 7.409e10, 1.117e10, 1.123e10, 1.071e10, 1.001e10,
      1.39e9, 7.493e11, 1.85e9, 1.076e10, 7.784e9, 2.463e9, 1.004e10, 1.074e10, 1.127e10, 1.127e10, 7.409e10, 8.043e10,
      4.456e10, 1.591e11, 1.159e11, 2.26e11, 2.805e11, 9.08e10, 1.32e11, 6.213e10, 1.32e11, 9.08e10, 2.805e11, 2.26e11,
      1.159e11, 1.591e11, 4.456e10, 8.043e10, 7.409e10, 1.117e10, 1.123e10, 1.071e10, 1.001e10, 1.39e9, 7.493e11,
      1.85e9, 1.076e10, 7.784e9, 2.463e9, 1.004e10, 1.074e10, 1.127e10, 1.127e10, 7.409e10, 8.043e10, 4.456e10,
      1.591e11, 1.159e11, 2.26e11, 2.805e11, 9.08e10, 1.32e11, 6.213e10, 1.32e11, 9.08e10, 5.921e11, 2.26e11, 1.159e11,
      1.591e11, 4.456e10, 8.043e10, 7.409e10, 1.117e10, 1.123e10, 1.071e10, 1.001e10, 1.39e9, 7.493e11, 1.85e9,
      1.076e10, 7.88e9, 2.334e9, 3.229e9, 2.378e9, 7.585e11, 2.758e9, 2.758e9, 1.027e10, 3.483e9, 8.69e9, 8.69e9,
      8.351e9, 1.854e10, 9.619e9, 9.619e9, 9.658e9, 1.379e11, 1.571e10, 1.571e10, 1.571e10, 1.571e10, 1.571e10,
      1.571e10, 1.571e10, 1.571e10, 1.571e10, 1.571e10, 1.379e11, 7.448e9, 7.448e9, 1.573e10, 9.695e9, 5.036e9,
      1.006e10, 1.413e9, 7.405e11, 1.851e9, 1.634e10, 1.72e10, 4.069e9, 4.716e9, 4.716e9, 4.22e9, 3.681e10, 5.454e9,
      3.681e10, 9.512e9, 3.681e10, 5.454e9, 3.681e10, 4.22e9, 3.027e9, 1.463e10, 5.849e9, 9.969e8, 1.797e9, 8.687e8,
      8.687e8, 8.687e8, 8.687e8, 1.372e9, 4.944e8, 5.378e8, 3.565e8, 5.25e8, 6.247e10, 5.206e8, 4.039e8, 1.187e9,
      3.091e8, 3.091e8, 2.387e8, 2.387e8};
// clang-format on

// BB01AD's construction of Example 4.4 from the four vectors, 0-based.
CarexCase carex20_rotating_axle() {
  const int l = 211, n = 2 * l - 1;
  const auto& mu = kAxleMu;
  const auto& delta = kAxleDelta;
  const auto& gamma = kAxleGamma;
  const auto& kappa = kAxleKappa;
  MatrixXd A = MatrixXd::Zero(n, n), B = MatrixXd::Zero(n, l), C = MatrixXd::Zero(l, n);
  Eigen::VectorXd w(l);
  for (int k = 1; k < l; ++k) A(l - 1 + k, k) = 1;
  A(0, 1) = -gamma[0] / mu[0];
  A(0, l) = -kappa[0] / mu[0];
  for (int k = 1; k < l; ++k) {
    for (const auto& [coefficient, column] : {std::pair{gamma[k - 1], k}, std::pair{kappa[k - 1], l + k - 1}}) {
      const double upper = coefficient / mu[k - 1], lower = coefficient / mu[k];
      if (k > 1) A(k - 1, column) = upper;
      A(k, column) = -(upper + lower);
      if (k + 1 < l) A(k + 1, column) = lower;
    }
  }
  double ratio = delta[0] / mu[0];
  A(0, 0) -= ratio;
  for (int k = 1; k < l; ++k) {
    const double previous = ratio;
    ratio = delta[k] / mu[k];
    const double difference = previous - ratio;
    A(k, 0) = -difference;
    A(k, k) -= ratio;
    for (int j = 1; j + 1 < k; ++j) A(k, j) = difference;
    if (k > 1) A(k, k - 1) += difference;
  }
  B(0, 0) = 1 / mu[0];
  for (int i = 0; i < l; ++i) {
    if (i > 0) B(i, i) = -1 / mu[i];
    if (i + 1 < l) B(i + 1, i) = 1 / mu[i];
  }
  C(0, 0) = 1;
  w(0) = 1;
  for (int k = 1; k < l; ++k) {
    C(k, k) = gamma[k - 1];
    C(k, l + k - 1) = kappa[k - 1];
    w(k) = 1 / (gamma[k - 1] * gamma[k - 1] + kappa[k - 1] * kappa[k - 1]);
  }
  return {"carex20", A, B, C.transpose() * w.asDiagonal() * C, MatrixXd::Identity(l, l), -1};
}

// scipy/linalg/tests/test_solvers.py, TestSolveContinuousAre: all twenty
// cases, with SciPy's min_decimal per case (-1 where SciPy xfails it).
// carex20 (n = 421) is instantiated separately below: it takes ~11 s here.
std::vector<CarexCase> carex_cases() {
  std::vector<CarexCase> c;
  c.push_back({"carex1", mat(2, 2, {0, 1, 0, 0}), mat(2, 1, {0, 1}), diag({1, 2}), mat(1, 1, {1}), 14});
  c.push_back(
      {"carex2", mat(2, 2, {4, 3, -4.5, -3.5}), mat(2, 1, {1, -1}), mat(2, 2, {9, 6, 6, 4}), mat(1, 1, {1}), 12});
  c.push_back({"carex3",
               mat(4, 4, {0, 1, 0, 0, 0, -1.89, 0.39, -5.53, 0, -0.034, -2.98, 2.43, 0.034, -0.0011, -0.99, -0.21}),
               mat(4, 2, {0, 0, 0.36, -1.6, -0.95, -0.032, 0.03, 0}),
               mat(4, 4,
                   {2.313, 2.727, 0.688, 0.023, 2.727, 4.271, 1.148, 0.323, 0.688, 1.148, 0.313, 0.102, 0.023, 0.323,
                    0.102, 0.083}),
               MatrixXd::Identity(2, 2), 13});
  {
    MatrixXd A = mat(8, 8, {-0.991, 0.529, 0, 0, 0, 0, 0, 0, 0.522, -1.051, 0.596, 0, 0, 0, 0, 0, 0, 0.522,
                            -1.118, 0.596, 0, 0, 0, 0, 0, 0, 0.522, -1.548, 0.718, 0, 0, 0, 0, 0, 0, 0.922,
                            -1.64,  0.799, 0, 0, 0, 0, 0, 0, 0.922, -1.721, 0.901, 0, 0, 0, 0, 0, 0, 0.922,
                            -1.823, 1.021, 0, 0, 0, 0, 0, 0, 0.922, -1.943});
    MatrixXd B =
        mat(2, 8,
            {3.84, 4.00, 37.60, 3.08, 2.36, 2.88, 3.08, 3.00, -2.88, -3.04, -2.80, -2.32, -3.32, -3.82, -4.12, -3.96})
            .transpose() *
        0.001;
    MatrixXd Q = mat(8, 8, {1.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.1, 0.0, 1.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0,
                            0.0, 0.0, 1.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0,
                            0.5, 0.1, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.1, 0.0, 0.0,
                            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1});
    c.push_back({"carex4", A, B, Q, MatrixXd::Identity(2, 2), 14});
  }
  c.push_back({"carex5",
               mat(9, 9, {-4.019, 5.120, 0.,     0.,      -2.082,  0.,       0.,       0.,      0.870,  -0.346,  0.986,
                          0.,     0.,    -2.340, 0.,      0.,      0.,       0.970,    -7.909,  15.407, -4.069,  0.,
                          -6.450, 0.,    0.,     0.,      2.680,   -21.816,  35.606,   -0.339,  -3.870, -17.800, 0.,
                          0.,     0.,    7.390,  -60.196, 98.188,  -7.907,   0.340,    -53.008, 0.,     0.,      0.,
                          20.400, 0,     0,      0,       0,       94.000,   -147.200, 0.,      53.200, 0.,      0,
                          0,      0,     0,      0,       94.000,  -147.200, 0,        0,       0,      0,       0,
                          0,      0,     12.800, 0.000,   -31.600, 0,        0,        0,       0,      0,       12.800,
                          0.000,  0.000, 18.800, -31.600}),
               mat(9, 3, {0.010, -0.011, -0.151, 0.003, -0.021, 0.000, 0.009, -0.059, 0.000,
                          0.024, -0.162, 0.000,  0.068, -0.445, 0.000, 0,     0,      0,
                          0,     0,      0,      0,     0,      0,     0,     0,      0}),
               MatrixXd::Identity(9, 9), MatrixXd::Identity(3, 3), 11});
  c.push_back(carex6_jet_engine());
  c.push_back({"carex7", diag({1, -2}), mat(2, 1, {1e-6, 0}), MatrixXd::Ones(2, 2), mat(1, 1, {1}), -1});
  c.push_back({"carex8", diag({-0.1, -0.02}), mat(2, 2, {0.100, 0.000, 0.001, 0.010}),
               mat(2, 2, {100, 1000, 1000, 10000}), MatrixXd::Ones(2, 2) + diag({1e-6, 0}), 5});
  c.push_back({"carex9", mat(2, 2, {0, 1e6, 0, 0}), mat(2, 1, {0, 1}), MatrixXd::Identity(2, 2), mat(1, 1, {1}), 7});
  c.push_back({"carex10", mat(2, 2, {1.0000001, 1, 1., 1.0000001}), MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2),
               MatrixXd::Identity(2, 2), 14});
  c.push_back(
      {"carex11", mat(2, 2, {3, 1, 4, 2}), mat(2, 1, {1, 1}), mat(2, 2, {-11, -5, -5, -2}), mat(1, 1, {1}), 14});
  {
    const MatrixXd W = mat(3, 3, {1, -2, -2, -2, 1, -2, -2, -2, 1});
    c.push_back({"carex12", mat(3, 3, {7e6, 2e6, 0, 2e6, 6e6, -2e6, 0, -2e6, 5e6}) / 3, MatrixXd::Identity(3, 3),
                 W * diag({1e-6, 1, 1e6}) * W / 9, MatrixXd::Identity(3, 3) * 1e6, -1});
  }
  c.push_back({"carex13", mat(4, 4, {0, 0.4, 0, 0, 0, 0, 0.345, 0, 0, -0.524e6, -0.465e6, 0.262e6, 0, 0, 0, -1e6}),
               mat(4, 1, {0, 0, 0, 1e6}), diag({1, 0, 1, 0}), mat(1, 1, {1}), 9});
  c.push_back({"carex14", mat(4, 4, {-1e-6, 1, 0, 0, -1, -1e-6, 0, 0, 0, 0, 1e-6, 1, 0, 0, -1, 1e-6}),
               MatrixXd::Ones(4, 1), MatrixXd::Ones(4, 4), mat(1, 1, {1}), 14});
  c.push_back(carex15_vehicle_string());
  {
    MatrixXd A = MatrixXd::Zero(64, 64);
    for (int i = 0; i < 64; ++i) {
      A(i, i) = -2;
      if (i > 0) A(i, i - 1) = 1;
      if (i < 63) A(i, i + 1) = 1;
    }
    A(0, 63) = 1;
    A(63, 0) = 1;
    c.push_back({"carex16", A, MatrixXd::Identity(64, 64), MatrixXd::Identity(64, 64), MatrixXd::Identity(64, 64), 14});
  }
  {
    MatrixXd A = MatrixXd::Zero(21, 21);
    for (int i = 0; i < 20; ++i) A(i, i + 1) = 1;
    MatrixXd B = MatrixXd::Zero(21, 1);
    B(20, 0) = 1;
    MatrixXd Q = MatrixXd::Zero(21, 21);
    Q(0, 0) = 1;
    c.push_back({"carex17", A, B, Q, mat(1, 1, {1}), -1});
  }
  c.push_back(carex18_heat_flow());
  c.push_back(carex19_coupled_springs());
  return c;
}

// Residual as SciPy computes it: X A + A^T X + Q - (X B) R^-1 (X B)^T.
MatrixXd scipy_residual(const CarexCase& c, const MatrixXd& X) {
  const MatrixXd XB = X * c.B;
  return X * c.A + c.A.transpose() * X + c.Q - XB * c.R.lu().solve(XB.transpose());
}

class Carex : public ::testing::TestWithParam<CarexCase> {};

TEST_P(Carex, ReachesScipyAccuracyOrReportsFailure) {
  const CarexCase& c = GetParam();
  const MatrixXd S = c.B * c.R.lu().solve(c.B.transpose());
  for (Balancing balancing : {Balancing::Off, Balancing::On}) {
    CareSolver care;
    CareOptions options;
    options.balancing = balancing;
    MatrixXd X = MatrixXd::Zero(c.A.rows(), c.A.rows());
    const auto report = care.solve_schur(c.A, S, c.Q, options, X);
    SCOPED_TRACE(std::string(c.name) + (balancing == Balancing::On ? " balanced" : " unbalanced") + ": " +
                 std::string(to_string(report.status)) + " " + report.message);
    // SciPy balances by default; its accuracy is demanded of our balanced solve.
    if (c.scipy_min_decimal >= 0 && balancing == Balancing::On) {
      ASSERT_TRUE(report.ok());
      // SciPy: assert_array_almost_equal(res, 0, decimal=d) <=> max |res_ij| < 1.5 * 10^-d
      EXPECT_LT(scipy_residual(c, X).cwiseAbs().maxCoeff(), 1.5 * std::pow(10.0, -c.scipy_min_decimal));
    }
    if (report.ok()) {
      // Whatever SciPy demands, a success must be a true stabilising solution:
      // an independent residual (SciPy's formula, not ours) small relative to
      // ||X|| (1e-8 = our own acceptance threshold) and a stable closed loop
      // (eigenvalues by Eigen, not the Schur form we used).
      EXPECT_LE(scipy_residual(c, X).norm() / std::max(X.norm(), c.Q.norm()), 1e-8);
      const Eigen::VectorXcd poles = (c.A - S * X).eigenvalues();
      EXPECT_LT(poles.real().maxCoeff(), 0.0);
      EXPECT_LE((X - X.transpose()).norm(), 0.0);  // symmetrised exactly
    } else {
      EXPECT_FALSE(report.message.empty());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ScipyCases, Carex, ::testing::ValuesIn(carex_cases()),
                         [](const auto& info) { return std::string(info.param.name); });
// carex20 (n = 421, SciPy xfails it) costs ~4 s per Schur solve and ~2 s for
// the sign method here, ~11 s for its two tests: disabled by default; run it with
// --gtest_also_run_disabled_tests --gtest_filter='*carex20*'.
INSTANTIATE_TEST_SUITE_P(DISABLED_ScipyLargeCases, Carex, ::testing::Values(carex20_rotating_axle()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Care, NewtonRefinementRescuesTheSchurRootOfCarex18) {
  // CAREX 18: ||X||_F ~ 7e-4 against ||A||_F ~ 6e3. The Schur root's residual
  // relative to ||X|| is ~1.2e-8, just above the 1e-8 check; one Newton step
  // in correction form brings it to rounding level.
  const CarexCase c = carex18_heat_flow();
  const MatrixXd S = c.B * c.R.lu().solve(c.B.transpose());
  CareSolver care;
  CareOptions unrefined;
  unrefined.max_refinement_steps = 0;
  MatrixXd X_schur(100, 100), X(100, 100);
  const auto refused = care.solve_schur(c.A, S, c.Q, unrefined, X_schur);
  ASSERT_EQ(refused.status, RiccatiStatus::InaccurateResult) << refused.message;
  EXPECT_GT(refused.relative_residual, 1e-8);
  const auto report = care.solve_schur(c.A, S, c.Q, {}, X);
  ASSERT_TRUE(report.ok()) << report.message;
  EXPECT_EQ(report.refinement_steps, 1);
  // Independent residual (SciPy's formula): 100x below the check (measured:
  // 7e-14). The step is a correction of the Schur root, smaller relative to X
  // than that root's relative residual (measured: 3e-10 against 1.2e-8), not a
  // jump to another root, which would move X by O(||X||).
  EXPECT_LE(scipy_residual(c, X).norm() / X.norm(), 1e-10);
  EXPECT_LE((X - X_schur).norm(), refused.relative_residual * X.norm());
  // A threshold no root can meet: refinement stops when the residual stops
  // falling and the refusal names both residuals.
  CareOptions impossible;
  impossible.max_relative_residual = 0.0;
  const auto still_refused = care.solve_schur(c.A, S, c.Q, impossible, X);
  EXPECT_EQ(still_refused.status, RiccatiStatus::InaccurateResult);
  EXPECT_NE(still_refused.message.find("Newton refinement steps"), std::string::npos) << still_refused.message;
}

TEST(Care, NegativeRootSpellingsAgree) {
  // AntiStabilizing root of (A) vs the paper's -K_n^+ (stabilising root of -A):
  // two different Schur selections on two different Hamiltonians.
  for (const auto& p : {qsddre::testing::to_dynamic(qsddre::testing::translation_problem()),
                        qsddre::testing::to_dynamic(qsddre::testing::orientation_hover()),
                        qsddre::testing::random_stabilizable_problem(12, 4, 7)}) {
    const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
    CareSolver care;
    CareOptions options;
    options.root = RootSign::AntiStabilizing;
    MatrixXd X_anti(p.A.rows(), p.A.rows()), X_paper(p.A.rows(), p.A.rows());
    ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, options, X_anti).ok());
    const auto paper = care.solve_negative_root_paper(p.A, S, p.Q, options, X_paper);
    ASSERT_TRUE(paper.ok()) << paper.message;
    // Both are backward stable (residuals ~1e-15) on balanced Hamiltonians;
    // the forward difference is bounded by cond(balanced CARE) * eps <~ 1e-13.
    EXPECT_MATRIX_NEAR(X_paper, X_anti, 1e-12);
    // K_ss^- is negative definite when (A, Q^1/2) is observable, and -A - S K_n stable
    const Eigen::VectorXcd poles = (p.A - S * X_anti).eigenvalues();
    EXPECT_GT(poles.real().minCoeff(), 0.0);
    EXPECT_LT(Eigen::SelfAdjointEigenSolver<MatrixXd>(X_anti).eigenvalues().maxCoeff(), 0.0);
  }
}

TEST(Care, NewtonFromNearbyStartMatchesSchurAndFallsBackFromBadStart) {
  const auto p = qsddre::testing::random_stabilizable_problem(6, 3, 11);
  const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
  for (RootSign root : {RootSign::Stabilizing, RootSign::AntiStabilizing}) {
    CareSolver care;
    CareOptions options;
    options.root = root;
    MatrixXd X_schur(6, 6), X_newton(6, 6);
    ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, options, X_schur).ok());
    const MatrixXd start = X_schur * 1.05;
    const auto newton = care.solve_newton(p.A, S, p.Q, start, options, X_newton);
    ASSERT_TRUE(newton.ok()) << newton.message;
    EXPECT_FALSE(newton.fell_back);
    EXPECT_GE(newton.iterations, 2);
    // Newton converges to the same root to rounding (step tolerance 1e-12, quadratic)
    EXPECT_MATRIX_NEAR(X_newton, X_schur, 1e-12);
    // A start with the wrong closed-loop sign (the other root) must fall back, not converge elsewhere.
    MatrixXd other(6, 6);
    CareOptions other_options = options;
    other_options.root = root == RootSign::Stabilizing ? RootSign::AntiStabilizing : RootSign::Stabilizing;
    ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, other_options, other).ok());
    const auto fallback = care.solve_newton(p.A, S, p.Q, other, options, X_newton);
    ASSERT_TRUE(fallback.ok());
    EXPECT_TRUE(fallback.fell_back);
    EXPECT_MATRIX_NEAR(X_newton, X_schur, 0.0);
  }
}

TEST(Care, ImaginaryAxisHamiltonianIsReportedWithTheEigenvalue) {
  // Undamped oscillator, no input, no weight: H = diag(A, -A^T), eigenvalues +-i (semisimple).
  const MatrixXd A = mat(2, 2, {0, 1, -1, 0});
  CareSolver care;
  MatrixXd X(2, 2);
  const auto report = care.solve_schur(A, MatrixXd::Zero(2, 2), MatrixXd::Zero(2, 2), {}, X);
  EXPECT_EQ(report.status, RiccatiStatus::HamiltonianImaginaryAxis);
  EXPECT_NE(report.message.find("Hamiltonian eigenvalue"), std::string::npos) << report.message;
  EXPECT_NE(report.message.find("imaginary axis"), std::string::npos) << report.message;
  // With Q = I the axis eigenvalues are defective and computed ~sqrt(eps) off the
  // axis; the selection then succeeds formally and the residual check must refuse it.
  const auto defective = care.solve_schur(A, MatrixXd::Zero(2, 2), MatrixXd::Identity(2, 2), {}, X);
  EXPECT_FALSE(defective.ok());
  EXPECT_FALSE(defective.message.empty());
}

TEST(Care, UnstabilisableModeGivesNoStabilizingSolution) {
  // x' = x with no input and no weight: the stable eigenvector of H is [0; 1], U11 = 0.
  CareSolver care;
  MatrixXd X(1, 1);
  const auto report = care.solve_schur(mat(1, 1, {1}), mat(1, 1, {0}), mat(1, 1, {0}), {}, X);
  EXPECT_EQ(report.status, RiccatiStatus::NoStabilizingSolution);
  EXPECT_NE(report.message.find("rcond(U11) = 0"), std::string::npos) << report.message;
  // Mirror image for the anti-stabilising root: x' = -x.
  CareOptions anti;
  anti.root = RootSign::AntiStabilizing;
  const auto mirrored = care.solve_schur(mat(1, 1, {-1}), mat(1, 1, {0}), mat(1, 1, {0}), anti, X);
  EXPECT_EQ(mirrored.status, RiccatiStatus::NoStabilizingSolution);
  EXPECT_NE(mirrored.message.find("anti-stable invariant subspace"), std::string::npos) << mirrored.message;
}

TEST(Care, InaccurateResultWhenResidualExceedsThreshold) {
  const auto p = qsddre::testing::random_stabilizable_problem(6, 2, 3);
  const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
  CareSolver care;
  CareOptions strict;
  strict.max_relative_residual = 0.0;  // no computed root has a residual of exactly 0 here
  MatrixXd X(6, 6);
  const auto report = care.solve_schur(p.A, S, p.Q, strict, X);
  EXPECT_EQ(report.status, RiccatiStatus::InaccurateResult);
  EXPECT_NE(report.message.find("CARE relative residual"), std::string::npos) << report.message;
}

TEST(Care, ReportsDiagnostics) {
  const auto p = qsddre::testing::to_dynamic(qsddre::testing::translation_problem());
  const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
  CareSolver care;
  MatrixXd X(6, 6);
  const auto r = care.solve_schur(p.A, S, p.Q, {}, X);
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r.relative_residual, 1e-14);  // well-conditioned 6x6: residual at rounding level
  EXPECT_GT(r.rcond_u11, 1e-3);
  const Eigen::VectorXcd poles = (p.A - S * X).eigenvalues();
  EXPECT_NEAR(r.closed_loop_spectral_abscissa, poles.real().maxCoeff(), 1e-12);
  EXPECT_EQ(r.iterations, 0);
  // Decoupled: each axis is x = [p, v], A = [[0, 1], [0, -a]], b = [0, 1],
  // Q = diag(q_p, q_v), R = 1. Entry by entry the CARE gives x12^2 = q_p,
  // x22^2 + 2 a x22 = 2 x12 + q_v, x11 = x12 (a + x22); the stabilising root
  // takes the positive square roots.
  EXPECT_EQ(r.decoupled_groups, 3);
  const double a = -p.A(3, 3), q_p = p.Q(0, 0), q_v = p.Q(3, 3);
  const double x12 = std::sqrt(q_p), x22 = -a + std::sqrt(a * a + 2 * x12 + q_v), x11 = x12 * (a + x22);
  MatrixXd expected = MatrixXd::Zero(6, 6);
  for (int axis = 0; axis < 3; ++axis) {
    expected(axis, axis) = x11;
    expected(axis, axis + 3) = expected(axis + 3, axis) = x12;
    expected(axis + 3, axis + 3) = x22;
  }
  // A 4 x 4 Hamiltonian per axis with rcond(U11) ~ 0.5: the root to ~10 eps
  // of its largest entry (0.52; measured: 1.7e-16).
  EXPECT_MATRIX_NEAR(X, expected, 1.2e-15);
}

}  // namespace

// ---- Sign-function method (sign_function_care.hpp): both roots at once -------------

namespace sign_tests {

using qsddre::riccati::SignFunctionCare;

// Independent checks of a claimed root pair: SciPy's residual formula and the
// closed-loop spectra by Eigen's eigenvalue solver (not the sign iteration).
void expect_true_root_pair(const CarexCase& c, const MatrixXd& S, const MatrixXd& X_plus, const MatrixXd& X_minus) {
  // 1e-8: the acceptance threshold of every CARE method here (CareOptions).
  EXPECT_LE(scipy_residual(c, X_plus).norm() / std::max(X_plus.norm(), c.Q.norm()), 1e-8);
  EXPECT_LE(scipy_residual(c, X_minus).norm() / std::max(X_minus.norm(), c.Q.norm()), 1e-8);
  EXPECT_LT(Eigen::VectorXcd((c.A - S * X_plus).eigenvalues()).real().maxCoeff(), 0.0);
  EXPECT_GT(Eigen::VectorXcd((c.A - S * X_minus).eigenvalues()).real().minCoeff(), 0.0);
}

// The sign method returns both roots or neither. Where the anti-stabilising
// root does not exist it reports NoStabilizingSolution, a legitimate status
// even where SciPy (stabilising root only) passes: carex6 and carex18, like
// carex2, 7 and 19, have a singular anti-stable basis in the Schur method too
// (rcond(U11) ~ 1e-16 .. 1e-19).
TEST_P(Carex, SignFunctionSucceedsWithTrueRootsOrReportsFailure) {
  const CarexCase& c = GetParam();
  const MatrixXd S = c.B * c.R.lu().solve(c.B.transpose());
  SignFunctionCare<Eigen::Dynamic> sign;
  const auto report = sign.solve(c.A, S, c.Q, CareOptions{});
  SCOPED_TRACE(std::string(c.name) + ": " + std::string(to_string(report.status)) + " " + report.message);
  if (report.ok())
    expect_true_root_pair(c, S, sign.stabilizing(), sign.anti_stabilizing());
  else
    EXPECT_FALSE(report.message.empty());
}

TEST(CareSign, BothRootsMatchTheOrderedSchurMethod) {
  for (int n : {2, 6, 12, 24}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      const auto p = qsddre::testing::random_stabilizable_problem(n, std::max(1, n / 3), seed);
      const MatrixXd S = qsddre::testing::input_weight_s(p.B, p.R);
      SignFunctionCare<Eigen::Dynamic> sign;
      const auto report = sign.solve(p.A, S, p.Q, CareOptions{});
      ASSERT_TRUE(report.ok()) << "n = " << n << ": " << report.message;
      CareSolver care;
      CareOptions anti;
      anti.root = RootSign::AntiStabilizing;
      MatrixXd X_plus(n, n), X_minus(n, n);
      ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, CareOptions{}, X_plus).ok());
      ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, anti, X_minus).ok());
      // 1e-9: both methods are accurate to ~cond * eps; these random CAREs
      // have residuals ~1e-14 in both, so 5 digits of margin for conditioning.
      EXPECT_TRUE(qsddre::testing::matrices_near(sign.stabilizing(), X_plus, 1e-9)) << "n = " << n;
      EXPECT_TRUE(qsddre::testing::matrices_near(sign.anti_stabilizing(), X_minus, 1e-9)) << "n = " << n;
    }
  }
}

TEST(CareSign, FixedSizeQuadrotorRootsMatchAndConvergeQuickly) {
  for (const auto& p : {qsddre::testing::translation_problem(), qsddre::testing::orientation_hover(),
                        qsddre::testing::orientation_along_trajectory(0.7)}) {
    const Eigen::Matrix<double, 6, 6> S = qsddre::testing::input_weight_s(p.B, p.R);
    SignFunctionCare<6> sign;
    const auto report = sign.solve(p.A, S, p.Q, CareOptions{});
    ASSERT_TRUE(report.ok()) << report.message;
    EXPECT_LE(report.iterations, 12) << "scaled Newton + Newton–Schulz needs few steps here";
    // Rounding level: the balanced Schur method reaches ~1e-15 on these too.
    EXPECT_LT(report.stabilizing_relative_residual, 1e-13);
    EXPECT_LT(report.anti_stabilizing_relative_residual, 1e-13);
    CareSolver care;
    MatrixXd X_plus(6, 6);
    ASSERT_TRUE(care.solve_schur(p.A, S, p.Q, CareOptions{}, X_plus).ok());
    EXPECT_TRUE(qsddre::testing::matrices_near(sign.stabilizing(), X_plus, 1e-10));
  }
}

// Both extraction routes against the analytic roots: the top-block formulas
// (X+ = -W12^-1 (W11 + I), X- = X+ + 2 W12^-1) on a well-conditioned problem,
// and the least-squares route when W12 = -2 (X+ - X-)^-1 is ill-conditioned:
// the second mode is nearly uncontrollable (s = weak_input), so X+ - X- ~
// 2 |a| / s there. Two scalar CAREs 2 a x - s x^2 + q = 0, rotated by an
// orthogonal U so that nothing is diagonal: X = U diag(x) U^T.
TEST(CareSign, TopBlockAndLeastSquaresExtractionBothGiveTheTrueRoots) {
  const double angle = 0.7;
  MatrixXd U(2, 2);
  U << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  for (const double weak_input : {1.0, 1e-4, 1e-6, 1e-8}) {
    const Eigen::Vector2d a(0.5, -1.0), s(1.0, weak_input), q(2.0, 1.0);
    const MatrixXd A = U * a.asDiagonal() * U.transpose();
    const MatrixXd S = U * s.asDiagonal() * U.transpose();
    const MatrixXd Q = U * q.asDiagonal() * U.transpose();
    SignFunctionCare<Eigen::Dynamic> sign;
    const auto report = sign.solve(A, S, Q, CareOptions{});
    ASSERT_TRUE(report.ok()) << weak_input << ": " << report.message;
    Eigen::Vector2d x_plus, x_minus;
    for (int i = 0; i < 2; ++i) {  // the roots without cancellation
      const double root = std::sqrt(a(i) * a(i) + s(i) * q(i));
      x_plus(i) = a(i) > 0.0 ? (a(i) + root) / s(i) : q(i) / (root - a(i));
      x_minus(i) = a(i) > 0.0 ? -q(i) / (root + a(i)) : (a(i) - root) / s(i);
    }
    const MatrixXd X_plus = U * x_plus.asDiagonal() * U.transpose();
    const MatrixXd X_minus = U * x_minus.asDiagonal() * U.transpose();
    // Top-block route when W12 is well conditioned; least squares once the
    // top-block residual exceeds 1e-13, here because rcond(W12) ~ 1.5 s (the
    // top-block X+ had error 7e-13 / 5e-11 / 3e-9 at s = 1e-4 / 1e-6 / 1e-8).
    EXPECT_EQ(report.least_squares_extraction, weak_input < 1e-2) << weak_input;
    // X+ is well conditioned in every case: rounding level (observed <= 7e-16).
    EXPECT_LE((sign.stabilizing() - X_plus).norm() / X_plus.norm(), 1e-14) << weak_input;
    // X- has a mode of size 2 / s: its conditioning grows like 1 / s (observed 2e-13 at 1e-4, 1.3e-9 at 1e-8).
    EXPECT_LE((sign.anti_stabilizing() - X_minus).norm() / X_minus.norm(), 1e2 * 2.2e-16 / weak_input) << weak_input;
    // (X+ - X-)^-1 = -W12 / 2: W's entries are O(1) and inherit the same 1 / s
    // conditioning (observed 2e-13 at 1e-4, 1.6e-10 at 1e-8).
    const MatrixXd gap_inverse = (X_plus - X_minus).inverse();
    EXPECT_LE((sign.inverse_root_gap() - gap_inverse).norm(), 1e2 * 2.2e-16 / weak_input) << weak_input;
  }
}

TEST(CareSign, ImaginaryAxisEigenvaluesAreAFailureNotARoot) {
  // Undamped oscillator, no input: H has eigenvalues +-i, there is no dichotomy.
  const MatrixXd A = mat(2, 2, {0, 1, -1, 0});
  SignFunctionCare<Eigen::Dynamic> sign;
  const auto report = sign.solve(A, MatrixXd::Zero(2, 2), MatrixXd::Zero(2, 2), CareOptions{});
  EXPECT_FALSE(report.ok());
  EXPECT_FALSE(report.message.empty());
  // x' = 0 with no input: eigenvalue 0, Z singular at the first step.
  const auto zero = sign.solve(MatrixXd::Zero(1, 1), MatrixXd::Zero(1, 1), MatrixXd::Zero(1, 1), CareOptions{});
  EXPECT_EQ(zero.status, RiccatiStatus::HamiltonianImaginaryAxis);
  EXPECT_NE(zero.message.find("singular"), std::string::npos) << zero.message;
}

}  // namespace sign_tests
