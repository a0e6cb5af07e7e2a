// Table writer and atomic result files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/core/output_files.hpp"
#include "experiments/core/provenance.hpp"
#include "experiments/core/table.hpp"

namespace qe = qsddre::experiments;

TEST(Table, MarkdownAndCsv) {
  qe::Table t({"controller", "position_error_mm"});
  t.add_row({"pd", qe::Table::number(35.987654321, 4)});
  t.add_row({"a,b", "nan"});
  EXPECT_EQ(t.markdown(),
            "| controller | position_error_mm |\n"
            "| ---------- | ----------------- |\n"
            "| pd         | 35.99             |\n"
            "| a,b        | nan               |\n");
  EXPECT_EQ(t.csv(), "controller,position_error_mm\npd,35.99\n\"a,b\",nan\n");
  EXPECT_THROW(t.add_row({"only one"}), std::invalid_argument);
}

TEST(OutputFiles, AtomicWriteReplacesAndLeavesNoTemporary) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("qsddre_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::remove_all(dir);
  qe::write_file_atomically(dir / "sub" / "a.txt", "first");
  qe::write_file_atomically(dir / "sub" / "a.txt", "second");
  std::ifstream in(dir / "sub" / "a.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "second");
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "sub")) ++files;
  EXPECT_EQ(files, 1);
  EXPECT_THROW(qe::write_file_atomically("/proc/definitely/not/writable/x.txt", "x"), std::runtime_error);
  fs::remove_all(dir);
}

TEST(Provenance, NamesExperimentAndEscapesCommandLine) {
  const std::string json = qe::provenance_json({"regulation", {"regulation", "--out", "a\"b"}, 42});
  EXPECT_NE(json.find("\"experiment\": \"regulation\""), std::string::npos);
  EXPECT_NE(json.find("\"a\\\"b\""), std::string::npos);
  EXPECT_NE(json.find("\"seed\": 42"), std::string::npos);
  EXPECT_NE(json.find("\"git_revision\""), std::string::npos);
}
