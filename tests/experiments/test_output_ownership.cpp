// Each run owns its --out directory: the manifest in provenance.json lists
// every file written; the next run of the same experiment replaces them
// (files the new run does not write are removed); another experiment's
// directory, or files no manifest lists, are refused without --force.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "experiments/core/command_line.hpp"
#include "experiments/core/experiment_output.hpp"

namespace qe = qsddre::experiments;
namespace fs = std::filesystem;

namespace {

fs::path fresh_directory(const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() /
                       ("qsddre_ownership_" + tag + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  return dir;
}

qe::ExperimentOutput output_with(const std::vector<std::string>& files) {
  qe::Table t({"a"});
  t.add_row({"1"});
  qe::ExperimentOutput out(t);
  for (const auto& f : files) out.files.emplace_back(f, "x\n");
  return out;
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

nlohmann::json provenance(const fs::path& dir) {
  std::ifstream in(dir / "provenance.json");
  return nlohmann::json::parse(in);
}

void write(const fs::path& dir, const std::string& experiment, const std::vector<std::string>& files) {
  std::ostringstream warnings;
  qe::write_experiment_output(dir, output_with(files), {experiment, {experiment}, 0}, false, warnings);
}

}  // namespace

TEST(OutputOwnership, ManifestListsEveryFileWritten) {
  const fs::path dir = fresh_directory("manifest");
  write(dir, "regulation", {"regulation_pd.csv", "regulation_smc.csv"});
  const auto listed = provenance(dir)["files"].get<std::vector<std::string>>();
  EXPECT_EQ(std::set<std::string>(listed.begin(), listed.end()),
            (std::set<std::string>{"table.md", "table.csv", "regulation_pd.csv", "regulation_smc.csv"}));
  std::set<std::string> expected(listed.begin(), listed.end());
  expected.insert("provenance.json");
  EXPECT_EQ(entries(dir), expected);
  fs::remove_all(dir);
}

TEST(OutputOwnership, ASmallerRunOfTheSameExperimentRemovesThePreviousRunsFiles) {
  const fs::path dir = fresh_directory("smaller");
  write(dir, "regulation", {"regulation_pd.csv", "regulation_smc.csv", "regulation_sddre.csv"});
  EXPECT_EQ(qe::check_output_ownership(dir, "regulation", false), "");
  write(dir, "regulation", {"regulation_pd.csv"});
  EXPECT_EQ(entries(dir), (std::set<std::string>{"table.md", "table.csv", "regulation_pd.csv", "provenance.json"}));
  fs::remove_all(dir);
}

TEST(OutputOwnership, AnotherExperimentsDirectoryIsRefusedWithoutForce) {
  const fs::path dir = fresh_directory("other");
  write(dir, "cobra", {"cobra_sddre.csv"});
  const std::string problem = qe::check_output_ownership(dir, "regulation", false);
  EXPECT_NE(problem.find("holds a run of cobra, not regulation"), std::string::npos) << problem;
  EXPECT_NE(problem.find("--force"), std::string::npos) << problem;
  EXPECT_EQ(qe::check_output_ownership(dir, "regulation", true), "");
  fs::remove_all(dir);
}

TEST(OutputOwnership, FilesNoManifestListsAreRefusedAndKeptUnderForce) {
  const fs::path dir = fresh_directory("foreign");
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine\n";
  const std::string problem = qe::check_output_ownership(dir, "regulation", false);
  EXPECT_NE(problem.find("notes.txt"), std::string::npos) << problem;
  write(dir, "regulation", {"regulation_pd.csv"});  // as under --force
  write(dir, "regulation", {});
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));  // never listed, never removed
  EXPECT_FALSE(fs::exists(dir / "regulation_pd.csv"));
  fs::remove_all(dir);
}

TEST(OutputOwnership, AManifestEntryOutsideTheDirectoryIsNeverRemoved) {
  const fs::path dir = fresh_directory("escape");
  const fs::path outside = dir.string() + "_outside.txt";
  std::ofstream(outside) << "keep\n";
  fs::create_directories(dir);
  std::ofstream(dir / "provenance.json") << R"({"experiment": "regulation", "files": ["../)"
                                         << outside.filename().string() << R"(", "/etc/hostname"]})";
  write(dir, "regulation", {});
  EXPECT_TRUE(fs::exists(outside));
  EXPECT_FALSE(qe::is_plain_file_name("../x"));
  EXPECT_FALSE(qe::is_plain_file_name(".."));
  EXPECT_TRUE(qe::is_plain_file_name("table.csv"));
  fs::remove(outside);
  fs::remove_all(dir);
}

TEST(OutputOwnership, MissingOrEmptyDirectoryIsFine) {
  const fs::path dir = fresh_directory("empty");
  EXPECT_EQ(qe::check_output_ownership(dir, "regulation", false), "");
  fs::create_directories(dir);
  EXPECT_EQ(qe::check_output_ownership(dir, "regulation", false), "");
  fs::remove_all(dir);
}

TEST(Provenance, RecordsTheScenarioHash) {
  const fs::path dir = fresh_directory("hash");
  fs::create_directories(dir);
  std::ofstream(dir / "s.json") << "a";
  // FNV-1a 64 of "a": the published test vector af63dc4c8601ec8c.
  EXPECT_EQ(qe::file_fnv1a64(dir / "s.json"), "af63dc4c8601ec8c");
  EXPECT_EQ(qe::file_fnv1a64(dir / "missing.json"), "");
  fs::remove_all(dir);
}
