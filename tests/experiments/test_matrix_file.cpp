// The plain-text matrix reader: numpy.savetxt / Octave save -ascii output,
// comments, and every kind of malformed input named by file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "experiments/core/matrix_file.hpp"

namespace qsddre::experiments {
namespace {

std::string error_of(std::string_view text) {
  try {
    (void)parse_matrix_text(text, "m.txt");
  } catch (const MatrixFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MatrixFile, ReadsNumpySavetxtOutput) {
  // numpy.savetxt(f, [[1, 2.5], [-0.25, 4]]) with its default %.18e format and a header.
  const auto m = parse_matrix_text(
      "# a header line\n1.000000000000000000e+00 2.500000000000000000e+00\n"
      "-2.500000000000000000e-01 4.000000000000000000e+00\n",
      "numpy.txt");
  ASSERT_EQ(m.rows(), 2);
  ASSERT_EQ(m.cols(), 2);
  EXPECT_EQ(m(0, 1), 2.5);
  EXPECT_EQ(m(1, 0), -0.25);
}

TEST(MatrixFile, ReadsOctaveSaveAsciiOutputWithCommentsAndBlankLines) {
  const auto m = parse_matrix_text("   1.00000000e+00   0.00000000e+00\t\r\n\n  0 7   # trailing comment\n", "o.txt");
  ASSERT_EQ(m.rows(), 2);
  EXPECT_EQ(m(1, 1), 7.0);
  EXPECT_EQ(parse_matrix_text("5", "s.txt")(0, 0), 5.0);  // no trailing newline
}

TEST(MatrixFile, OneNumberPerLineIsAColumn) {
  const auto m = parse_matrix_text("1\n2\n3\n", "v.txt");
  EXPECT_EQ(m.rows(), 3);
  EXPECT_EQ(m.cols(), 1);
}

TEST(MatrixFile, FormatRoundTripsDoublesExactly) {
  Eigen::MatrixXd m(2, 3);
  m << 0.1, 1.0 / 3.0, -2e-300, 6.02214076e23, std::nextafter(1.0, 2.0), -0.0;
  const auto back = parse_matrix_text(format_matrix(m), "round_trip");
  EXPECT_EQ(back, m);
}

TEST(MatrixFile, RaggedRowsNameTheFileAndLine) {
  const auto e = error_of("1 2 3\n4 5 6\n# comment\n7 8\n");
  EXPECT_NE(e.find("m.txt:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("ragged"), std::string::npos) << e;
  EXPECT_NE(e.find("line 1"), std::string::npos) << e;
}

TEST(MatrixFile, NonNumbersNameTheFileLineAndToken) {
  const auto e = error_of("1 2\n3 x4\n");
  EXPECT_NE(e.find("m.txt:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("'x4'"), std::string::npos) << e;
  EXPECT_NE(error_of("1,2\n").find("'1,2'"), std::string::npos);  // commas are not whitespace
  EXPECT_NE(error_of("1e999\n").find("overflows"), std::string::npos);
}

TEST(MatrixFile, NonFiniteEntriesNameTheFileLineAndToken) {
  // strtod reads these spellings; a matrix input may not hold them.
  for (const char* token : {"nan", "NaN", "-inf", "Infinity", "-nan(0x1)"}) {
    const auto e = error_of(std::string("1 2\n3 ") + token + "\n");
    EXPECT_NE(e.find("m.txt:2:"), std::string::npos) << e;
    EXPECT_NE(e.find(std::string("'") + token + "' (entry 2) is not finite"), std::string::npos) << e;
  }
}

TEST(MatrixFile, EmptyAndMissingFilesAreErrors) {
  EXPECT_NE(error_of("# only a comment\n\n").find("no numbers"), std::string::npos);
  try {
    (void)read_matrix_file("/nonexistent/dir/a.txt");
    FAIL() << "expected MatrixFileError";
  } catch (const MatrixFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/a.txt: cannot open"), std::string::npos) << e.what();
  }
}

TEST(MatrixFile, ReadsAFile) {
  const auto path = std::filesystem::temp_directory_path() / "qsddre_matrix_file_test.txt";
  std::ofstream(path) << "1 2\n3 4\n";
  const auto m = read_matrix_file(path);
  std::filesystem::remove(path);
  EXPECT_EQ(m, (Eigen::MatrixXd(2, 2) << 1, 2, 3, 4).finished());
}

}  // namespace
}  // namespace qsddre::experiments
