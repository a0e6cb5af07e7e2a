// monte_carlo end to end on a CTest-sized campaign (the standard campaign,
// 6 cases x 5 controllers, 0.3 s at 250 Hz): the result does not depend on the thread
// count; --replay INDEX prints exactly its rows of the full campaign; shards
// merged give byte-identical runs.csv and table.csv (a missing shard only
// with --partial); --resume after a killed run (truncated last line) gives
// the same files, with nothing to resume it starts afresh; bad input exits 2
// naming the key and writes nothing. A real SIGKILL: test_monte_carlo_process.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;

const std::string kCampaign = "--runs 6 --quick --tf 0.3 --no-plots";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

class MonteCarloCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("qsddre_monte_carlo_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(run(kCampaign + " --threads 2 --out " + path("full")), 0) << err_;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::string path(const std::string& name) { return (dir_ / name).string(); }
  static int run(const std::string& arguments) {
    const std::string command =
        std::string(QSDDRE_MONTE_CARLO) + " " + arguments + " >" + path("stdout") + " 2>" + path("stderr");
    const int status = std::system(command.c_str());
    out_ = read(dir_ / "stdout");
    err_ = read(dir_ / "stderr");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static std::string file(const std::string& dir, const std::string& name) { return read(dir_ / dir / name); }

  static fs::path dir_;
  static std::string out_, err_;
};
fs::path MonteCarloCli::dir_;
std::string MonteCarloCli::out_;
std::string MonteCarloCli::err_;

TEST_F(MonteCarloCli, FullRunHasEveryRunAndDoesNotDependOnTheThreadCount) {
  const std::vector<std::string> rows = lines(file("full", "runs.csv"));
  ASSERT_EQ(rows.size(), 1u + 6u * 5u);  // header + 6 cases x 5 controllers (sddre x 2 solvers, sdre, pd, smc)
  EXPECT_EQ(rows[1].substr(0, 26), "0,sddre/lyapunov-negative,");
  EXPECT_TRUE(fs::exists(dir_ / "full" / "table.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "full" / "histogram_final_error.csv"));
  EXPECT_NE(out_.find("| sddre/lyapunov-negative |"), std::string::npos) << out_;
  ASSERT_EQ(run(kCampaign + " --threads 1 --out " + path("one_thread")), 0) << err_;
  EXPECT_EQ(file("one_thread", "runs.csv"), file("full", "runs.csv"));
  EXPECT_EQ(file("one_thread", "table.csv"), file("full", "table.csv"));
}

TEST_F(MonteCarloCli, SelectedControllersFlyTheSameRunsAsInTheFullCampaign) {
  ASSERT_EQ(run(kCampaign + " --controller pd --controller sddre/lyapunov-negative --out " + path("selected")), 0)
      << err_;
  std::vector<std::string> want;
  for (const auto& row : lines(file("full", "runs.csv")))
    if (row.find(",pd,") != std::string::npos || row.find(",sddre/lyapunov-negative,") != std::string::npos)
      want.push_back(row);
  std::vector<std::string> got = lines(file("selected", "runs.csv"));
  ASSERT_FALSE(got.empty());
  got.erase(got.begin());  // header
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(got, want);  // a run depends on (campaign, case, controller) only
}

TEST_F(MonteCarloCli, ReplayPrintsExactlyTheCaseRowsOfTheFullCampaign) {
  ASSERT_EQ(run(kCampaign + " --replay 4 --out " + path("replay")), 0) << err_;
  const std::vector<std::string> full = lines(file("full", "runs.csv"));
  std::vector<std::string> want{full[0]};
  for (const auto& row : full)
    if (row.rfind("4,", 0) == 0) want.push_back(row);
  EXPECT_EQ(lines(out_), want);
  EXPECT_EQ(lines(file("replay/replay_4", "runs.csv")), want);
  EXPECT_TRUE(fs::exists(dir_ / "replay" / "replay_4" / "series_sddre_lyapunov-negative.csv"));
}

TEST_F(MonteCarloCli, ShardsMergedEqualTheUnshardedRun) {
  for (int k = 0; k < 3; ++k)
    ASSERT_EQ(run(kCampaign + " --shard " + std::to_string(k) + "/3 --out " + path("shard" + std::to_string(k))), 0)
        << err_;
  EXPECT_EQ(lines(file("shard1", "runs.csv")).size(), 1u + 2u * 5u);  // cases 1 and 4
  ASSERT_EQ(run("merge --no-plots --out " + path("merged") + " " + path("shard2") + " " + path("shard0") + " " +
                path("shard1")),
            0)
      << err_;
  EXPECT_EQ(file("merged", "runs.csv"), file("full", "runs.csv"));
  EXPECT_EQ(file("merged", "table.csv"), file("full", "table.csv"));
  EXPECT_EQ(file("merged", "campaign.json"), file("full", "campaign.json"));
  // A part of another campaign is refused.
  ASSERT_EQ(run("--runs 5 --quick --tf 0.3 --no-plots --shard 0/3 --out " + path("other")), 0) << err_;
  EXPECT_EQ(run("merge --out " + path("bad_merge") + " " + path("shard0") + " " + path("other")), 2);
  EXPECT_NE(err_.find("another campaign"), std::string::npos) << err_;
  EXPECT_FALSE(fs::exists(dir_ / "bad_merge"));
  // A missing shard is refused unless --partial, which merges what is there.
  EXPECT_EQ(run("merge --no-plots --out " + path("bad_merge") + " " + path("shard0")), 2);
  EXPECT_NE(err_.find("20 of 30 runs missing, the first case 1 with controller sddre/lyapunov-negative"),
            std::string::npos)
      << err_;
  EXPECT_FALSE(fs::exists(dir_ / "bad_merge"));
  ASSERT_EQ(run("merge --partial --no-plots --out " + path("partial") + " " + path("shard0")), 0) << err_;
  EXPECT_NE(err_.find("warning: 20 of 30 runs missing"), std::string::npos) << err_;
  EXPECT_EQ(file("partial", "runs.csv"), file("shard0", "runs.csv"));  // cases 0 and 3, sorted either way
}

TEST_F(MonteCarloCli, ResumeAfterAKilledRunEqualsTheFullRun) {
  const std::string full = file("full", "runs.csv");
  std::size_t cut = 0;
  for (int i = 0; i < 11; ++i) cut = full.find('\n', cut) + 1;  // header + 10 runs
  cut += 7;                                                     // and part of the 11th: killed mid-write
  fs::create_directories(dir_ / "resumed");
  std::ofstream(dir_ / "resumed" / "runs.csv", std::ios::binary) << full.substr(0, cut);
  std::ofstream(dir_ / "resumed" / "campaign.json", std::ios::binary) << file("full", "campaign.json");
  ASSERT_EQ(run(kCampaign + " --resume --out " + path("resumed")), 0) << err_;
  EXPECT_NE(err_.find("dropped a truncated last line"), std::string::npos) << err_;
  EXPECT_NE(err_.find("20 runs to fly (10 resumed)"), std::string::npos) << err_;
  EXPECT_EQ(file("resumed", "runs.csv"), full);
  EXPECT_EQ(file("resumed", "table.csv"), file("full", "table.csv"));
  // Resuming with another campaign is refused and changes nothing.
  EXPECT_EQ(run("--runs 7 --quick --tf 0.3 --no-plots --resume --out " + path("resumed")), 2);
  EXPECT_NE(err_.find("another campaign"), std::string::npos) << err_;
  EXPECT_EQ(file("resumed", "runs.csv"), full);
  // --resume with nothing to resume starts afresh (a requeued job can always pass it).
  ASSERT_EQ(run(kCampaign + " --resume --out " + path("fresh")), 0) << err_;
  EXPECT_NE(err_.find("nothing to resume"), std::string::npos) << err_;
  EXPECT_EQ(file("fresh", "runs.csv"), full);
}

TEST_F(MonteCarloCli, BadInputExitsTwoNamingTheKeyAndWritesNothing) {
  const std::string standard = read(fs::path(QSDDRE_CAMPAIGN_DIR) / "standard.json");
  struct Case {
    std::string name;
    std::function<void(nlohmann::json&)> change;
    std::string named;
  };
  const std::vector<Case> cases{
      {"unknown_key", [](nlohmann::json& j) { j["wind"] = 1; }, "/wind: unknown key"},
      {"unknown_solver", [](nlohmann::json& j) { j["sddre_solvers"][1] = "no-such-solver"; },
       "/sddre_solvers/1: unknown riccati solver \"no-such-solver\"; valid choices: "},
      {"unknown_controller", [](nlohmann::json& j) { j["controllers"][0] = "lqr"; }, "/controllers/0"},
      {"mismatch_range", [](nlohmann::json& j) { j["model_mismatch"]["mass_fraction"] = 1.5; },
       "/model_mismatch/mass_fraction: must be in [0, 0.90000000000000002], got 1.5"},
      {"zero_runs", [](nlohmann::json& j) { j["runs"] = 0; }, "/runs: must be in [1, "},
      {"attitude", [](nlohmann::json& j) { j["initial_state"]["attitude"] = "upside-down"; },
       "/initial_state/attitude: unknown attitude distribution \"upside-down\""},
      {"gust_range",
       [](nlohmann::json& j) {
         j["wind_gust"]["duration_s"] = {2.0, 1.0};
       },
       "/wind_gust/duration_s/1"},
      {"missing", [](nlohmann::json& j) { j.erase("measurement_noise"); }, "/measurement_noise: missing key"},
      {"scenario_key", [](nlohmann::json& j) { j["scenario"] = "no_such.json"; }, "/scenario: scenario file"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    nlohmann::json j = nlohmann::json::parse(standard);
    c.change(j);
    const fs::path campaign = dir_ / ("bad_" + c.name + ".json");
    std::ofstream(campaign) << j.dump(2);
    const fs::path out = dir_ / ("out_" + c.name);
    EXPECT_EQ(run("--campaign " + campaign.string() + " --out " + out.string()), 2) << err_;
    EXPECT_NE(err_.find(c.named), std::string::npos) << err_;
    EXPECT_FALSE(fs::exists(out));
  }
  for (const auto& [arguments, named] : std::vector<std::pair<std::string, std::string>>{
           {"--controller lqr", "--controller: unknown controller \"lqr\""},
           {"--controller sddre/no-such-solver", "unknown riccati solver \"no-such-solver\""},
           {"--shard 2/2", "--shard"},
           {"--shard 1", "--shard"},
           {"--threads 0", "--threads"},
           {"--replay 6", "--replay: case 6 is outside [0, 6)"},
           {"--runs -3", "--runs"},
           {"--no-such-flag", "no-such-flag"}}) {
    SCOPED_TRACE(arguments);
    EXPECT_EQ(run(kCampaign + " " + arguments + " --out " + path("out_flags")), 2) << err_;
    EXPECT_NE(err_.find(named), std::string::npos) << err_;
    EXPECT_FALSE(fs::exists(dir_ / "out_flags"));
  }
}

}  // namespace
