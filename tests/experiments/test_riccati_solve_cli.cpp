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
    const std::string command = std::string(QSDDRE_RICCATI_SOLVE) + " " + arguments + " >" + path("stdout") +
                                " 2>" + path("stderr");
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
  EXPECT_NE(err_.find("dimension mismatch"), std::string::npos) << err_;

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
  EXPECT_NE(err_.find("negative"), std::string::npos) << err_;
}

}  // namespace
