// riccati_solve end to end: files in, K out, exit codes for success (0),
// numerical failure (1) and each kind of unusable input (2).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "experiments/core/matrix_file.hpp"

namespace {

namespace fs = std::filesystem;

class RiccatiSolveCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("qsddre_riccati_solve_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // Scalar DRE dk/dtau = q + 2ak - s k^2 with a = b = q = r = 1, f = 2.
    write("a.txt", "# A\n1\n");
    write("b.txt", "1\n");
    write("q.txt", "1\n");
    write("r.txt", "1\n");
    write("f.txt", "2\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// Runs the binary; returns its exit code; stdout/stderr land in out_/err_.
  int run(const std::string& arguments) {
    const std::string command =
        std::string(QSDDRE_RICCATI_SOLVE) + " " + arguments + " >" + path("stdout") + " 2>" + path("stderr");
    const int status = std::system(command.c_str());
    out_ = read(dir_ / "stdout");
    err_ = read(dir_ / "stderr");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string scalar_inputs() const {
    return "--A " + path("a.txt") + " --B " + path("b.txt") + " --Q " + path("q.txt") + " --R " + path("r.txt");
  }

  fs::path dir_;
  std::string out_, err_;
};

double scalar_exact(double tau) {  // a = b = q = r = 1, f = 2: k+- = 1 +- sqrt(2)
  const double beta = std::sqrt(2.0), kp = 1 + beta, km = 1 - beta, c = (2 - kp) / (2 - km);
  const double e = c * std::exp(-2 * beta * tau);
  return (kp - km * e) / (1 - e);
}

TEST_F(RiccatiSolveCli, PrintsKToFullPrecisionAndDiagnosticsOnStderr) {
  ASSERT_EQ(run("--solver state-transition-stepped " + scalar_inputs() + " --F " + path("f.txt") + " --horizon 1"), 0)
      << err_;
  const auto K = qsddre::experiments::parse_matrix_text(out_, "stdout");
  ASSERT_EQ(K.size(), 1);
  // Exact method for a frozen scalar problem; %.17g keeps every bit: 1e-12.
  EXPECT_NEAR(K(0, 0), scalar_exact(1.0), 1e-12 * scalar_exact(1.0));
  EXPECT_NE(err_.find("status: success"), std::string::npos) << err_;
  EXPECT_NE(err_.find("error_estimate:"), std::string::npos) << err_;
}

TEST_F(RiccatiSolveCli, WritesOutAtomicallyAndFDefaultsToZero) {
  ASSERT_EQ(run("--solver backward-rk4 " + scalar_inputs() + " --horizon 0 --out " + path("k.txt")), 0) << err_;
  EXPECT_TRUE(out_.empty());
  const auto K = qsddre::experiments::read_matrix_file(dir_ / "k.txt");
  EXPECT_EQ(K(0, 0), 0.0);  // K(tf) = F = 0
}

TEST_F(RiccatiSolveCli, HelpListsTheRegisteredSolvers) {
  ASSERT_EQ(run("--help"), 0);
  for (const char* name : {"backward-cvode", "backward-rk4", "state-transition", "state-transition-stepped"})
    EXPECT_NE(out_.find(name), std::string::npos) << name << "\n" << out_;
}

TEST_F(RiccatiSolveCli, NumericalFailureExitsOne) {
  // One-shot Davison–Maki over 1000 s: exp(sqrt(2) * 1000) overflows.
  EXPECT_EQ(run("--solver state-transition " + scalar_inputs() + " --F " + path("f.txt") + " --horizon 1000"), 1);
  EXPECT_NE(err_.find("status: exponential-overflow"), std::string::npos) << err_;
  EXPECT_TRUE(out_.empty());
}

TEST_F(RiccatiSolveCli, UnusableInputExitsTwoWithAReason) {
  const std::string solver = "--solver state-transition-stepped --horizon 1 ";
  EXPECT_EQ(run(solver + scalar_inputs() + " --F " + path("missing.txt")), 2);
  EXPECT_NE(err_.find("missing.txt: cannot open"), std::string::npos) << err_;

  write("ragged.txt", "1 0\n0\n");
  EXPECT_EQ(run(solver + scalar_inputs() + " --F " + path("ragged.txt")), 2);
  EXPECT_NE(err_.find("ragged.txt:2:"), std::string::npos) << err_;

  write("word.txt", "one\n");
  EXPECT_EQ(run(solver + scalar_inputs() + " --F " + path("word.txt")), 2);
  EXPECT_NE(err_.find("'one'"), std::string::npos) << err_;

  write("f22.txt", "1 0\n0 1\n");
  EXPECT_EQ(run(solver + scalar_inputs() + " --F " + path("f22.txt")), 2);
  EXPECT_NE(err_.find("f22.txt: F is 2x2, must be 1x1"), std::string::npos) << err_;

  write("r_neg.txt", "-1\n");
  EXPECT_EQ(run(solver + "--A " + path("a.txt") + " --B " + path("b.txt") + " --Q " + path("q.txt") + " --R " +
                path("r_neg.txt")),
            2);
  EXPECT_NE(err_.find("not positive definite"), std::string::npos) << err_;

  EXPECT_EQ(run("--solver euler --horizon 1 " + scalar_inputs()), 2);
  EXPECT_NE(err_.find("valid choices: backward-cvode"), std::string::npos) << err_;

  EXPECT_EQ(run("--solver backward-rk4 " + scalar_inputs()), 2);
  EXPECT_NE(err_.find("--horizon is required"), std::string::npos) << err_;

  EXPECT_EQ(run(solver + scalar_inputs() + " --root sideways"), 2);
  EXPECT_EQ(run("--solver backward-rk4 --horizon 1"), 2);  // --A missing
  EXPECT_EQ(run("--solver state-transition-stepped --horizon -1 " + scalar_inputs()), 2);
  EXPECT_NE(err_.find("--horizon: must be a finite number >= 0, got -1"), std::string::npos) << err_;
  EXPECT_EQ(run("--solver state-transition-stepped --horizon nan " + scalar_inputs()), 2);
  EXPECT_NE(err_.find("--horizon: must be a finite number >= 0, got nan"), std::string::npos) << err_;
}

// Scalar CARE 2 a x - (b^2 / r) x^2 + q = 0: x = (a +- sqrt(a^2 + q b^2 / r)) r / b^2;
// the + root makes a - (b^2 / r) x negative (stabilizing), the - root positive.
TEST_F(RiccatiSolveCli, RootSelectsTheStabilizingOrAntiStabilizingCareRoot) {
  struct Case {
    const char* a;
    const char* q;
    double stabilizing, anti_stabilizing;
  };
  const Case cases[] = {{"1", "1", 1 + std::sqrt(2.0), 1 - std::sqrt(2.0)},
                        {"-2", "3", -2 + std::sqrt(7.0), -2 - std::sqrt(7.0)}};
  for (const auto& c : cases) {
    write("a.txt", std::string(c.a) + "\n");
    write("q.txt", std::string(c.q) + "\n");
    for (const auto& [root, exact] :
         {std::pair{"stabilizing", c.stabilizing}, std::pair{"anti-stabilizing", c.anti_stabilizing}}) {
      ASSERT_EQ(run("--solver steady-state --root " + std::string(root) + " " + scalar_inputs()), 0) << err_;
      const auto X = qsddre::experiments::parse_matrix_text(out_, "stdout");
      ASSERT_EQ(X.size(), 1);
      // Ordered Schur form of a 2x2 Hamiltonian, well conditioned (|x| ~ 1): rounding only.
      EXPECT_NEAR(X(0, 0), exact, 1e-13 * std::abs(exact)) << "a = " << c.a << ", root " << root;
      EXPECT_NE(err_.find(std::string("care-schur (") + root + " root)"), std::string::npos) << err_;
    }
  }
  // Two uncoupled copies of the second scalar CARE: two decoupled groups, the
  // second's root copied; the report says so on stderr.
  write("a.txt", "-2 0\n0 -2\n");
  write("b.txt", "1 0\n0 1\n");
  write("q.txt", "3 0\n0 3\n");
  write("r.txt", "1 0\n0 1\n");
  ASSERT_EQ(run("--solver steady-state --root stabilizing " + scalar_inputs()), 0) << err_;
  const auto X = qsddre::experiments::parse_matrix_text(out_, "stdout");
  ASSERT_EQ(X.rows(), 2);
  EXPECT_NEAR(X(1, 1), -2 + std::sqrt(7.0), 1e-13);  // as above: a 2x2 Hamiltonian, rounding only
  EXPECT_EQ(X(0, 1), 0.0);                           // uncoupled groups: exactly 0
  EXPECT_NE(err_.find("decoupled_groups: 2 (1 copied from an identical group)"), std::string::npos) << err_;
  EXPECT_NE(err_.find("newton_refinement_steps: 0"), std::string::npos) << err_;
  write("a.txt", "-2\n");
  write("b.txt", "1\n");
  write("q.txt", "3\n");
  write("r.txt", "1\n");
  // Without --root, the CARE path gives the stabilizing root.
  ASSERT_EQ(run("--solver steady-state " + scalar_inputs()), 0) << err_;
  EXPECT_NEAR(qsddre::experiments::parse_matrix_text(out_, "stdout")(0, 0), -2 + std::sqrt(7.0), 1e-13);
}

TEST_F(RiccatiSolveCli, RootNeedsSteadyStateWithoutF) {
  EXPECT_EQ(run("--solver backward-rk4 --horizon 1 --root stabilizing " + scalar_inputs()), 2);
  EXPECT_NE(err_.find("needs --solver steady-state and no --F"), std::string::npos) << err_;
  EXPECT_EQ(run("--solver steady-state --root stabilizing --F " + path("f.txt") + " " + scalar_inputs()), 2);
  EXPECT_NE(err_.find("needs --solver steady-state and no --F"), std::string::npos) << err_;
  EXPECT_TRUE(out_.empty());
}

// CAREX 2.5 (Laub 1992, an H-infinity-type CARE): indefinite Q, A = [[3 - e,
// 1], [4, 2 - e]], B = (1, 1)^T, R = 1, Q = [[4e - 11, 2e - 5], [2e - 5, 2e -
// 2]], X = [[2, 1], [1, 1]] for every e; Hamiltonian eigenvalues +-e +- i.
TEST_F(RiccatiSolveCli, CarePathAcceptsIndefiniteQAndReportsMethodConditionAndFerr) {
  write("a.txt", "2 1\n4 1\n");
  write("b.txt", "1\n1\n");
  write("q.txt", "-7 -3\n-3 0\n");  // e = 1: eigenvalues -8.1, 1.1
  write("r.txt", "1\n");
  for (const char* method : {"auto", "schur", "pencil", "sign"}) {
    ASSERT_EQ(run("--solver steady-state --method " + std::string(method) + " " + scalar_inputs()), 0) << err_;
    const auto X = qsddre::experiments::parse_matrix_text(out_, "stdout");
    // Well conditioned (condition number ~9): rounding only, 10 eps of max|X| = 2 allows for the method.
    const Eigen::Matrix2d exact{{2.0, 1.0}, {1.0, 1.0}};
    EXPECT_LE((X - exact).cwiseAbs().maxCoeff(), 1e-14) << method;
    const std::string used = std::string(method) == "auto" ? "schur" : method;
    EXPECT_NE(err_.find("method: " + used + " (requested " + method), std::string::npos) << err_;
    EXPECT_NE(err_.find("condition_number: "), std::string::npos) << err_;
    EXPECT_NE(err_.find("forward_error_bound: "), std::string::npos) << err_;
  }
  // e = 0: the eigenvalues +-i are on the imaginary axis (a defective pair):
  // a failure status naming the axis, exit 1, nothing on stdout.
  write("a.txt", "3 1\n4 2\n");
  write("q.txt", "-11 -5\n-5 -2\n");
  EXPECT_EQ(run("--solver steady-state " + scalar_inputs()), 1) << err_;
  EXPECT_NE(err_.find("status: hamiltonian-imaginary-axis"), std::string::npos) << err_;
  EXPECT_TRUE(out_.empty());
  // The finite-horizon solvers still refuse the indefinite Q, saying why.
  EXPECT_EQ(run("--solver lyapunov-negative --horizon 1 " + scalar_inputs()), 2) << err_;
  EXPECT_NE(err_.find("the CARE alone accepts an indefinite Q"), std::string::npos) << err_;
}

}  // namespace
